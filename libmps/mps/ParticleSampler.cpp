#include "ParticleSampler.hpp"

namespace mps {

std::vector<std::vector<ParticleSample>> gatherFrom(const Particles& s, const SampleQuery& query) {
    const bool is3D = s.dimensions == 3;
    const double r2 = query.radius * query.radius;
    std::vector<std::vector<ParticleSample>> found(query.points.size());
    for (std::size_t q = 0; q < query.points.size(); ++q) {
        const Vector3& c = query.points[q];
        for (std::size_t i = 0; i < s.size(); ++i) {
            const double dx = s.x[i] - c[0], dy = s.y[i] - c[1], dz = s.z[i] - c[2];
            double d2 = dx * dx;
            if (is3D || !query.horizontal) d2 += dy * dy;
            if (is3D && !query.horizontal) d2 += dz * dz;
            if (d2 <= r2)
                found[q].push_back({static_cast<std::int32_t>(i), s.type[i], s.x[i], s.y[i], s.z[i], s.p[i]});
        }
    }
    return found;
}

}  // namespace mps
