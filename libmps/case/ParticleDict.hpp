#pragma once
// system/particleDict: the initial geometry, as fluid and wall regions.

#include <string>
#include <vector>

#include "Vector3.hpp"
#include "dictionary/Dictionary.hpp"

namespace mps {

struct RegionSettings {
    std::string name;
    bool fluid = true;       // type fluid | wall
    bool container = false;  // shape container (walls only) | box
    Vector3 min{}, max{};
    int wallLayers = 2;
    int dummyLayers = 2;  // container only; a wall box is dummy inside its wall layers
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
