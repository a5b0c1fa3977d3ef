#include "PressureEquation.hpp"

#include <algorithm>

#include "mps/KernelWeight.hpp"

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
    // A row is connected if it touches a surface particle: those rows have a
    // diagonal larger than the sum of their off-diagonals.
    for (std::size_t i = 0; i < n; ++i) {
        if (!sys.inEquation[i]) continue;
        double diagonal = 0, offDiagonal = 0;
        for (int e = sys.rowStart[i]; e < sys.rowStart[i + 1]; ++e)
            if (sys.column[e] == static_cast<int>(i))
                diagonal = sys.value[e];
            else
                offDiagonal -= sys.value[e];
        if (diagonal - offDiagonal > 1e-9 * diagonal) {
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
            if (sys.column[e] == static_cast<int>(i)) sys.value[e] *= 2;
    }
    return doubled;
}

}  // namespace

void assemblePressureEquation(const StepConstants& k, const NeighbourList& neighbours, const Particles& s,
                              const std::vector<std::int32_t>& surface, const std::vector<double>& source,
                              PressureSystem& sys) {
    const MpsModel& m = k.model;
    const double re = m.reLaplacian, re2 = re * re;
    const double c = 2.0 * k.dimensions / (m.n0Laplacian * m.lambda);
    const std::size_t n = s.size();
    sys.rowStart.resize(n + 1);
    sys.column.clear();  // capacity kept between steps
    sys.value.clear();
    sys.rhs.resize(n);
    sys.inEquation.resize(n);
    sys.rowStart[0] = 0;
    std::vector<std::pair<int, double>>& row = sys.rowScratch;
    for (std::size_t i = 0; i < n; ++i) {
        const bool inEquation = s.type[i] != MPS_DUMMY && !surface[i];
        sys.inEquation[i] = inEquation ? 1 : 0;
        row.clear();
        double diagonal = 1;
        sys.rhs[i] = 0;
        if (inEquation) {
            diagonal = 0;
            for (const std::uint32_t* j = neighbours.begin(i); j != neighbours.end(i); ++j) {
                if (s.type[*j] == MPS_DUMMY) continue;
                const double dx = s.x[*j] - s.x[i], dy = s.y[*j] - s.y[i], dz = s.z[*j] - s.z[i];
                const double r2 = dx * dx + dy * dy + dz * dz;
                if (r2 >= re2) continue;
                const double a = c * kernelWeight(m.kernel, std::sqrt(r2), re);
                diagonal += a;
                if (!surface[*j]) row.emplace_back(static_cast<int>(*j), -a);
            }
            sys.rhs[i] = -source[i];
            if (diagonal <= 0) {  // no fluid or wall neighbour at all: nothing to balance, p = 0
                diagonal = 1;
                sys.rhs[i] = 0;
            }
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
