#pragma once
// The particle state in structure-of-arrays form, as every backend keeps it.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "formulas/ParticleTypes.h"

namespace mps {

// The types of formulas/ParticleTypes.h, the one definition host and device share.
enum class ParticleType : int { Fluid = MPS_FLUID, Wall = MPS_WALL, Dummy = MPS_DUMMY };

// "fluid", "wall" or "dummy".
const char* particleTypeName(int type);

struct Particles {
    int dimensions = 3;
    std::vector<double> x, y, z;              // position, m
    std::vector<double> u, v, w;              // velocity, m/s
    std::vector<double> p;                    // pressure, Pa
    std::vector<double> n;                    // number density / n0
    std::vector<std::int32_t> surface;        // 1 on the free surface
    std::vector<std::int32_t> type;           // ParticleType
    std::vector<std::int32_t> id;             // index at generation (kept when others are taken out)
    std::vector<std::int32_t> motion;         // index into Case::motions, -1 fixed
    std::vector<double> homeX, homeY, homeZ;  // position at generation (t = 0)

    std::size_t size() const { return x.size(); }
    void add(double px, double py, double pz, ParticleType t, int motionIndex);
    std::size_t count(ParticleType t) const;
    // Takes out the particles of `dropped` (indices, ascending); the others keep their order.
    void remove(const std::vector<std::size_t>& dropped);
};

}  // namespace mps
