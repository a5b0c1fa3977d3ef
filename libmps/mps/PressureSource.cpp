#include "PressureSource.hpp"

#include "formulas/PressureGradient.h"
#include "formulas/PressureSource.h"

namespace mps {

namespace {

// The pair term of a velocity sum (mps_divergence_add, mps_density_rate_add).
using VelocityPairTerm = void (*)(double*, int, double, double, double, double, double, double, double, double);

// sum_j term(r_j - r_i, u_j - u_i) over the neighbours within `re`.
double velocityPairSum(VelocityPairTerm term, const MpsModel& m, double re, const NeighbourList& neighbours,
                       const Particles& s, std::size_t i) {
    const int kernel = static_cast<int>(m.kernel);
    const double re2 = re * re;
    double sum = 0;
    for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
        const double dx = s.x[*j] - s.x[i], dy = s.y[*j] - s.y[i], dz = s.z[*j] - s.z[i];
        const double r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= re2) continue;
        term(&sum, kernel, re, r2, dx, dy, dz, s.u[*j] - s.u[i], s.v[*j] - s.v[i], s.w[*j] - s.w[i]);
    }
    return sum;
}

// sum_j W'(r_ij) (r_j - r_i).(u_j - u_i) / r_ij over the neighbours within the number-density radius.
double densityRate(const MpsModel& m, const NeighbourList& neighbours, const Particles& s, std::size_t i) {
    return velocityPairSum(mps_density_rate_add, m, m.reNumberDensity, neighbours, s, i);
}

}  // namespace

double numberDensityRate(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                         std::size_t i) {
    return densityRate(k.model, neighbours, s, i);
}

double velocityDivergence(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                          std::size_t i) {
    // sum_j (u_j - u_i).(r_j - r_i) / r_ij^2 W(r_ij) over the neighbours within the gradient radius.
    const double sum = velocityPairSum(mps_divergence_add, k.model, k.model.reGradient, neighbours, s, i);
    return mps_velocity_divergence(mps_gradient_scale(k.dimensions, k.model.n0Gradient), sum);
}

void pressureSource(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                    const std::vector<double>& numberDensity, double dt, std::vector<double>& source) {
    const MpsModel& m = k.model;
    const int scheme = static_cast<int>(m.source);
    const double densityFactor = mps_density_source_factor(m.rho, dt);
    const double gamma = mps_mixed_gamma(m.gamma, m.referenceDeltaT, dt);
    const double divergenceFactor = mps_divergence_source_factor(gamma, m.rho, dt);
    const double rateFactor = mps_rate_source_factor(m.rho, dt);
    source.resize(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double divergence =
            mps_source_needs_divergence(scheme, s.type[i]) ? velocityDivergence(k, neighbours, s, i) : 0;
        const double rate =
            mps_source_needs_rate(scheme, s.type[i]) ? densityRate(m, neighbours, s, i) : 0;
        source[i] = mps_pressure_source(scheme, s.type[i], numberDensity[i], m.n0NumberDensity, densityFactor,
                                        divergenceFactor, gamma, divergence, rateFactor, m.rateNorm, rate);
    }
}

}  // namespace mps
