#include "Particles.hpp"

#include <algorithm>
#include <stdexcept>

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

// The values between two dropped ones move down in one copy each; those before the first stay where they are,
// so a lost particle or two of a million moves only the values after them, as a few memmoves (an element-wise
// loop over the flags took ~45 ms an event at 1.4 M particles on a GPU machine's host).
template <class T>
void keepUndropped(std::vector<T>& values, const std::vector<std::size_t>& dropped, std::size_t size) {
    if (values.size() != size || dropped.empty()) return;  // an array the state does not fill (n before a step)
    auto to = values.begin() + static_cast<std::ptrdiff_t>(dropped.front());
    for (std::size_t k = 0; k < dropped.size(); ++k) {
        const std::size_t from = dropped[k] + 1, end = k + 1 < dropped.size() ? dropped[k + 1] : size;
        to = std::copy(values.begin() + static_cast<std::ptrdiff_t>(from),
                       values.begin() + static_cast<std::ptrdiff_t>(end), to);
    }
    values.erase(to, values.end());
}

}  // namespace

void Particles::remove(const std::vector<std::size_t>& dropped) {
    const std::size_t count = size();
    if (!dropped.empty() && dropped.back() >= count)
        throw std::logic_error("Particles::remove: an index past the particles");
    for (auto* a : {&x, &y, &z, &u, &v, &w, &p, &n, &homeX, &homeY, &homeZ}) keepUndropped(*a, dropped, count);
    for (auto* a : {&surface, &type, &id, &motion}) keepUndropped(*a, dropped, count);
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
