#pragma once
// Gathering the particles near given points, where the state lives: function
// objects (probes, elevation) read back these few particles, not the state.

#include <cstdint>
#include <vector>

#include "Vector3.hpp"
#include "particles/Particles.hpp"

namespace mps {

struct ParticleSample {
    std::int32_t index;  // in the backend's order
    std::int32_t type;
    double x, y, z, p;
};

struct SampleQuery {
    std::vector<Vector3> points;
    double radius = 0;
    // Measure distance in the horizontal only (x in 2D; x, y in 3D): a column.
    bool horizontal = false;
};

class ParticleSampler {
  public:
    virtual ~ParticleSampler() = default;
    // For each point, the particles within the radius, in ascending index.
    virtual std::vector<std::vector<ParticleSample>> gather(const SampleQuery& query) = 0;
};

// The same, by brute force over a state held on the host.
std::vector<std::vector<ParticleSample>> gatherFrom(const Particles& particles, const SampleQuery& query);

class HostSampler : public ParticleSampler {
  public:
    explicit HostSampler(const Particles& particles) : particles_(particles) {}
    std::vector<std::vector<ParticleSample>> gather(const SampleQuery& query) override {
        return gatherFrom(particles_, query);
    }

  private:
    const Particles& particles_;
};

}  // namespace mps
