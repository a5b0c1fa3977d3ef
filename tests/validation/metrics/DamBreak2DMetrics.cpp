#include "DamBreak2DMetrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "formulas/ParticleTypes.h"
#include "mps/ParticleSampler.hpp"
#include "run/FunctionObjects.hpp"

namespace mps::metrics {

double frontPosition(const Particles& p, double l0) {
    std::vector<std::size_t> fluid;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.type[i] == MPS_FLUID) fluid.push_back(i);
    std::sort(fluid.begin(), fluid.end(), [&](std::size_t i, std::size_t j) { return p.x[i] > p.x[j]; });
    for (std::size_t i : fluid) {
        for (std::size_t j : fluid)
            if (j != i && std::hypot(p.x[j] - p.x[i], p.y[j] - p.y[i]) < 2.1 * l0) return p.x[i] + l0 / 2;
    }
    return 0;
}

double columnHeight(const Case& c, const Particles& p, double wallX) {
    FunctionObjectSettings wall;
    wall.type = "elevation";
    wall.locations = {Vector3{wallX, 0, 0}};
    HostSampler sampler(p);
    return surfaceElevations(c, wall, sampler)[0];
}

MartinMoyce compareWithMartinMoyce(const CaseOutput& run) {
    constexpr double g = 9.81;
    // The front and the column are read from the restart states: without them there is nothing to compare.
    if (run.states.size() < 2)
        throw std::runtime_error("the dam break's front and height need two restart states or more in " +
                                 (run.dir / "restart").string());
    const RegionSettings& water = fluidRegion(run.c);
    MartinMoyce m;
    m.a = water.max[0] - water.min[0];
    m.l0 = run.c.particles.spacing;
    for (const RestartState& s : run.states) {
        m.front.emplace_back(s.time * std::sqrt(2 * g / m.a), frontPosition(s.particles, m.l0) / m.a);
        const double height = columnHeight(run.c, s.particles, water.min[0]);
        m.height.emplace_back(s.time * std::sqrt(g / m.a), height / (2 * m.a));
    }
    const auto table2 = readValidationTable("mm1952_n2_2_front_table2.csv");
    const auto table6 = readValidationTable("mm1952_n2_2_height_table6.csv");
    // The height to tau = 2.5 at most (t = 0.3 s at a = 0.146 m): later, the surge that this tank's far wall,
    // 4a away, reflects (the front reaches it at T = 3.1) runs back along the floor; Martin & Moyce's tank was
    // longer (their Table 2 goes past Z = 4).
    m.heightEnd = std::min(m.height.back().first, heightTauEnd);
    m.frontRaw = compareCurves(m.front, table2, 3.0, 0);
    m.frontFit = bestShift(m.front, table2, 3.0, 0.6);
    m.heightRaw = compareCurves(m.height, table6, m.heightEnd, 0);
    m.heightFit = bestShift(m.height, table6, m.heightEnd, 0.6);
    return m;
}

}  // namespace mps::metrics
