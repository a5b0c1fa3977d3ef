#pragma once
// system/controlDict: time, output, backend and function objects.

#include <map>
#include <string>
#include <vector>

#include "Vector3.hpp"
#include "dictionary/Dictionary.hpp"

namespace mps {

struct BackendSettings {
    std::string type = "opencl";  // cpu | opencl
    int device = -1;              // -1: auto (first GPU, else first device)
    SourceLocation deviceWhere;   // where the index was given (a file's line, or -device), for the error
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
    // probes: whose pressures the mean takes: "all" (fluid and wall particles, the contract's probe), "fluid"
    // or "wall" alone (dummies carry no pressure)
    std::string particles = "all";
    std::string motion;  // the locations ride this motion of dynamicMotionDict; empty: fixed in space
    SourceLocation where;
    SourceLocation motionWhere;
};

struct ControlSettings {
    bool startFromLatest = false;
    double startTime = 0;
    double endTime = 0;
    double deltaT = 0;
    bool adjustTimeStep = false;
    double maxCo = 0.2;
    // The Courant number a fluid particle with no other particle within the largest radius (spray in free
    // flight) is held to instead of maxCo; at or below maxCo it is held to maxCo as every other.
    double maxIsolatedCo = 1;
    double maxDeltaT = 1e300;
    bool writeByRunTime = false;  // writeControl runTime / adjustableRunTime, else timeStep
    double writeInterval = 1;     // seconds (runTime) or steps (timeStep)
    bool binary = true;
    int purgeWrite = 0;  // keep only this many newest restart states; 0 keeps all
    int maxStepRetries = 3;     // a step judged bad is taken again at half the step, this many times
    double maxSpeedJump = 10;   // a step's largest speed above this times the last's is suspect (0: off)
    // A fluid particle that leaves the domain is taken out and counted (lostParticles remove), until more
    // than maxLostFraction of the fluid is lost; lostParticles stop ends the run at the first, as a
    // divergence.
    bool removeLostParticles = true;
    double maxLostFraction = 0.01;
    BackendSettings backend;
    std::vector<FunctionObjectSettings> functions;
    std::map<std::string, SourceLocation> where;  // of the time keys read: startTime, endTime, deltaT, ...
};

// Bounds of checkTimeSteps: the most steps (or write times landed on) a run
// may take, and the smallest step relative to the run's times, below which
// t + dt is t, or nearly, in double precision.
constexpr double maxRunSteps = 1e9;
constexpr double smallestRelativeStep = 1e-12;
// Times beyond this (s, about 30 years) are refused: no run needs them, and a
// step there is lost to rounding.
constexpr double maxRunTime = 1e9;

ControlSettings readControlDict(const Dictionary& dict);

// Refuses times that cannot make a run that ends: times beyond maxRunTime, a
// step lost to rounding at the run's times (startTime -1e300 with deltaT
// 1e-4 was t + dt == t), more
// than maxRunSteps steps of deltaT, of maxDeltaT where the step adjusts, or
// write times landed on by the steps (adjustable writes); an InputError at
// the key that breaks the bound. readControlDict calls it, and so must
// whatever changes the times after (the -endTime option).
void checkTimeSteps(const ControlSettings& c);

}  // namespace mps
