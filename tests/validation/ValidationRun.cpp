#include "ValidationRun.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "TestCase.hpp"
#include "mps/ReferenceBackend.hpp"
#include "run/Simulation.hpp"
#ifdef MPS_WITH_OPENCL
#include "OpenClBackend.hpp"
#endif

namespace mps::test {

namespace fs = std::filesystem;

std::vector<std::string> validationBackends() {
#ifdef MPS_WITH_OPENCL
    return {"cpu", "opencl"};
#else
    return {"cpu"};
#endif
}

TutorialRun runTutorial(const std::string& name, const std::string& backend,
                        const std::string& controlDictExtra) {
    TutorialRun run;
    run.dir = freshDir("validation-" + name + "-" + backend) / name;
    fs::create_directories(run.dir);
    const fs::path source = fs::path(MPS_TUTORIALS_DIR) / name;
    for (const char* sub : {"system", "constant"})
        fs::copy(source / sub, run.dir / sub, fs::copy_options::recursive);
    if (!controlDictExtra.empty())
        std::ofstream(run.dir / "system/controlDict", std::ios::app) << controlDictExtra;
    return runCase(run.dir, backend);
}

TutorialRun runCase(const fs::path& dir, const std::string& backend) {
    TutorialRun run;
    run.dir = dir;
    run.backend = backend;
    const Case c = readCase(run.dir);
    std::ostringstream log;
    run.status = runSimulation(
        c,
        [&](const StepConstants& k, std::ostream& out) -> std::unique_ptr<Backend> {
#ifdef MPS_WITH_OPENCL
            if (backend == "opencl") {
                BackendSettings settings;
                settings.type = "opencl";
                settings.precision = "double";
                return makeOpenClBackend(settings, k, {!c.motions.empty()}, out);
            }
#endif
            (void)out;
            return std::make_unique<ReferenceBackend>(k);
        },
        log);
    run.log = log.str();
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(run.dir / "restart"))
        if (e.path().extension() == ".state") files.push_back(e.path());
    for (const auto& f : files) run.states.push_back(readRestart(f));
    std::sort(run.states.begin(), run.states.end(),
              [](const RestartState& a, const RestartState& b) { return a.time < b.time; });
    return run;
}

std::vector<std::pair<double, double>> readValidationTable(const std::string& file) {
    const fs::path path = fs::path(MPS_VALIDATION_DIR) / file;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    std::vector<std::pair<double, double>> rows;
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (header) {
            header = false;
            continue;
        }
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream fields(line);
        double x, y;
        if (fields >> x >> y) rows.emplace_back(x, y);
    }
    return rows;
}

namespace {

double interpolate(const std::vector<std::pair<double, double>>& curve, double x) {
    auto hi = std::lower_bound(curve.begin(), curve.end(), x,
                               [](const std::pair<double, double>& p, double v) { return p.first < v; });
    if (hi == curve.begin()) return hi->second;
    if (hi == curve.end()) return curve.back().second;
    auto lo = hi - 1;
    return lo->second + (hi->second - lo->second) * (x - lo->first) / (hi->first - lo->first);
}

}  // namespace

CurveError compareCurves(const std::vector<std::pair<double, double>>& simulated,
                         const std::vector<std::pair<double, double>>& measured, double xMax, double shift) {
    CurveError e;
    e.shift = shift;
    double sum = 0;
    for (const auto& [x, y] : measured) {
        const double at = x - shift;
        if (x <= 0 || x > xMax || at < simulated.front().first || at > simulated.back().first) continue;
        const double d = interpolate(simulated, at) - y;
        sum += d * d;
        ++e.points;
    }
    e.rms = e.points > 0 ? std::sqrt(sum / e.points) : INFINITY;
    return e;
}

CurveError bestShift(const std::vector<std::pair<double, double>>& simulated,
                     const std::vector<std::pair<double, double>>& measured, double xMax, double maxShift) {
    CurveError best = compareCurves(simulated, measured, xMax, 0);
    for (int k = 1; k * 0.01 <= maxShift + 1e-12; ++k) {
        const CurveError e = compareCurves(simulated, measured, xMax, k * 0.01);
        if (e.rms < best.rms) best = e;
    }
    return best;
}

}  // namespace mps::test
