#pragma once
// Still water against p = rho g (h - y): the probes' mean, noise and range
// after the settling time, the largest fluid speed (all of it spurious) and
// the fluid that left the tank.

#include "CaseOutput.hpp"

namespace mps::metrics {

struct ProbeStatistics {
    double height = 0;           // y (2D) or z (3D) of the probe, m
    double expected = 0;         // rho g (h - height), Pa
    double mean = 0, noise = 0;  // noise: standard deviation / mean of the per-step values
    double lowest = 0, highest = 0;
    double zeroFraction = 0;  // samples exactly 0 (a clamped negative solution)
};

struct Hydrostatic {
    double depth = 0;  // h, the top of the fluid region, m
    double from = 0;   // the settling time the statistics start after, s
    int samples = 0;   // per probe
    std::vector<ProbeStatistics> probes;
    double largestSpeed = 0;  // of any fluid particle in any step, m/s
    double waveSpeed = 0;     // sqrt(g h), m/s
    std::size_t outside = 0;  // fluid particles of the written states outside the tank (the container)
};

// The probes of the function object `probes` of a still-water case, the
// water at rest in its fluid region, from `from` seconds on.
Hydrostatic compareWithHydrostatic(const CaseOutput& run, const std::string& probes, double from);

}  // namespace mps::metrics
