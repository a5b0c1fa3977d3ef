#include "Shifting.hpp"

#include "formulas/ParticleTypes.h"
#include "formulas/Shifting.h"
#include "formulas/PressureGradient.h"

namespace mps {

void shiftParticles(const StepConstants& k, const CellList& cells, Particles& s,
                    std::vector<double> (&scratch)[3]) {
    const MpsModel& m = k.model;
    const std::size_t n = s.size();
    const int kernel = static_cast<int>(m.kernel);
    const double re = m.reNumberDensity, re2 = re * re;
    const double scale = mps_gradient_scale(k.dimensions, m.n0NumberDensity);
    std::vector<double> shift[3] = {std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
                                    std::vector<double>(n, 0.0)};
    for (auto& d : scratch) d.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        if (s.type[i] != MPS_FLUID) continue;
        mps_shift_sum sum{};
        cells.forEachNear(s.x[i], s.y[i], s.z[i], re, [&](std::uint32_t j) {
            if (j == i) return;
            const double dx = s.x[j] - s.x[i], dy = s.y[j] - s.y[i], dz = s.z[j] - s.z[i];
            const double r2 = dx * dx + dy * dy + dz * dz;
            if (r2 >= re2) return;
            mps_shift_add(&sum, kernel, re, r2, dx, dy, dz, s.u[j] - s.u[i], s.v[j] - s.v[i], s.w[j] - s.w[i]);
        });
        double dr[3], du[3];
        mps_shift(&sum, m.n0NumberDensity, scale, m.shiftingBeta, m.shiftingStrength, m.maxShift, dr, du);
        for (int a = 0; a < 3; ++a) {
            shift[a][i] = dr[a];
            scratch[a][i] = du[a];
        }
    }
    // Applied after the loop: every particle's shift is from the arrangement before any.
    for (std::size_t i = 0; i < n; ++i) {
        s.x[i] += shift[0][i];
        s.y[i] += shift[1][i];
        s.z[i] += shift[2][i];
        s.u[i] += scratch[0][i];
        s.v[i] += scratch[1][i];
        s.w[i] += scratch[2][i];
    }
}

}  // namespace mps
