#pragma once
// constant/transportProperties and constant/g.

#include "Vector3.hpp"
#include "dictionary/Dictionary.hpp"

namespace mps {

struct PhysicalProperties {
    double rho = 1000;
    double nu = 1e-6;
    Vector3 g{0, 0, -9.81};
};

// transportProperties: `rho 1000; nu 1e-6;` (an OpenFOAM-style dimension set
// `nu [0 2 -1 0 0 0 0] 1e-6;` is accepted and ignored).
void readTransportProperties(const Dictionary& dict, PhysicalProperties& props);
// g: `value (0 0 -9.81);` with an optional `dimensions [...]` line.
void readGravity(const Dictionary& dict, int dimensions, PhysicalProperties& props);

}  // namespace mps
