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
    int motionIndex(const RegionSettings& region) const;
};

// Reads and checks every dictionary of the case; throws InputError naming the
// file and line of the first problem.
Case readCase(const std::filesystem::path& dir);

}  // namespace mps
