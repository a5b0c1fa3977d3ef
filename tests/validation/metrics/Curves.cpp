#include "Curves.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mps::metrics {

namespace fs = std::filesystem;

fs::path validationDataDir() { return fs::path(MPS_VALIDATION_DIR); }

Curve readValidationTable(const std::string& file, const std::string& x, const std::string& y) {
    const fs::path path = validationDataDir() / file;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    Curve rows;
    std::string line;
    std::size_t columnX = 0, columnY = 1;
    bool header = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream fields(line);
        std::vector<std::string> cells;
        for (std::string cell; fields >> cell;) cells.push_back(cell);
        if (header) {
            header = false;
            for (std::size_t k = 0; k < cells.size(); ++k) {
                if (cells[k] == x) columnX = k;
                if (cells[k] == y) columnY = k;
            }
            if ((!x.empty() && cells[columnX] != x) || (!y.empty() && cells[columnY] != y))
                throw std::runtime_error(path.string() + " has no column '" + x + "' or '" + y + "'");
            continue;
        }
        if (cells.size() > std::max(columnX, columnY))
            rows.emplace_back(std::stod(cells[columnX]), std::stod(cells[columnY]));
    }
    return rows;
}

double interpolate(const Curve& curve, double x) {
    auto hi = std::lower_bound(curve.begin(), curve.end(), x,
                               [](const std::pair<double, double>& p, double v) { return p.first < v; });
    if (hi == curve.begin()) return hi->second;
    if (hi == curve.end()) return curve.back().second;
    if (hi->first == x) return hi->second;  // a sample's own value, not one rounded through the line to it
    auto lo = hi - 1;
    return lo->second + (hi->second - lo->second) * (x - lo->first) / (hi->first - lo->first);
}

CurveError compareCurves(const Curve& simulated, const Curve& measured, double xMax, double shift) {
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

CurveError bestShift(const Curve& simulated, const Curve& measured, double xMax, double maxShift) {
    CurveError best = compareCurves(simulated, measured, xMax, 0);
    for (int k = 1; k * 0.01 <= maxShift + 1e-12; ++k) {
        const CurveError e = compareCurves(simulated, measured, xMax, k * 0.01);
        if (e.rms < best.rms) best = e;
    }
    return best;
}

}  // namespace mps::metrics
