#include "HydrostaticMetrics.hpp"

#include <algorithm>
#include <cmath>

#include "SampleStatistics.hpp"
#include "formulas/ParticleTypes.h"

namespace mps::metrics {

Hydrostatic compareWithHydrostatic(const CaseOutput& run, const std::string& probes, double from) {
    const Case& c = run.c;
    const int up = c.particles.dimensions == 3 ? 2 : 1;
    const double g = std::fabs(c.physics.g[up]);
    const RegionSettings& water = fluidRegion(c);
    Hydrostatic h;
    h.depth = water.max[up] - water.min[up];
    h.from = from;
    h.waveSpeed = std::sqrt(g * h.depth);
    h.largestSpeed = largestFluidSpeed(run.log);

    // The tank: the inner volume of the case's container (else the fluid region), half a spacing of slack
    // below and at the sides.
    const RegionSettings* tank = findContainer(c);
    if (!tank) tank = &water;
    const double l0 = c.particles.spacing;
    for (const RestartState& s : run.states)
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            if (s.particles.type[i] != MPS_FLUID) continue;
            const double x[3] = {s.particles.x[i], s.particles.y[i], s.particles.z[i]};
            for (int a = 0; a < c.particles.dimensions; ++a)
                if (x[a] < tank->min[a] - l0 / 2 || x[a] > tank->max[a] + (a == up ? 0 : l0 / 2)) {
                    ++h.outside;
                    break;
                }
        }

    const Series series = readSeries(run.dir, probes, "p");
    const FunctionObjectSettings* settings = &functionObject(c, probes);
    for (std::size_t k = 0; k < series.columns.size() && k < settings->locations.size(); ++k) {
        ProbeStatistics p;
        p.height = settings->locations[k][up];
        p.expected = c.physics.rho * g * (water.max[up] - p.height);
        std::vector<double> values;
        for (std::size_t row = 0; row < series.time.size(); ++row)
            if (series.time[row] >= from) values.push_back(series.columns[k][row]);
        const SampleStatistics window = sampleStatistics(values);
        p.lowest = window.lowest;
        p.highest = window.highest;
        p.mean = window.mean;
        p.noise = window.noise;
        p.zeroFraction = window.zeroFraction;
        h.samples = window.samples;
        h.probes.push_back(p);
    }
    return h;
}

}  // namespace mps::metrics
