// Exact lattice counts and positions of generated regions, 2D and 3D.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "TestCase.hpp"
#include "particles/ParticleGenerator.hpp"

using namespace mps;

namespace {

Case caseWith(const std::string& particleDict, const std::string& name) {
    auto files = test::smallCase2D();
    files["system/particleDict"] = particleDict;
    return readCase(test::writeCase(name, files));
}

bool hasParticleAt(const Particles& p, ParticleType type, double x, double y, double z) {
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.type[i] == static_cast<int>(type) && std::abs(p.x[i] - x) < 1e-12 &&
            std::abs(p.y[i] - y) < 1e-12 && std::abs(p.z[i] - z) < 1e-12)
            return true;
    return false;
}

}  // namespace

TEST(ParticleGenerator, FluidAndContainer2D) {
    Case c = readCase(test::writeCase("gen-2d", test::smallCase2D()));
    Particles p = generateParticles(c);
    // Fluid 10 x 5; container 10 x 10 inside, 2 wall + 2 dummy layers, open top:
    // (10 + 8) x (10 + 4) lattice minus the 10 x 10 inside = 152, of which the
    // first two layers, 2 x 14 (floor) + 2 x 2 x 10 (sides) = 68, are wall.
    EXPECT_EQ(p.count(ParticleType::Fluid), 50u);
    EXPECT_EQ(p.count(ParticleType::Wall), 68u);
    EXPECT_EQ(p.count(ParticleType::Dummy), 84u);
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Fluid, 0.005, 0.005, 0));
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Fluid, 0.095, 0.045, 0));
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Wall, -0.005, -0.005, 0));   // inner corner
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Wall, 0.105, 0.095, 0));     // right wall, top
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Dummy, -0.035, -0.035, 0));  // outer corner
    EXPECT_FALSE(hasParticleAt(p, ParticleType::Wall, 0.105, 0.105, 0));    // open top
    // ids are the generation order, fluid first.
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p.id[i], static_cast<int>(i));
    EXPECT_EQ(p.type.front(), static_cast<int>(ParticleType::Fluid));
    EXPECT_TRUE(std::all_of(p.z.begin(), p.z.end(), [](double z) { return z == 0; }));
}

TEST(ParticleGenerator, FluidAndContainer3D) {
    Case c = caseWith(
        "dimensions 3; spacing 0.01;\nregions {\n"
        " water { type fluid; shape box; min (0 0 0); max (0.05 0.04 0.03); }\n"
        " tank { type wall; shape container; min (0 0 0); max (0.1 0.1 0.1); wallLayers 1; dummyLayers 1; "
        "}\n}\n",
        "gen-3d");
    Particles p = generateParticles(c);
    // 14 x 14 x 12 lattice minus the 10^3 inside = 1352; the first layer,
    // 12 x 12 x 11 - 10^3 = 584, is wall.
    EXPECT_EQ(p.count(ParticleType::Fluid), 60u);
    EXPECT_EQ(p.count(ParticleType::Wall), 584u);
    EXPECT_EQ(p.count(ParticleType::Dummy), 768u);
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Fluid, 0.045, 0.035, 0.025));
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Wall, 0.05 + 0.005, 0.105, 0.095));
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Dummy, -0.015, -0.015, -0.015));
}

TEST(ParticleGenerator, AContainerWithALidIsClosedByTheSameLayers) {
    auto files = test::smallCase2D();
    files["system/particleDict"] =
        "dimensions 2;\nspacing 0.01;\nregions {\n water { type fluid; shape box; min (0 0); max (0.1 0.12); }\n"
        " tank { type wall; shape container; min (0 0); max (0.1 0.1); wallLayers 2; dummyLayers 2; lid yes; }\n}\n";
    Particles p = generateParticles(readCase(test::writeCase("gen-lid", files)));
    // (10 + 8) x (10 + 8) lattice minus the 10 x 10 inside = 224, of which the
    // first two layers, 14 x 14 - 10 x 10 = 96, are wall. The fluid above the
    // inside (0.1 to 0.12 m) lies in the lid and is not made.
    EXPECT_EQ(p.count(ParticleType::Fluid), 100u);
    EXPECT_EQ(p.count(ParticleType::Wall), 96u);
    EXPECT_EQ(p.count(ParticleType::Dummy), 128u);
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Wall, 0.105, 0.105, 0));   // inner corner of the lid
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Wall, 0.045, 0.115, 0));   // the lid's second layer
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Dummy, 0.045, 0.135, 0));  // its outer layer
}

TEST(ParticleGenerator, FluidOverlappingWallsIsNotCreated) {
    Case c = caseWith(
        "dimensions 2; spacing 0.01;\nregions {\n"
        " water { type fluid; shape box; min (-0.03 0); max (0.1 0.05); }\n"
        " tank { type wall; shape container; min (0 0); max (0.1 0.1); wallLayers 2; dummyLayers 2; }\n"
        " block { type wall; shape box; min (0.04 0); max (0.08 0.03); wallLayers 1; }\n}\n",
        "gen-overlap");
    Particles p = generateParticles(c);
    // 13 x 5 fluid: the 3 x 5 inside the left wall and the 4 x 3 inside the block go.
    EXPECT_EQ(p.count(ParticleType::Fluid), 65u - 15u - 12u);
    // Block 4 x 3: its skin of one layer is wall, the 2 x 1 inside dummy.
    EXPECT_EQ(p.count(ParticleType::Wall), 68u + 10u);
    EXPECT_EQ(p.count(ParticleType::Dummy), 84u + 2u);
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Dummy, 0.055, 0.015, 0));
    EXPECT_FALSE(hasParticleAt(p, ParticleType::Fluid, 0.045, 0.005, 0));
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Fluid, 0.045, 0.035, 0));
}

TEST(ParticleGenerator, ContainerWallsSitOutsideAnInnerSizeThatIsNotAMultiple) {
    Case c = caseWith(
        "dimensions 2; spacing 0.01;\nregions {\n"
        " tank { type wall; shape container; min (0 0); max (0.095 0.05); wallLayers 1; dummyLayers 0; "
        "}\n water { type fluid; shape box; min (0 0); max (0.09 0.02); }\n}\n",
        "gen-odd-size");
    Particles p = generateParticles(c);
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Wall, 0.095 + 0.005, 0.045, 0));
    EXPECT_TRUE(hasParticleAt(p, ParticleType::Wall, -0.005, 0.045, 0));
    for (std::size_t i = 0; i < p.size(); ++i)
        EXPECT_TRUE(p.type[i] == MPS_FLUID || p.x[i] < 0 || p.x[i] > 0.095 || p.y[i] < 0);
}

TEST(ParticleGenerator, DomainGrowsTheBoundingBox) {
    Case c = readCase(test::writeCase("gen-domain", test::smallCase2D()));
    Particles p = generateParticles(c);
    Vector3 lo, hi;
    simulationDomain(c, p, lo, hi);
    // Bounding box x [-0.035, 0.135], y [-0.035, 0.095]; grown by its largest side 0.17.
    EXPECT_NEAR(lo[0], -0.035 - 0.17, 1e-12);
    EXPECT_NEAR(hi[1], 0.095 + 0.17, 1e-12);
}
