#pragma once
// The device half of the neighbour search: the cell grid over the
// simulation domain (fixed for the run, so nothing is read back to size it)
// and the sort of the particles by cell (cells.cl). After sort(), order[k]
// is the particle that goes to place k, and grid.cellStart the cell ranges
// of the arrays once reordered.

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "DeviceProgram.hpp"
#include "DeviceScan.hpp"
#include "Vector3.hpp"

namespace mps {

template <class Real>
class DeviceCellList {
  public:
    // `radius`: the largest neighbour radius; cells are radius / reach wide,
    // `reach` the CELL_REACH the programs were built with (ProgramOptions.hpp).
    DeviceCellList(DeviceProgram& program, std::size_t count, const Vector3& domainMin,
                   const Vector3& domainMax, double radius, int reach, int dimensions)
        : listNear(listsNear(program, count)), program_(program), count_(count), dimensions_(dimensions) {
        const double cellSize = radius / reach;
        cellCount_ = 1;
        cl_int cells[3];
        for (int a = 0; a < 3; ++a) {
            cells[a] = a == 2 && dimensions == 2
                           ? 1
                           : static_cast<cl_int>(std::floor((domainMax[a] - domainMin[a]) / cellSize)) + 1;
            cellCount_ *= static_cast<std::size_t>(cells[a]);
        }
        if (cellCount_ >= (1u << 31) - 1)
            throw std::runtime_error(
                "the simulation domain spans " + std::to_string(cellCount_) + " cells of " +
                std::to_string(cellSize) +
                " m, too many for the OpenCL cell list: give system/particleDict a smaller "
                "'domain'");
        grid = {static_cast<Real>(domainMin[0]),
                static_cast<Real>(domainMin[1]),
                static_cast<Real>(domainMin[2]),
                static_cast<Real>(cellSize),
                cells[0],
                cells[1],
                cells[2],
                program.buffer<cl_int>(cellCount_ + 1),
                program.buffer<cl_int>(std::max<std::size_t>(1, program.nearCapacity ? count : 0)),
                program.buffer<cl_int>(std::max<std::size_t>(1, listNear ? listSize(program, count) : 0))};
        order = program.buffer<cl_int>(count);
        if (!program.partialPerItem) sorted_ = program.buffer<cl_int>(count);
        key_ = program.buffer<cl_int>(count);
        perCell_ = program.buffer<cl_int>(cellCount_ + 1);
        fill_ = program.buffer<cl_int>(cellCount_);
        // Zero once: each sort leaves them zero for the next (cells.cl).
        program.fill(perCell_, cl_int(0), cellCount_ + 1);
        program.fill(fill_, cl_int(0), cellCount_);
    }

    // Sorts by the cell of (x, y, z), by id inside a cell (with COLUMN_ORDER by the column's axis, then id).
    void sort(const cl::Buffer& x, const cl::Buffer& y, const cl::Buffer& z, const cl::Buffer& id) {
        const cl_int n = static_cast<cl_int>(count_);
        program_.run("cellKeys", count_, n, x, y, z, grid.x, grid.y, grid.z, grid.cellSize, grid.nx, grid.ny,
                     grid.nz, key_, perCell_);
        scan_.exclusive(program_, perCell_, grid.cellStart, cellCount_ + 1, true);  // and zeroes perCell_
        program_.run("scatterToCells", count_, n, key_, grid.cellStart, fill_, order);
        if (program_.partialPerItem) {
            program_.run("sortWithinCells", cellCount_, static_cast<cl_int>(cellCount_), grid.cellStart, id,
                         order, fill_);  // and zeroes fill_
        } else {  // GPUs: the same order, a work-item a particle (cells.cl)
            // COLUMN_ORDER: by the column's axis, z in 3D and y in 2D (grid.cl)
            program_.run("rankWithinCells", count_, n, static_cast<cl_int>(cellCount_), key_, grid.cellStart, id,
                         dimensions_ == 3 ? z : y, static_cast<cl_int>(program_.columnOrder), order, sorted_, fill_);
            std::swap(order, sorted_);
        }
    }

    std::size_t cellCount() const { return cellCount_; }

    // After particles were taken out: the first `count` places of the same buffers.
    void shrinkTo(std::size_t count) { count_ = std::min(count_, count); }

    // Whether numberDensity lists the particles near each one (grid.cl): where the program has room for them,
    // and the lists take at most a quarter of the device's memory (else every walk goes over the cells).
    static bool listsNear(const DeviceProgram& program, std::size_t count) {
        const cl_ulong memory = program.device.getInfo<CL_DEVICE_GLOBAL_MEM_SIZE>();
        return program.nearCapacity > 0 && listSize(program, count) * sizeof(cl_int) <= memory / 4;
    }
    static std::size_t listSize(const DeviceProgram& program, std::size_t count) {
        return (count + program.nearBlock - 1) / program.nearBlock * program.nearBlock * program.nearCapacity;
    }
    const bool listNear;  // listsNear for this program and count, passed to numberDensity

    GridArgs<Real> grid;
    cl::Buffer order;

  private:
    DeviceProgram& program_;
    std::size_t count_, cellCount_;
    int dimensions_;
    DeviceScan scan_;
    cl::Buffer key_, perCell_, fill_, sorted_;  // sorted_: rankWithinCells's order, GPUs only
};

}  // namespace mps
