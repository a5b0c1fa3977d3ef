#include "Collision.hpp"

#include <cmath>

#include "mps_common.h"

namespace mps {

std::size_t collide(const StepConstants& k, const CellList& cells, double dt, Particles& s,
                    std::vector<double> (&du)[3]) {
    const MpsModel& m = k.model;
    const std::size_t n = s.size();
    const double massShare = (1 + m.collisionCoefficient) * 0.5;  // (1 + e) m_j / (m_i + m_j), equal masses
    for (auto& d : du) d.assign(n, 0.0);
    std::size_t changed = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (s.type[i] != MPS_FLUID) continue;
        cells.forEachNear(s.x[i], s.y[i], s.z[i], m.collisionDistance, [&](std::uint32_t j) {
            if (j == i) return;
            const double e[3] = {s.x[j] - s.x[i], s.y[j] - s.y[i], s.z[j] - s.z[i]};
            const double r = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            if (r <= 0) return;  // coincident: no direction to push along
            const double approach =
                ((s.u[i] - s.u[j]) * e[0] + (s.v[i] - s.v[j]) * e[1] + (s.w[i] - s.w[j]) * e[2]) / r;
            if (approach <= 0) return;
            for (int a = 0; a < 3; ++a) du[a][i] -= massShare * approach * e[a] / r;
        });
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (du[0][i] == 0 && du[1][i] == 0 && du[2][i] == 0) continue;
        ++changed;
        s.u[i] += du[0][i];
        s.v[i] += du[1][i];
        s.w[i] += du[2][i];
        s.x[i] += dt * du[0][i];
        s.y[i] += dt * du[1][i];
        s.z[i] += dt * du[2][i];
    }
    return changed;
}

}  // namespace mps
