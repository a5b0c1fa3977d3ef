#pragma once
// Running a tutorial for validation: a fresh copy, the run in this process on
// the cpu reference, every written state read back, and the comparison of a
// simulated curve with a measured one.

#include <filesystem>
#include <string>
#include <vector>

#include "io/RestartState.hpp"

namespace mps::test {

struct TutorialRun {
    std::filesystem::path dir;
    std::string backend;
    int status = -1;
    std::string log;
    std::vector<RestartState> states;  // every write, in time order
};

// Copies tutorials/<name> (system/ and constant/ only) to a fresh folder,
// applies `controlDictExtra` (entries appended to controlDict, which override
// earlier ones) and runs it.
// `backend` is cpu (the reference) or opencl (the default device, double).
TutorialRun runTutorial(const std::string& name, const std::string& backend,
                        const std::string& controlDictExtra = "");

// Runs the case in `dir` and reads its states back.
TutorialRun runCase(const std::filesystem::path& dir, const std::string& backend);

// The backends validation runs on: cpu, and opencl where it is built.
std::vector<std::string> validationBackends();

// Reads a validation CSV of tests/validation/data (comment lines start with #,
// one header line): the first two columns.
std::vector<std::pair<double, double>> readValidationTable(const std::string& file);

struct CurveError {
    double rms = 0;  // root mean square of simulated - measured at the measured abscissae
    int points = 0;
    double shift = 0;  // the simulation compared at x - shift
};

// Compares simulated (x, y) (x ascending) with measured points 0 < x <= xMax,
// at x - shift, for points where x - shift lies in the simulated range.
CurveError compareCurves(const std::vector<std::pair<double, double>>& simulated,
                         const std::vector<std::pair<double, double>>& measured, double xMax, double shift);

// The shift in [0, maxShift] (steps of 0.01) that gives the smallest RMS.
CurveError bestShift(const std::vector<std::pair<double, double>>& simulated,
                     const std::vector<std::pair<double, double>>& measured, double xMax, double maxShift);

}  // namespace mps::test
