#include "PressureGradient.hpp"

#include "formulas/Kinematics.h"
#include "formulas/ParticleTypes.h"
#include "formulas/PressureGradient.h"

namespace mps {

namespace {

// sum_j (p_j - p_ref) r_ij / r_ij^2 W(r_ij) over the neighbours within the gradient radius that the
// gradient takes (fluid, and walls off the surface), and the corrective matrix's sum over them where the
// scheme is corrected: one walk, p_ref (the minimum's p_min) taken at its end (mps_gradient_sums).
void gradientSum(const MpsModel& m, const NeighbourList& neighbours, const Particles& s, std::size_t i,
                 double sum[3], double correction[6]) {
    const int kernel = static_cast<int>(m.kernel), scheme = static_cast<int>(m.gradient);
    const double re = m.reGradient, re2 = re * re;
    double reference = mps_gradient_reference(scheme, s.p[i]);
    const bool minimum = mps_gradient_uses_minimum(scheme), corrected = mps_gradient_is_corrected(scheme);
    mps_gradient_sums sums = {{0, 0, 0}, {0, 0, 0}};
    for (int c = 0; c < 6; ++c) correction[c] = 0;
    for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
        if (!mps_gradient_takes(s.type[*j], s.surface[*j])) continue;
        const double dx = s.x[*j] - s.x[i], dy = s.y[*j] - s.y[i], dz = s.z[*j] - s.z[i];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= re2) continue;
        if (minimum) mps_lower_reference(&reference, s.p[*j]);
        mps_gradient_sums_add(&sums, kernel, re, r2, dx, dy, dz, s.p[*j]);
        if (corrected) mps_correction_add(correction, kernel, re, r2, dx, dy, dz);
    }
    mps_gradient_difference(&sums, reference, sum);
}

}  // namespace

void pressureGradient(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                      std::size_t i, double gradient[3]) {
    double sum[3], correction[6];
    gradientSum(k.model, neighbours, s, i, sum, correction);
    const double scale = mps_gradient_scale(k.dimensions, k.model.n0Gradient);
    mps_pressure_gradient(static_cast<int>(k.model.gradient), k.dimensions, scale, sum, correction, gradient);
}

void correctByPressure(const StepConstants& k, const NeighbourList& neighbours, double dt, Particles& s,
                       std::vector<double> (&gradient)[3]) {
    const std::size_t n = s.size();
    for (auto& g : gradient) g.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        if (s.type[i] != MPS_FLUID) continue;
        double g[3];
        pressureGradient(k, neighbours, s, i, g);
        for (int a = 0; a < 3; ++a) gradient[a][i] = g[a];
    }
    // Applied after the loop: positions inside the gradient are those of the prediction.
    const double rho = k.model.rho;
    for (std::size_t i = 0; i < n; ++i) {
        if (s.type[i] != MPS_FLUID) continue;
        mps_change_velocity(&s.x[i], &s.u[i], dt, mps_velocity_correction(dt, rho, gradient[0][i]));
        mps_change_velocity(&s.y[i], &s.v[i], dt, mps_velocity_correction(dt, rho, gradient[1][i]));
        mps_change_velocity(&s.z[i], &s.w[i], dt, mps_velocity_correction(dt, rho, gradient[2][i]));
    }
}

}  // namespace mps
