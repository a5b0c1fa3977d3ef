#include "Multigrid.hpp"

#include <algorithm>
#include <cmath>

#include "formulas/Multigrid.h"

namespace mps {

namespace {

std::array<int, 3> coordinatesOf(int cell, const std::array<int, 3>& n) {
    std::array<int, 3> c;
    mps_cell_coordinates(cell, n[1], n[2], &c[0], &c[1], &c[2]);
    return c;
}

int cellAt(int cx, int cy, int cz, const std::array<int, 3>& n) { return mps_cell_at(cx, cy, cz, n[1], n[2]); }

}  // namespace

void Multigrid::setup(const PressureSystem& system, const CellAggregates& aggregates,
                      const MultigridSettings& settings) {
    system_ = &system;
    settings_ = settings;
    dimensions_ = aggregates.dimensions;
    stencil_ = mps_stencil_size(dimensions_);
    aggregateOf_ = aggregates.ofRow;
    const std::size_t n = system.rows();
    inverseDiagonal_.assign(n, 0.0);
    t_.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
        for (int e = system.rowStart[i]; e < system.rowStart[i + 1]; ++e)
            if (system.column[e] == static_cast<int>(i)) inverseDiagonal_[i] = 1 / system.value[e];

    // Level 1: the rows' entries summed by the cells of row and column.
    levels_.clear();
    Level first;
    first.cells = aggregates.cells;
    first.stencil.assign(static_cast<std::size_t>(first.count()) * stencil_, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const int a = aggregateOf_[i];
        if (a < 0) continue;
        const auto ca = coordinatesOf(a, first.cells);
        for (int e = system.rowStart[i]; e < system.rowStart[i + 1]; ++e) {
            const int b = aggregateOf_[system.column[e]];
            if (b < 0) continue;
            const auto cb = coordinatesOf(b, first.cells);
            // Within one cell of each other, since a cell is wider than the Laplacian radius (mps_multigrid_cell_size)
            // and clamping particles outside the box into its edge cells only brings cells closer. An entry
            // farther apart (aggregates not from the matrix's positions) is left out, as on the device.
            int d[3];
            for (int k = 0; k < 3; ++k) d[k] = cb[k] - ca[k];
            if (std::abs(d[0]) > 1 || std::abs(d[1]) > 1 || std::abs(d[2]) > 1) continue;
            first.stencil[static_cast<std::size_t>(a) * stencil_ + mps_stencil_entry(d[0], d[1], d[2], dimensions_)] +=
                system.value[e];
        }
    }
    levels_.push_back(std::move(first));

    // Coarser levels: 2^D cells merged, their entries summed by the merged cells of both ends.
    while (static_cast<int>(levels_.size()) + 1 < settings.maxLevels && levels_.back().count() > 1) {
        const Level& fine = levels_.back();
        Level coarse;
        for (int d = 0; d < 3; ++d) coarse.cells[d] = d < dimensions_ ? mps_coarser_cells(fine.cells[d]) : 1;
        coarse.stencil.assign(static_cast<std::size_t>(coarse.count()) * stencil_, 0.0);
        for (int f = 0; f < fine.count(); ++f) {
            const auto cf = coordinatesOf(f, fine.cells);
            const int c = cellAt(cf[0] >> 1, cf[1] >> 1, cf[2] >> 1, coarse.cells);
            for (int k = 0; k < stencil_; ++k) {
                const double a = fine.stencil[static_cast<std::size_t>(f) * stencil_ + k];
                if (a == 0) continue;
                int o[3];
                mps_stencil_offset(k, dimensions_, &o[0], &o[1], &o[2]);
                coarse.stencil[static_cast<std::size_t>(c) * stencil_ +
                               mps_stencil_entry(mps_coarse_offset(cf[0], o[0]), mps_coarse_offset(cf[1], o[1]),
                                                 mps_coarse_offset(cf[2], o[2]), dimensions_)] += a;
            }
        }
        levels_.push_back(std::move(coarse));
    }
    const int centre = mps_stencil_entry(0, 0, 0, dimensions_);
    for (Level& L : levels_) {
        L.inverseDiagonal.assign(L.count(), 0.0);
        for (int c = 0; c < L.count(); ++c) {
            const double d = L.stencil[static_cast<std::size_t>(c) * stencil_ + centre];
            if (d > 0) L.inverseDiagonal[c] = 1 / d;  // 0 for a cell without rows of the equation
        }
        L.r.assign(L.count(), 0.0);
        L.e.assign(L.count(), 0.0);
        L.t.assign(L.count(), 0.0);
    }
}

void Multigrid::residualOfRows(const double* z, const double* r, std::vector<double>& t) const {
    const PressureSystem& s = *system_;
    for (std::size_t i = 0; i < s.rows(); ++i) {
        double az = 0;
        for (int e = s.rowStart[i]; e < s.rowStart[i + 1]; ++e) az += s.value[e] * z[s.column[e]];
        t[i] = r[i] - az;
    }
}

void Multigrid::residualOfCells(const Level& L, const std::vector<double>& x, const std::vector<double>& b,
                                std::vector<double>& t) const {
    for (int c = 0; c < L.count(); ++c) {
        const auto cc = coordinatesOf(c, L.cells);
        double ax = 0;
        for (int k = 0; k < stencil_; ++k) {
            int o[3];
            mps_stencil_offset(k, dimensions_, &o[0], &o[1], &o[2]);
            const int nx = cc[0] + o[0], ny = cc[1] + o[1], nz = cc[2] + o[2];
            if (nx < 0 || ny < 0 || nz < 0 || nx >= L.cells[0] || ny >= L.cells[1] || nz >= L.cells[2]) continue;
            ax += L.stencil[static_cast<std::size_t>(c) * stencil_ + k] * x[cellAt(nx, ny, nz, L.cells)];
        }
        t[c] = b[c] - ax;
    }
}

void Multigrid::apply(const double* r, double* z) const {
    const std::size_t n = system_->rows();
    const double omega = settings_.omega;
    auto sweep = [&] {
        residualOfRows(z, r, t_);
        for (std::size_t i = 0; i < n; ++i) z[i] += omega * inverseDiagonal_[i] * t_[i];
    };
    // z += coarseCorrection P e, e the cells' cycle on the restriction of the residual b.
    auto correct = [&](const double* b) {
        const Level& first = levels_.front();
        std::fill(first.r.begin(), first.r.end(), 0.0);
        for (std::size_t i = 0; i < n; ++i)
            if (aggregateOf_[i] >= 0) first.r[aggregateOf_[i]] += b[i];
        cycle(0);
        for (std::size_t i = 0; i < n; ++i)
            if (aggregateOf_[i] >= 0) z[i] += settings_.coarseCorrection * first.e[aggregateOf_[i]];
    };
    if (settings_.cycle == "coarseFirst") {
        std::fill(z, z + n, 0.0);
        correct(r);
        for (int s = 0; s < settings_.sweeps; ++s) sweep();
    } else {
        for (std::size_t i = 0; i < n; ++i) z[i] = omega * inverseDiagonal_[i] * r[i];
        for (int s = 1; s < settings_.sweeps; ++s) sweep();
    }
    residualOfRows(z, r, t_);
    correct(t_.data());
    if (settings_.cycle != "coarseFirst")
        for (int s = 0; s < settings_.sweeps; ++s) sweep();
}

// levels_[l].e from levels_[l].r.
void Multigrid::cycle(std::size_t l) const {
    const Level& L = levels_[l];
    const double omega = settings_.omega;
    for (int c = 0; c < L.count(); ++c) L.e[c] = omega * L.inverseDiagonal[c] * L.r[c];
    auto sweep = [&] {
        residualOfCells(L, L.e, L.r, L.t);
        for (int c = 0; c < L.count(); ++c) L.e[c] += omega * L.inverseDiagonal[c] * L.t[c];
    };
    if (l + 1 == levels_.size()) {
        for (int s = 1; s < 2 * settings_.sweeps; ++s) sweep();
        return;
    }
    for (int s = 1; s < settings_.sweeps; ++s) sweep();
    residualOfCells(L, L.e, L.r, L.t);
    const Level& C = levels_[l + 1];
    std::fill(C.r.begin(), C.r.end(), 0.0);
    for (int f = 0; f < L.count(); ++f) {
        const auto cf = coordinatesOf(f, L.cells);
        C.r[cellAt(cf[0] >> 1, cf[1] >> 1, cf[2] >> 1, C.cells)] += L.t[f];
    }
    cycle(l + 1);
    for (int f = 0; f < L.count(); ++f) {
        const auto cf = coordinatesOf(f, L.cells);
        L.e[f] += settings_.coarseCorrection * C.e[cellAt(cf[0] >> 1, cf[1] >> 1, cf[2] >> 1, C.cells)];
    }
    for (int s = 0; s < settings_.sweeps; ++s) sweep();
}

}  // namespace mps
