#include "SurfacePressure.hpp"

#include "formulas/PressureGradient.h"
#include "formulas/SurfacePressure.h"

namespace mps {

void surfacePressure(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                     const std::vector<std::int32_t>& surface, std::vector<double>& value) {
    const MpsModel& m = k.model;
    if (!m.extrapolatesSurface()) {
        value.clear();  // all 0 (assemblePressureEquation's empty case)
        return;
    }
    value.assign(s.size(), 0.0);
    const int kernel = static_cast<int>(m.kernel);
    const double re = m.reGradient, re2 = re * re;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (!surface[i] || s.type[i] != MPS_FLUID) continue;
        mps_surface_sum sum = mps_surface_sum_zero();
        for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
            if (!mps_gradient_takes(s.type[*j], surface[*j])) continue;
            const double dx = s.x[*j] - s.x[i], dy = s.y[*j] - s.y[i], dz = s.z[*j] - s.z[i];
            const double r2 = dx * dx + dy * dy + dz * dz;
            if (r2 < re2) mps_surface_pressure_add(&sum, kernel, re, r2, dx, dy, dz, s.p[i], s.p[*j]);
        }
        value[i] = mps_surface_pressure(s.type[i], k.dimensions, m.surfaceDistance, sum);
    }
}

}  // namespace mps
