#pragma once
// Creates the initial particles of a case's regions on a lattice of pitch
// `spacing`: fluid boxes, wall containers (wall then dummy layers around an
// open-topped inner volume) and wall boxes (wall skin, dummy inside).

#include "Vector3.hpp"
#include "case/Case.hpp"
#include "particles/Particles.hpp"

namespace mps {

Particles generateParticles(const Case& c);

// The solid (formulas/WallGuard.h: MPS_SOLID_*) of a wall region, and its
// thickness: a container's wall and dummy layers.
int wallSolidKind(const RegionSettings& r);
double wallSolidThickness(const Case& c, const RegionSettings& r);

// The particles' bounding box, swept by the wall motions.
void particleBox(const Case& c, const Particles& particles, Vector3& min, Vector3& max);

// The box a particle must stay in: particleDict's `domain`, or particleBox
// grown by its largest side.
void simulationDomain(const Case& c, const Particles& particles, Vector3& min, Vector3& max);

}  // namespace mps
