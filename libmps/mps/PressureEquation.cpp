#include "PressureEquation.hpp"

#include <algorithm>

#include "formulas/Laplacian.h"
#include "formulas/PressureEquation.h"

namespace mps {

namespace {

// Marks the rows reachable from a Dirichlet row through the matrix graph;
// doubles the diagonal of the others.
std::size_t doubleUnconnectedDiagonals(PressureSystem& sys) {
    std::vector<std::int32_t>& reached = sys.reached;
    std::vector<int>& front = sys.front;
    const std::size_t n = sys.rows();
    reached.assign(n, 0);
    front.clear();
    for (std::size_t i = 0; i < n; ++i)
        if (!sys.inEquation[i]) reached[i] = 1;
    for (std::size_t i = 0; i < n; ++i) {
        if (!sys.inEquation[i]) continue;
        double diagonal = 0, offDiagonal = 0;
        for (int e = sys.rowStart[i]; e < sys.rowStart[i + 1]; ++e)
            if (sys.column[e] == static_cast<int>(i))
                diagonal = sys.value[e];
            else
                offDiagonal -= sys.value[e];
        if (mps_row_touches_surface(diagonal, offDiagonal)) {
            reached[i] = 1;
            front.push_back(static_cast<int>(i));
        }
    }
    for (std::size_t head = 0; head < front.size(); ++head) {
        const int i = front[head];
        for (int e = sys.rowStart[i]; e < sys.rowStart[i + 1]; ++e) {
            const int j = sys.column[e];
            if (!reached[j]) {
                reached[j] = 1;
                front.push_back(j);
            }
        }
    }
    std::size_t doubled = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (reached[i]) continue;
        ++doubled;
        for (int e = sys.rowStart[i]; e < sys.rowStart[i + 1]; ++e)
            if (sys.column[e] == static_cast<int>(i)) sys.value[e] *= MPS_UNCONNECTED_DIAGONAL_FACTOR;
    }
    return doubled;
}

}  // namespace

void assemblePressureEquation(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                              const std::vector<std::int32_t>& surface, const std::vector<double>& source,
                              const std::vector<double>& surfacePressure, PressureSystem& sys) {
    const auto known = [&](std::size_t j) { return surfacePressure.empty() ? 0.0 : surfacePressure[j]; };
    const MpsModel& m = k.model;
    const int kernel = static_cast<int>(m.kernel);
    const double re = m.reLaplacian, re2 = re * re;
    const int laplacian = static_cast<int>(m.pressureLaplacian);
    const double c = m.pressureLaplacianCoefficient;
    const std::size_t n = s.size();
    sys.rowStart.resize(n + 1);
    sys.column.clear();  // capacity kept between steps
    sys.value.clear();
    sys.rhs.resize(n);
    sys.inEquation.resize(n);
    sys.rowStart[0] = 0;
    std::vector<std::pair<int, double>>& row = sys.rowScratch;
    for (std::size_t i = 0; i < n; ++i) {
        const bool inEquation = mps_in_equation(s.type[i], surface[i]);
        sys.inEquation[i] = inEquation ? 1 : 0;
        row.clear();
        double diagonal = 1;
        sys.rhs[i] = known(i);  // 0 but on a surface fluid particle
        if (inEquation) {
            diagonal = 0;
            sys.rhs[i] = -source[i];
            for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
                if (!mps_has_pressure(s.type[*j])) continue;
                const double dx = s.x[*j] - s.x[i], dy = s.y[*j] - s.y[i], dz = s.z[*j] - s.z[i];
                const double r2 = dx * dx + dy * dy + dz * dz;
                if (r2 >= re2) continue;
                const double a = mps_laplacian_entry(laplacian, kernel, k.dimensions, re, c, r2);
                diagonal += a;
                if (!surface[*j])
                    row.emplace_back(static_cast<int>(*j), -a);
                else
                    sys.rhs[i] += a * known(*j);
            }
            mps_close_row(&diagonal, &sys.rhs[i]);
        }
        row.emplace_back(static_cast<int>(i), diagonal);
        std::sort(row.begin(), row.end());
        for (const auto& [j, a] : row) {
            sys.column.push_back(j);
            sys.value.push_back(a);
        }
        sys.rowStart[i + 1] = static_cast<int>(sys.column.size());
    }
    sys.unconnectedRows = doubleUnconnectedDiagonals(sys);
}

}  // namespace mps
