// The choice tables of the model families (case/choices/), which the
// reader, the conversion to the model, the OpenCL build options and the log
// all read: every keyword of a table is read, a keyword missing from it is
// an error and never a default, and each choice names its formula.

#include <gtest/gtest.h>

#include <set>

#include "case/Case.hpp"
#include "case/choices/CollisionChoices.hpp"
#include "case/choices/KernelChoices.hpp"
#include "case/choices/PressureGradientChoices.hpp"
#include "case/choices/PressureLaplacianChoices.hpp"
#include "case/choices/PressureSourceChoices.hpp"
#include "case/choices/ShiftingChoices.hpp"
#include "case/choices/SurfacePressureChoices.hpp"
#include "case/choices/SurfaceDetectionChoices.hpp"
#include "mps/MpsModel.hpp"

using namespace mps;

namespace {

SchemeSettings schemesFrom(const std::string& text) {
    return readMpsSchemes(Dictionary::parse("system/mpsSchemes", text));
}

// Keywords, enum values and formula ids are each distinct within a table, and each row's value is its
// formula's id.
template <class Value>
void expectDistinct(const ChoiceTable<Value>& table) {
    std::set<std::string> keywords, formulas;
    std::set<int> values;
    for (const auto& c : table.choices) {
        keywords.insert(c.keyword);
        formulas.insert(c.formula.name);
        values.insert(static_cast<int>(c.value));
        EXPECT_EQ(static_cast<int>(c.value), c.formula.value) << table.family << " " << c.keyword;
        EXPECT_EQ(c.formula.name.rfind("MPS_", 0), 0u) << c.formula.name;
    }
    EXPECT_EQ(keywords.size(), table.choices.size()) << table.family;
    EXPECT_EQ(formulas.size(), table.choices.size()) << table.family;
    EXPECT_EQ(values.size(), table.choices.size()) << table.family;
}

}  // namespace

TEST(ChoiceTables, TheReaderAndTheModelTakeEveryKeywordOfATable) {
    for (const std::string& k : kernelChoices().keywords()) {
        Case c;
        c.particles.dimensions = 2;
        c.particles.spacing = 0.01;
        c.schemes = schemesFrom("kernel " + k + ";\n");
        EXPECT_EQ(c.schemes.kernel, k);
        EXPECT_EQ(makeMpsModel(c).kernel, kernelChoices().of(k).value);
    }
    for (const std::string& k : surfaceDetectionChoices().keywords())
        EXPECT_EQ(schemesFrom("surfaceDetection { type " + k + "; }\n").surfaceDetection, k);
    for (const std::string& k : surfacePressureChoices().keywords())
        EXPECT_EQ(schemesFrom("surfacePressure { type " + k + "; }\n").surfacePressure, k);
    for (const std::string& k : pressureSourceChoices().keywords())
        EXPECT_EQ(schemesFrom("pressureSource { type " + k + "; }\n").pressureSource, k);
    for (const std::string& k : pressureGradientChoices().keywords())
        EXPECT_EQ(schemesFrom("pressureGradient { type " + k + "; }\n").pressureGradient, k);
    for (const std::string& k : shiftingChoices().keywords())
        EXPECT_EQ(schemesFrom("shifting { type " + k + "; }\n").shifting, k);
    for (const std::string& k : pressureLaplacianChoices().keywords())
        EXPECT_EQ(schemesFrom("pressureLaplacian { type " + k + "; }\n").pressureLaplacian, k);
    for (const std::string& k : collisionChoices().keywords()) {
        Case c;
        c.particles.dimensions = 2;
        c.particles.spacing = 0.01;
        c.schemes = schemesFrom("collision { type " + k + "; distance 0.8; }\n");
        EXPECT_EQ(c.schemes.collisionType, k);
        EXPECT_EQ(c.schemes.collisionDistance, 0.8);
        EXPECT_TRUE(c.schemes.collision);  // the contract's `enabled` stays as it was
        EXPECT_EQ(makeMpsModel(c).collisionType, collisionChoices().of(k).value);
    }
    EXPECT_EQ(schemesFrom("collision { enabled yes; }\n").collisionType, "restitution");
    EXPECT_THROW(schemesFrom("collision { type ds; }\n"), InputError);
    const SchemeSettings s = schemesFrom("shifting { type fickian; coefficient 0.02; maxShift 0.05; }\n");
    EXPECT_EQ(s.shiftingCoefficient, 0.02);
    EXPECT_EQ(s.maxShift, 0.05);
    EXPECT_THROW(schemesFrom("shifting { type fickian; coefficient 0.9; }\n"), InputError);
    EXPECT_THROW(schemesFrom("shifting { type lind; }\n"), InputError);
}

TEST(ChoiceTables, TheFamilyParametersAreReadWithTheirBounds) {
    const SchemeSettings s = schemesFrom("surfaceDetection { type numberDensity; beta 0.95; alpha 0.5; }\n");
    EXPECT_EQ(s.beta, 0.95);
    EXPECT_EQ(s.alpha, 0.5);  // accepted with any type, so a case can switch the type alone
    EXPECT_EQ(schemesFrom("pressureSource { type mixed; gamma 0.01; referenceDeltaT 1.5e-4; }\n").referenceDeltaT,
              1.5e-4);
    EXPECT_EQ(schemesFrom("pressureSource { type mixed; gamma 0.01; }\n").referenceDeltaT, 0);  // gamma fixed
    EXPECT_THROW(schemesFrom("pressureSource { type mixed; referenceDeltaT -1e-4; }\n"), InputError);
    try {
        schemesFrom("pressureSource { type mixed; gamma 2; }\n");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("'gamma' must lie in [0.000000, 1.000000], got 2"),
                  std::string::npos)
            << e.what();
    }
}

TEST(ChoiceTables, AKeywordMissingFromTheTableIsAnErrorNotADefault) {
    Case c;
    c.particles.dimensions = 2;
    c.particles.spacing = 0.01;
    c.schemes.surfaceDetection = "asymetry";
    try {
        makeMpsModel(c);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "unknown surfaceDetection 'asymetry'; valid: numberDensity asymmetry");
    }
    EXPECT_THROW(pressureGradientChoices().of(static_cast<PressureGradientType>(7)), std::logic_error);
}

TEST(ChoiceTables, EachChoiceSelectsItsOwnFormula) {
    expectDistinct(kernelChoices());
    expectDistinct(surfaceDetectionChoices());
    expectDistinct(pressureSourceChoices());
    expectDistinct(pressureGradientChoices());
    expectDistinct(shiftingChoices());
    expectDistinct(surfacePressureChoices());
    expectDistinct(pressureLaplacianChoices());
    expectDistinct(collisionChoices());
    EXPECT_EQ(surfaceDetectionChoices().buildOption(SurfaceDetectionType::Asymmetry),
              "-DSURFACE_DETECTION=MPS_SURFACE_ASYMMETRY");
    EXPECT_EQ(kernelChoices().buildOption(KernelType::Original), "-DKERNEL=MPS_KERNEL_ORIGINAL");
    EXPECT_EQ(static_cast<int>(SurfaceDetectionType::Asymmetry), MPS_SURFACE_ASYMMETRY);
}

TEST(ChoiceTables, TheLogNamesTheChoiceItsSourceAndTheParametersItUses) {
    SchemeSettings s;
    EXPECT_EQ(surfaceDetectionChoices().describe(s, "asymmetry"),
              "asymmetry (Zhang & Wan 2011; beta 0.97, alpha 0.9)");
    EXPECT_EQ(surfaceDetectionChoices().describe(s, "numberDensity"),
              "numberDensity (Koshizuka & Oka 1996; beta 0.97)");
    EXPECT_EQ(pressureSourceChoices().describe(s, "density"), "density (Koshizuka & Oka 1996)");
}
