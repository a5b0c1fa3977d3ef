#pragma once
// Running a tutorial for validation: a fresh copy, the run in this process,
// and its output read back for the metrics (metrics/, shared with the
// run-time-against-error driver).

#include <filesystem>
#include <string>
#include <vector>

#include "metrics/CaseOutput.hpp"

namespace mps::test {

// A run's output (metrics/CaseOutput.hpp: the case, every written state, the log), and how it ended.
struct TutorialRun : metrics::CaseOutput {
    std::string backend;
    int status = -1;
};

// Copies tutorials/<name> (system/ and constant/ only) to a fresh folder,
// applies `controlDictExtra`, `schemesExtra` and `particleDictExtra`
// (entries appended to controlDict, mpsSchemes and particleDict, which
// override earlier ones) and runs it.
// `backend` is cpu (the reference) or opencl (the default device, double).
TutorialRun runTutorial(const std::string& name, const std::string& backend,
                        const std::string& controlDictExtra = "", const std::string& schemesExtra = "",
                        const std::string& particleDictExtra = "");

// Runs the case in `dir` in this process, writes its log to log.mpsSolver and reads its output back.
TutorialRun runCase(const std::filesystem::path& dir, const std::string& backend);

// The backends validation runs on: cpu, and opencl where it is built.
std::vector<std::string> validationBackends();

}  // namespace mps::test
