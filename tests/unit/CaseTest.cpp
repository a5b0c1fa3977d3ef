// Reading whole cases: defaults, overrides and the errors a user sees.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "TestCase.hpp"
#include "case/Case.hpp"

using namespace mps;

namespace {

std::string caseError(std::map<std::string, std::string> files, const std::string& name) {
    auto dir = test::writeCase(name, files);
    try {
        readCase(dir);
    } catch (const InputError& e) {
        std::string message = e.what();
        const std::string prefix = dir.string() + "/";
        return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
    }
    return "no error";
}

}  // namespace

TEST(Case, ReadsTheSmallCase) {
    Case c = readCase(test::writeCase("case-small", test::smallCase2D()));
    EXPECT_EQ(c.name, "case-small");
    EXPECT_EQ(c.control.endTime, 0.01);
    EXPECT_EQ(c.control.backend.type, "cpu");
    EXPECT_FALSE(c.control.writeByRunTime);
    EXPECT_EQ(c.schemes.kernel, "improved");
    EXPECT_EQ(c.schemes.radiusLaplacian, 3.1);  // the contract's default
    EXPECT_EQ(c.pressureSolver.solver, "BiCGSTAB");
    EXPECT_EQ(c.particles.dimensions, 2);
    ASSERT_EQ(c.particles.regions.size(), 2u);
    EXPECT_TRUE(c.particles.regions[1].container);
    EXPECT_EQ(c.physics.g, (Vector3{0, -9.81, 0}));
    EXPECT_EQ(c.physics.rho, 1000);
}

TEST(Case, ReadsEveryContractKey) {
    auto files = test::smallCase2D();
    files["system/controlDict"] =
        "startFrom latestTime; startTime 0; endTime 1; deltaT 1e-4; adjustTimeStep yes; maxCo 0.3;\n"
        "maxDeltaT 1e-3; writeControl adjustableRunTime; writeInterval 0.1; writeFormat ascii;\n"
        "backend { type opencl; device 1; platform \"Portable\"; precision single; }\n"
        "functions {\n probe1 { type probes; fields (p); probeLocations ((0.05 0.01 0) (0.05 0.02 0)); "
        "radius 0.03; }\n"
        " level { type elevation; locations ((0.05 0)); }\n}\n";
    files["system/mpsSchemes"] =
        "kernel original;\nradii { numberDensity 2.0; gradient 2.2; laplacian 3.5; }\n"
        "pressureSource { type density; gamma 0.05; }\nsurfaceDetection { type numberDensity; beta 0.95; "
        "alpha 0.8; }\n"
        "pressureGradient { type symmetric; }\ncollision { enabled no; distance 0.4; coefficient 0.3; }\n";
    files["system/mpsSolution"] =
        "solvers { p { solver CG; preconditioner none; tolerance 1e-6; relTol 0.01; maxIter 50; } }\n";
    files["constant/transportProperties"] =
        "transportModel Newtonian;\nrho [1 -3 0 0 0 0 0] 998;\nnu [0 2 -1 0 0 0 0] 1e-5;\n";
    files["constant/dynamicMotionDict"] =
        "tankMotion { type oscillatingLinear; amplitude (0.0575 0 0); omega 4.49; phase -1.5707963; }\n";
    files["system/particleDict"] =
        "dimensions 2; spacing 0.01;\nregions {\n water { type fluid; shape box; min (0 0 0); max (0.1 0.05 "
        "0); }\n"
        " tank { type wall; shape container; min (0 0); max (0.1 0.1); wallLayers 1; dummyLayers 3; motion "
        "tankMotion; }\n"
        " block { type wall; shape box; min (0.04 0); max (0.06 0.02); wallLayers 1; }\n}\n";
    Case c = readCase(test::writeCase("case-every-key", files));
    EXPECT_TRUE(c.control.startFromLatest);
    EXPECT_TRUE(c.control.adjustTimeStep);
    EXPECT_EQ(c.control.maxCo, 0.3);
    EXPECT_EQ(c.control.maxDeltaT, 1e-3);
    EXPECT_TRUE(c.control.writeByRunTime);
    EXPECT_FALSE(c.control.binary);
    EXPECT_EQ(c.control.backend.device, 1);
    EXPECT_EQ(c.control.backend.platform, "Portable");
    EXPECT_EQ(c.control.backend.precision, "single");
    ASSERT_EQ(c.control.functions.size(), 2u);
    EXPECT_EQ(c.control.functions[0].locations.size(), 2u);
    EXPECT_EQ(c.control.functions[0].radius, 0.03);
    EXPECT_EQ(c.control.functions[1].type, "elevation");
    EXPECT_EQ(c.schemes.kernel, "original");
    EXPECT_EQ(c.schemes.radiusGradient, 2.2);
    EXPECT_EQ(c.schemes.pressureSource, "density");
    EXPECT_EQ(c.schemes.gamma, 0.05);
    EXPECT_EQ(c.schemes.surfaceDetection, "numberDensity");
    EXPECT_EQ(c.schemes.pressureGradient, "symmetric");
    EXPECT_FALSE(c.schemes.collision);
    EXPECT_EQ(c.schemes.collisionCoefficient, 0.3);
    EXPECT_EQ(c.pressureSolver.solver, "CG");
    EXPECT_EQ(c.pressureSolver.maxIter, 50);
    EXPECT_EQ(c.physics.rho, 998);
    EXPECT_EQ(c.physics.nu, 1e-5);
    ASSERT_EQ(c.motions.size(), 1u);
    EXPECT_EQ(c.motionIndex(c.particles.regions[1]), 0);
    EXPECT_EQ(c.particles.regions[1].dummyLayers, 3);
    // d(t) = A sin(w t + phase): the seed's x = -A cos(w t).
    EXPECT_NEAR(c.motions[0].displacement(0.3)[0], -0.0575 * std::cos(4.49 * 0.3), 1e-8);
}

TEST(CaseErrors, UnknownKeywordListsTheValidOnes) {
    auto files = test::smallCase2D();
    files["system/controlDict"] = "startTime 0;\nendTime 1;\ndeltaT 0.1;\nwriteIntervall 1;\n";
    EXPECT_EQ(
        caseError(files, "case-unknown-key"),
        "system/controlDict:4: unknown keyword 'writeIntervall' in this file; valid: application startFrom "
        "startTime stopAt endTime deltaT adjustTimeStep maxCo maxIsolatedCo maxDeltaT writeControl "
        "writeInterval writeFormat purgeWrite maxStepRetries maxSpeedJump lostParticles maxLostFraction "
        "backend functions");
}

// Issue 12, finding 12: what happens to a fluid particle that leaves the domain, and how many may.
TEST(CaseErrors, LostParticleSettingsAreChecked) {
    auto files = test::smallCase2D();
    files["system/controlDict"] += "lostParticles keep;\n";
    EXPECT_EQ(caseError(files, "case-lost-choice"),
              "system/controlDict:9: unknown lostParticles 'keep'; valid: remove stop");
    for (const char* bad : {"-0.1", "1.5", "nan"}) {
        files = test::smallCase2D();
        files["system/controlDict"] += std::string("maxLostFraction ") + bad + ";\n";
        EXPECT_NE(caseError(files, "case-lost-fraction").find("maxLostFraction"), std::string::npos) << bad;
    }
    files = test::smallCase2D();
    EXPECT_TRUE(readCase(test::writeCase("case-lost-default", files)).control.removeLostParticles);
    EXPECT_EQ(readCase(test::writeCase("case-lost-default", files)).control.maxLostFraction, 0.01);
    files["system/controlDict"] += "lostParticles stop;\nmaxLostFraction 0;\n";
    const Case c = readCase(test::writeCase("case-lost-set", files));
    EXPECT_FALSE(c.control.removeLostParticles);
    EXPECT_EQ(c.control.maxLostFraction, 0);
}

TEST(CaseErrors, UnknownChoiceListsTheValidOnes) {
    auto files = test::smallCase2D();
    files["system/mpsSolution"] = "solvers\n{\n    p { solver BiCG; }\n}\n";
    EXPECT_EQ(caseError(files, "case-bad-solver"),
              "system/mpsSolution:3: unknown solver 'BiCG'; valid: BiCGSTAB CG direct");
    files = test::smallCase2D();
    files["system/mpsSchemes"] = "kernel improved;\nsurfaceDetection { type asymetry; }\n";
    EXPECT_EQ(caseError(files, "case-bad-detection"),
              "system/mpsSchemes:2: unknown type 'asymetry'; valid: numberDensity asymmetry");
    files = test::smallCase2D();
    files["system/mpsSolution"] = "solvers\n{\n    p { solver CG; operator dense; }\n}\n";
    EXPECT_EQ(caseError(files, "case-bad-operator"),
              "system/mpsSolution:3: unknown operator 'dense'; valid: CSR matrixFree");
}

TEST(Case, TheOperatorIsCsrUnlessMatrixFreeIsAsked) {
    auto files = test::smallCase2D();
    EXPECT_EQ(readCase(test::writeCase("case-operator-default", files)).pressureSolver.matrixOperator, "CSR");
    files["system/mpsSolution"] = "solvers { p { solver CG; operator matrixFree; } }\n";
    EXPECT_EQ(readCase(test::writeCase("case-operator-set", files)).pressureSolver.matrixOperator, "matrixFree");
}

TEST(Case, MultigridSettingsAreReadAndChecked) {
    auto files = test::smallCase2D();
    files["system/mpsSolution"] =
        "solvers { p { solver CG; preconditioner multigrid;\n"
        "multigrid { cycle coarseFirst; sweeps 2; omega 0.7; coarseCorrection 1.2; maxLevels 4; } } }\n";
    const PressureSolverSettings s = readCase(test::writeCase("case-multigrid", files)).pressureSolver;
    EXPECT_EQ(s.preconditioner, "multigrid");
    EXPECT_EQ(s.multigrid.cycle, "coarseFirst");
    EXPECT_EQ(s.multigrid.sweeps, 2);
    EXPECT_EQ(s.multigrid.omega, 0.7);
    EXPECT_EQ(s.multigrid.coarseCorrection, 1.2);
    EXPECT_EQ(s.multigrid.maxLevels, 4);
    files["system/mpsSolution"] = "solvers { p { solver CG; preconditioner multigrid; } }\n";
    const MultigridSettings defaults = readCase(test::writeCase("case-multigrid-default", files)).pressureSolver.multigrid;
    EXPECT_EQ(defaults.cycle, "smoothFirst");
    EXPECT_EQ(defaults.sweeps, 1);
    EXPECT_EQ(defaults.coarseCorrection, 1.5);
    files["system/mpsSolution"] =
        "solvers { p { solver CG; preconditioner multigrid; multigrid { cycle coarseFirst; } } }\n";
    EXPECT_EQ(readCase(test::writeCase("case-multigrid-coarse-first", files)).pressureSolver.multigrid.coarseCorrection,
              1.25);
    for (const auto& [entry, message] : std::vector<std::pair<std::string, std::string>>{
             {"cycle W;", "smoothFirst"},
             {"sweeps 0;", "sweeps must lie in [1, 20]"},
             {"omega 1.5;", "omega must lie in (0, 1]"},
             {"coarseCorrection 2;", "coarseCorrection must lie in (0, 2)"},
             {"maxLevels 1;", "maxLevels must lie in [2, 30]"},
             {"smoother GaussSeidel;", "unknown keyword 'smoother'"}}) {
        files["system/mpsSolution"] =
            "solvers { p { solver CG; preconditioner multigrid;\nmultigrid { " + entry + " } } }\n";
        const std::string error = caseError(files, "case-multigrid-bad");
        EXPECT_NE(error.find("system/mpsSolution:2"), std::string::npos) << error;
        EXPECT_NE(error.find(message), std::string::npos) << error;
    }
}

TEST(CaseErrors, SyntaxErrorNamesFileAndLine) {
    auto files = test::smallCase2D();
    files["system/particleDict"] = "dimensions 2;\nspacing 0.01\nregions { }\n";
    EXPECT_EQ(caseError(files, "case-syntax"),
              "system/particleDict:3: expected ';' in the value of 'spacing', got '{'");
}

TEST(CaseErrors, RegionProblems) {
    auto files = test::smallCase2D();
    files["system/particleDict"] =
        "dimensions 3;\nspacing 0.01;\nregions {\n water { type fluid; shape box; min (0 0); max (1 1); "
        "}\n}\n";
    EXPECT_EQ(caseError(files, "case-2d-vector-in-3d"),
              "system/particleDict:4: 'min' needs (x y z) in a 3D case");
    files["system/particleDict"] =
        "dimensions 2;\nspacing 0.01;\nregions {\n tank { type wall; shape container; min (0 0); max (1 1);\n"
        "   motion shake; }\n water { type fluid; shape box; min (0 0); max (0.5 0.5); }\n}\n";
    EXPECT_EQ(caseError(files, "case-unknown-motion"),
              "system/particleDict:5: unknown motion 'shake' in region 'tank'; valid: (none: "
              "constant/dynamicMotionDict defines none)");
    files["system/particleDict"] =
        "dimensions 2;\nspacing 0.01;\nregions {\n water { type fluid; shape container; min (0 0); max (1 "
        "1); }\n}\n";
    EXPECT_EQ(caseError(files, "case-fluid-container"),
              "system/particleDict:4: unknown shape 'container'; valid: box");
    files["system/particleDict"] =
        "dimensions 2;\nspacing 0.01;\nregions {\n water { type fluid; shape box; min (0 0); max (1 1); "
        "wallLayers 2; }\n}\n";
    EXPECT_EQ(caseError(files, "case-fluid-layers"),
              "system/particleDict:4: unknown keyword 'wallLayers' in dictionary 'regions.water'; valid: "
              "type shape min "
              "max");
}

TEST(CaseErrors, MissingFileAndValues) {
    auto files = test::smallCase2D();
    files.erase("constant/g");
    EXPECT_EQ(caseError(files, "case-no-g"),
              "missing case file '" +
                  (std::filesystem::temp_directory_path() / ("clmps-test-" + std::to_string(::getpid())) /
                   "case-no-g/constant/g")
                      .string() +
                  "'");
    files = test::smallCase2D();
    files["system/controlDict"] = "endTime 1;\ndeltaT -0.1;\nwriteInterval 1;\n";
    EXPECT_EQ(caseError(files, "case-negative-dt"), "system/controlDict:2: deltaT must be > 0");
}

// Issue 12, finding 2: times that cannot make a run that ends looped forever,
// a frame every step. Each is refused at the key that breaks the bound.
TEST(CaseErrors, TimesWithWhichARunCannotEndAreRefused) {
    auto controlDict = [](const std::string& lines) {
        auto files = test::smallCase2D();
        files["system/controlDict"] = lines + "\nbackend { type cpu; }\n";
        return files;
    };
    EXPECT_EQ(caseError(controlDict("startTime -1e300;\nendTime 0.3;\ndeltaT 1e-4;\nwriteControl timeStep;\n"
                                    "writeInterval 10;"),
                        "case-time-far"),
              "system/controlDict:1: startTime -1e+300 s lies beyond +-1e+09 s, where the clock's steps are "
              "lost to rounding");
    // Within the bound, a step too small for the time it is taken at (1e9 + 1e-4 == 1e9 + 1e-4 - 1e-7).
    EXPECT_EQ(caseError(controlDict("startTime 9e8;\nendTime 9.0000001e8;\ndeltaT 1e-4;\nwriteControl "
                                    "timeStep;\nwriteInterval 10;"),
                        "case-time-late"),
              "system/controlDict:2: deltaT 0.0001 s is lost to rounding at the run's times (endTime 9e+08 s): "
              "a step must be at least 1e-12 of them, or the clock does not advance");
    EXPECT_EQ(caseError(controlDict("endTime 1;\ndeltaT 1e-300;\nwriteControl timeStep;\nwriteInterval 10;"),
                        "case-tiny-step"),
              "system/controlDict:2: deltaT 1e-300 s makes 1e+300 steps from startTime 0 to endTime 1 s; at "
              "most 1e+09");
    EXPECT_EQ(caseError(controlDict("endTime 1;\ndeltaT 1e-4;\nadjustTimeStep yes;\nmaxDeltaT 1e-300;\n"
                                    "writeControl timeStep;\nwriteInterval 10;"),
                        "case-tiny-max"),
              "system/controlDict:4: maxDeltaT 1e-300 s makes 1e+300 steps from startTime 0 to endTime 1 s; at "
              "most 1e+09");
    EXPECT_EQ(caseError(controlDict("endTime 1;\ndeltaT 1e-4;\nadjustTimeStep yes;\n"
                                    "writeControl adjustableRunTime;\nwriteInterval 1e-300;"),
                        "case-tiny-write"),
              "system/controlDict:5: writeInterval 1e-300 s makes 1e+300 steps from startTime 0 to endTime 1 s; "
              "at most 1e+09");
    EXPECT_EQ(caseError(controlDict("endTime 1;\ndeltaT 1e-4;\nadjustTimeStep yes;\nmaxCo 1e-300;\n"
                                    "writeControl timeStep;\nwriteInterval 10;"),
                        "case-tiny-co"),
              "system/controlDict:4: maxCo must lie in [0.001, 10]");
    EXPECT_EQ(caseError(controlDict("endTime 1;\ndeltaT 1e-4;\nadjustTimeStep yes;\nmaxIsolatedCo 0;\n"
                                    "writeControl timeStep;\nwriteInterval 10;"),
                        "case-zero-isolated-co"),
              "system/controlDict:4: maxIsolatedCo must lie in [0.001, 10]");
    EXPECT_EQ(caseError(controlDict("endTime 1;\ndeltaT 1e-4;\nwriteControl timeStep;\nwriteInterval 1e300;"),
                        "case-huge-interval"),
              "system/controlDict:4: writeInterval counts steps with writeControl timeStep: it must be a whole "
              "number, at most 1e15");
    // A fixed step that writes at every step of a runTime interval smaller than it still ends: accepted.
    EXPECT_EQ(caseError(controlDict("endTime 0.01;\ndeltaT 1e-3;\nwriteControl runTime;\nwriteInterval 1e-300;"),
                        "case-every-step"),
              "no error");
}

// Issue 12, findings 3-6: numbers that are not finite or make no run, and
// region sets without fluid, with fluid outside the tank or too small for a
// particle, or with more particles than a machine holds, are refused at the
// key, before anything is made.
TEST(CaseErrors, NumbersAndRegionsThatMakeNoRunAreRefused) {
    auto with = [](const std::string& file, const std::string& text) {
        auto files = test::smallCase2D();
        files[file] = text;
        return files;
    };
    EXPECT_EQ(caseError(with("constant/g", "value (0 nan 0);\n"), "case-g-nan"),
              "constant/g:1: keyword 'value' expects a vector of finite numbers like (x y z), got '( 0 nan 0 )'");
    EXPECT_EQ(caseError(with("constant/transportProperties", "rho nan;\nnu 1e-6;\n"), "case-rho-nan"),
              "constant/transportProperties:1: keyword 'rho' expects a number, got 'nan'");
    EXPECT_EQ(caseError(with("constant/transportProperties", "rho 1e300;\nnu 1e-6;\n"), "case-rho-huge"),
              "constant/transportProperties:1: rho must lie in [0.001, 1e5] kg/m^3");
    EXPECT_EQ(caseError(with("constant/transportProperties", "rho [1 -3 0 0 0 0 0] inf;\nnu 1e-6;\n"),
                        "case-rho-inf"),
              "constant/transportProperties:1: keyword 'rho' expects a number, got '[ 1 -3 0 0 0 0 0 ] inf'");
    EXPECT_EQ(caseError(with("constant/transportProperties", "rho 1000;\nnu inf;\n"), "case-nu-inf"),
              "constant/transportProperties:2: keyword 'nu' expects a number, got 'inf'");
    const std::string tank = " tank { type wall; shape container; min (0 0); max (0.1 0.1); }\n";
    auto particles = [&](const std::string& spacing, const std::string& regions) {
        return with("system/particleDict", "dimensions 2;\nspacing " + spacing + ";\nregions {\n" + regions + "}\n");
    };
    EXPECT_EQ(caseError(particles("0.01", tank), "case-no-fluid"),
              "system/particleDict:3: 'regions' defines no fluid region");
    EXPECT_EQ(caseError(particles("0.01", tank + " water { type fluid; shape box; min (0.2 0); max (0.3 0.05); }\n"),
                        "case-fluid-outside"),
              "system/particleDict:5: fluid region 'water' is not inside a container: its box must lie within a "
              "container's min and max (or reach into its walls, not above an open top)");
    EXPECT_EQ(caseError(particles("0.01", tank + " water { type fluid; shape box; min (0 0); max (0.1 0.2); }\n"),
                        "case-fluid-above"),
              "system/particleDict:5: fluid region 'water' is not inside a container: its box must lie within a "
              "container's min and max (or reach into its walls, not above an open top)");
    EXPECT_EQ(caseError(particles("1e300", tank + " water { type fluid; shape box; min (0 0); max (0.1 0.05); }\n"),
                        "case-spacing-huge"),
              "system/particleDict:5: fluid region 'water' is 0.1 m in x, less than the spacing 1e+300 m: no "
              "particle fits");
    EXPECT_EQ(caseError(particles("5e-6", tank + " water { type fluid; shape box; min (0 0); max (0.1 0.05); }\n"),
                        "case-spacing-tiny"),
              "system/particleDict:2: spacing 5e-06 m makes about 6.0032e+08 particles, more than 2e+08 (about "
              "720.384 GB); a coarser spacing makes fewer");
}

// Issue 12, finding 9: an amplitude of 1e300 was reported as a particleDict domain of 4.6e18 cells.
TEST(CaseErrors, AMotionTooLargeIsRefusedInItsOwnFile) {
    auto files = test::smallCase2D();
    files["constant/dynamicMotionDict"] =
        "shake { type oscillatingLinear; amplitude (1e300 0 0); omega 12; phase 0; }\n";
    EXPECT_EQ(caseError(files, "case-motion-huge"),
              "constant/dynamicMotionDict:1: 'amplitude' must lie within +-1000 m");
}
