#pragma once
// system/controlDict: time, output, backend and function objects.

#include <string>
#include <vector>

#include "Vector3.hpp"
#include "dictionary/Dictionary.hpp"

namespace mps {

struct BackendSettings {
    std::string type = "opencl";  // cpu | opencl
    int device = -1;              // -1: auto (first GPU, else first device)
    std::string platform;         // substring of the platform name; empty: auto
    std::string precision = "double";
};

struct FunctionObjectSettings {
    std::string name;
    std::string type;                 // probes | elevation
    std::vector<std::string> fields;  // probes: (p)
    std::vector<Vector3> locations;
    double radius = -1;  // m; negative: 2.1 spacings
    double window = 0;   // s; probes: each row the mean over the last window (0: the step's own value)
    SourceLocation where;
};

struct ControlSettings {
    bool startFromLatest = false;
    double startTime = 0;
    double endTime = 0;
    double deltaT = 0;
    bool adjustTimeStep = false;
    double maxCo = 0.2;
    double maxDeltaT = 1e300;
    bool writeByRunTime = false;  // writeControl runTime / adjustableRunTime, else timeStep
    double writeInterval = 1;     // seconds (runTime) or steps (timeStep)
    bool binary = true;
    int purgeWrite = 0;  // keep only this many newest restart states; 0 keeps all
    BackendSettings backend;
    std::vector<FunctionObjectSettings> functions;
};

ControlSettings readControlDict(const Dictionary& dict);

}  // namespace mps
