// Particles::remove: the particles dropped go, the others keep their order
// in every array, wherever the first dropped one lies.

#include <gtest/gtest.h>

#include "particles/Particles.hpp"

using namespace mps;

namespace {

Particles sixParticles() {
    Particles s;
    for (int i = 0; i < 6; ++i) s.add(i, 10 + i, 20 + i, i % 2 ? ParticleType::Wall : ParticleType::Fluid, i - 1);
    for (int i = 0; i < 6; ++i) {
        s.u[i] = 30 + i;
        s.p[i] = 40 + i;
    }
    return s;
}

}  // namespace

TEST(Particles, RemoveKeepsTheOthersInOrderInEveryArray) {
    for (const std::vector<int>& dropped : {std::vector<int>{1, 4}, {0}, {5}, {0, 1, 2, 3, 4, 5}, {}}) {
        Particles s = sixParticles();
        std::vector<bool> drop(6, false);
        for (int i : dropped) drop[i] = true;
        s.remove(std::vector<std::size_t>(dropped.begin(), dropped.end()));
        std::vector<int> kept;
        for (int i = 0; i < 6; ++i)
            if (!drop[i]) kept.push_back(i);
        ASSERT_EQ(s.size(), kept.size());
        for (std::size_t k = 0; k < kept.size(); ++k) {
            const int i = kept[k];
            EXPECT_EQ(s.x[k], i);
            EXPECT_EQ(s.y[k], 10 + i);
            EXPECT_EQ(s.homeZ[k], 20 + i);
            EXPECT_EQ(s.u[k], 30 + i);
            EXPECT_EQ(s.p[k], 40 + i);
            EXPECT_EQ(s.id[k], i);
            EXPECT_EQ(s.motion[k], i - 1);
            EXPECT_EQ(s.type[k], static_cast<int>(i % 2 ? ParticleType::Wall : ParticleType::Fluid));
        }
    }
}

TEST(Particles, RemoveLeavesAnArrayTheStateDoesNotFill) {
    Particles s = sixParticles();
    s.n.clear();  // n before a step
    s.remove({2});
    EXPECT_EQ(s.size(), 5u);
    EXPECT_TRUE(s.n.empty());
}
