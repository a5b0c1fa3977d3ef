#include "Particles.hpp"

#include <algorithm>

namespace mps {

void Particles::add(double px, double py, double pz, ParticleType t, int motionIndex) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    u.push_back(0);
    v.push_back(0);
    w.push_back(0);
    p.push_back(0);
    n.push_back(0);
    surface.push_back(0);
    type.push_back(static_cast<std::int32_t>(t));
    id.push_back(static_cast<std::int32_t>(id.size()));
    motion.push_back(motionIndex);
    homeX.push_back(px);
    homeY.push_back(py);
    homeZ.push_back(pz);
}

std::size_t Particles::count(ParticleType t) const {
    return static_cast<std::size_t>(std::count(type.begin(), type.end(), static_cast<std::int32_t>(t)));
}

const char* particleTypeName(int type) {
    switch (type) {
        case MPS_FLUID:
            return "fluid";
        case MPS_WALL:
            return "wall";
        case MPS_DUMMY:
            return "dummy";
        default:
            return "unknown";
    }
}

}  // namespace mps
