#pragma once
// The pressure equation A p = b of one step in compressed rows (one row per
// particle), as the backends assemble it; see PressureEquation.hpp.

#include <cstdint>
#include <utility>
#include <vector>

namespace mps {

struct PressureSystem {
    std::vector<int> rowStart;  // CSR, columns ascending within a row
    std::vector<int> column;
    std::vector<double> value;
    std::vector<double> rhs;
    std::vector<std::int32_t> inEquation;  // 1 for rows of the Laplacian, 0 for p = 0 rows
    std::size_t unconnectedRows = 0;       // rows whose diagonal was doubled

    std::size_t rows() const { return rhs.size(); }

    // Scratch space, kept so that assembling allocates nothing once a run has settled.
    std::vector<std::pair<int, double>> rowScratch;
    std::vector<std::int32_t> reached;
    std::vector<int> front;
};

}  // namespace mps
