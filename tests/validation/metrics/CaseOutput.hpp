#pragma once
// What a finished run left in its case folder, read back for the metrics:
// the case itself, every restart state (restart/*.state, in time order),
// the log (log.mpsSolver) and the function objects' time series
// (postProcessing/<name>/<startTime>/<field>).

#include <filesystem>
#include <string>
#include <vector>

#include "case/Case.hpp"
#include "io/RestartState.hpp"

namespace mps::metrics {

struct CaseOutput {
    std::filesystem::path dir;
    Case c;
    std::vector<RestartState> states;
    std::string log;  // empty where the run left none
};

CaseOutput readCaseOutput(const std::filesystem::path& dir);

// A function object's file: one row per step, one column per location.
struct Series {
    std::vector<double> time;
    std::vector<std::vector<double>> columns;  // columns[location][row]
};

// postProcessing/<name>/<t0>/<field>, the start folders of a restarted run joined in time.
Series readSeries(const std::filesystem::path& dir, const std::string& name, const std::string& field);

// The values of `column` at the times in (from, to].
std::vector<double> samplesWithin(const Series& s, std::size_t column, double from, double to);

// The fastest fluid speed of any step, from the log's "max fluid speed" lines (NaN where there are none).
double largestFluidSpeed(const std::string& log);

// The fluid region of the case: the first region of type fluid.
const RegionSettings& fluidRegion(const Case& c);
// Its function object `name` (of `type`, where given); an error naming both where it has none.
const FunctionObjectSettings& functionObject(const Case& c, const std::string& name, const std::string& type = "");
// Its first function object of `type`; an error naming the type where it has none.
const FunctionObjectSettings& firstFunctionObject(const Case& c, const std::string& type);
// Its tank: the first wall region of shape container (null, or an error, where it has none).
const RegionSettings* findContainer(const Case& c);
const RegionSettings& containerRegion(const Case& c);

}  // namespace mps::metrics
