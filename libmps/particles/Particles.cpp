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

namespace {

// The values before `first` (the first dropped) stay where they are: a lost particle or two of a million
// moves only the values after it.
template <class T>
void keepUndropped(std::vector<T>& values, const std::vector<bool>& drop, std::size_t first) {
    if (values.size() != drop.size()) return;  // an array the state does not fill (n before a step)
    std::size_t kept = first;
    for (std::size_t i = first; i < values.size(); ++i)
        if (!drop[i]) values[kept++] = values[i];
    values.resize(kept);
}

}  // namespace

void Particles::remove(const std::vector<bool>& drop) {
    const std::size_t first = static_cast<std::size_t>(std::find(drop.begin(), drop.end(), true) - drop.begin());
    for (auto* a : {&x, &y, &z, &u, &v, &w, &p, &n, &homeX, &homeY, &homeZ}) keepUndropped(*a, drop, first);
    for (auto* a : {&surface, &type, &id, &motion}) keepUndropped(*a, drop, first);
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
