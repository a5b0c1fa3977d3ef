#include "CaseOutput.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace mps::metrics {

namespace fs = std::filesystem;

CaseOutput readCaseOutput(const fs::path& dir) {
    CaseOutput out;
    out.dir = dir;
    out.c = readCase(dir);
    if (fs::is_directory(dir / "restart"))
        for (const auto& e : fs::directory_iterator(dir / "restart"))
            if (e.path().extension() == ".state") out.states.push_back(readRestart(e.path()));
    std::sort(out.states.begin(), out.states.end(),
              [](const RestartState& a, const RestartState& b) { return a.time < b.time; });
    std::ifstream log(dir / "log.mpsSolver");
    std::ostringstream text;
    text << log.rdbuf();
    out.log = text.str();
    return out;
}

namespace {

// One start folder's file: the time column and a column per location.
Series readSeriesFile(const fs::path& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read " + file.string());
    Series s;
    // Word by word through strtod, which reads the "nan" of a dry probe (operator>> stops there).
    const auto number = [&](const std::string& word) {
        char* end = nullptr;
        const double v = std::strtod(word.c_str(), &end);
        if (end == word.c_str() || *end != '\0')
            throw std::runtime_error("'" + word + "' is not a number in " + file.string());
        return v;
    };
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::string word;
        fields >> word;
        s.time.push_back(number(word));
        for (std::size_t k = 0; fields >> word; ++k) {
            if (s.columns.size() <= k) s.columns.resize(k + 1);
            s.columns[k].push_back(number(word));
        }
    }
    return s;
}

}  // namespace

Series readSeries(const fs::path& dir, const std::string& name, const std::string& field) {
    const fs::path folder = dir / "postProcessing" / name;
    if (!fs::is_directory(folder)) throw std::runtime_error("no " + folder.string());
    std::vector<std::pair<double, fs::path>> starts;
    for (const auto& e : fs::directory_iterator(folder)) starts.emplace_back(std::stod(e.path().filename()), e.path());
    std::sort(starts.begin(), starts.end());
    if (starts.empty()) throw std::runtime_error("no start time under " + folder.string());
    // A restart writes from its start time on into a folder of its own: each
    // folder's samples before the next folder's start are the run's.
    Series s;
    for (std::size_t f = 0; f < starts.size(); ++f) {
        const Series part = readSeriesFile(starts[f].second / field);
        const double next = f + 1 < starts.size() ? starts[f + 1].first : HUGE_VAL;
        for (std::size_t row = 0; row < part.time.size(); ++row) {
            if (part.time[row] >= next) break;
            s.time.push_back(part.time[row]);
            if (s.columns.size() < part.columns.size()) s.columns.resize(part.columns.size());
            for (std::size_t k = 0; k < part.columns.size(); ++k)
                if (row < part.columns[k].size()) s.columns[k].push_back(part.columns[k][row]);
        }
    }
    return s;
}

double largestFluidSpeed(const std::string& log) {
    double fastest = 0;
    bool stepped = false;
    const std::regex speed(R"(max fluid speed ([0-9.eE+-]+|inf|nan) m/s)");
    for (auto it = std::sregex_iterator(log.begin(), log.end(), speed); it != std::sregex_iterator(); ++it) {
        fastest = std::max(fastest, std::stod((*it)[1]));
        stepped = true;
    }
    return stepped ? fastest : NAN;  // a log without steps says nothing about the speed: not 0 m/s
}

const RegionSettings& fluidRegion(const Case& c) {
    for (const auto& r : c.particles.regions)
        if (r.fluid) return r;
    throw std::runtime_error("the case has no fluid region");
}

std::vector<double> samplesWithin(const Series& s, std::size_t column, double from, double to) {
    std::vector<double> values;
    for (std::size_t row = 0; row < s.time.size(); ++row)
        if (s.time[row] > from && s.time[row] <= to) values.push_back(s.columns[column][row]);
    return values;
}

const FunctionObjectSettings& functionObject(const Case& c, const std::string& name, const std::string& type) {
    for (const auto& f : c.control.functions)
        if (f.name == name && (type.empty() || f.type == type)) return f;
    throw std::runtime_error("the case has no " + (type.empty() ? "" : type + " ") + "function object '" + name +
                             "'");
}

const FunctionObjectSettings& firstFunctionObject(const Case& c, const std::string& type) {
    for (const auto& f : c.control.functions)
        if (f.type == type && f.particles == "all") return f;  // the contract's probe, not one kind alone
    throw std::runtime_error("the case has no " + type + " function object");
}

const RegionSettings* findContainer(const Case& c) {
    for (const auto& r : c.particles.regions)
        if (!r.fluid && r.container) return &r;
    return nullptr;
}

const RegionSettings& containerRegion(const Case& c) {
    if (const RegionSettings* tank = findContainer(c)) return *tank;
    throw std::runtime_error("the case has no container");
}

}  // namespace mps::metrics
