#pragma once
// system/particleDict: the initial geometry, as fluid and wall regions.

#include <string>
#include <vector>

#include "Vector3.hpp"
#include "dictionary/Dictionary.hpp"

namespace mps {

// The most particles a case may make, and what one costs on a device (its
// arrays, and its share of a 3D pressure matrix: ~115 entries of 8 bytes at
// the seed's radii), for the estimate in the message.
constexpr double maxParticles = 2e8;
constexpr double bytesPerParticle = 1200;

struct RegionSettings {
    std::string name;
    bool fluid = true;       // type fluid | wall
    bool container = false;  // shape container (walls only) | box
    Vector3 min{}, max{};
    int wallLayers = 2;
    int dummyLayers = 2;  // container only; a wall box is dummy inside its wall layers
    bool lid = false;     // container only: closed on top by the same layers
    std::string motion;   // empty: fixed
    SourceLocation where;
    SourceLocation motionWhere;
};

struct ParticleSettings {
    int dimensions = 3;
    double spacing = 0;
    std::vector<RegionSettings> regions;
    // Optional `domain { min (..); max (..); }`; a particle leaving it stops the run.
    bool hasDomain = false;
    Vector3 domainMin{}, domainMax{};
};

ParticleSettings readParticleDict(const Dictionary& dict);

}  // namespace mps
