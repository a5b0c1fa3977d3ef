#pragma once
// A case folder, read whole before anything is written: system/ and constant/.

#include <filesystem>
#include <string>
#include <vector>

#include "ControlDict.hpp"
#include "MotionDict.hpp"
#include "MpsSchemes.hpp"
#include "MpsSolution.hpp"
#include "ParticleDict.hpp"
#include "PhysicalProperties.hpp"

namespace mps {

struct Case {
    std::filesystem::path dir;
    std::string name;  // the folder's name: VTK/<name>_<i>.vtu
    ControlSettings control;
    SchemeSettings schemes;
    PressureSolverSettings pressureSolver;
    ParticleSettings particles;
    PhysicalProperties physics;
    std::vector<MotionSettings> motions;

    // Index into `motions` of the region's motion, -1 if fixed.
    int motionIndex(const RegionSettings& region) const { return motionIndex(region.motion); }
    int motionIndex(const std::string& name) const;  // -1 for none (an empty name)
    // How far what rides the named motion has moved at time t, d(t) - d(0); zero for none.
    Vector3 travelled(const std::string& motion, double t) const;
};

// Reads and checks every dictionary of the case; throws InputError naming the
// file and line of the first problem.
Case readCase(const std::filesystem::path& dir);

}  // namespace mps
