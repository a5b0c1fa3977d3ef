#include "ProgramOptions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mps {

// Work-items per matrix row in the product: one on a CPU; on a GPU enough
// that a row's ~30 (2D) or ~120 (3D) entries are read in coalesced runs.
// The rest of the layout follows from it (buildOptions). CLMPS_LAYOUT=gpu
// takes a GPU's layout on any device, so that the tests run its code on PoCL.
// CLMPS_ROW_LANES=2|4|8|16|32 sets a GPU layout's lanes, for the benchmarks
// (fewer lanes: more of a row's entries a lane, fewer barrier trees a work-group).
std::size_t rowLanesFor(const cl::Device& device, int dimensions) {
    const char* layout = std::getenv("CLMPS_LAYOUT");
    const bool gpu = layout != nullptr && std::string(layout) == "gpu";
    if (!gpu && !(device.getInfo<CL_DEVICE_TYPE>() & CL_DEVICE_TYPE_GPU)) return 1;
    if (const char* lanes = std::getenv("CLMPS_ROW_LANES")) {
        const std::string text = lanes;
        for (std::size_t n = 2; n <= 32; n *= 2)
            if (text == std::to_string(n)) return n;
        throw std::runtime_error("CLMPS_ROW_LANES=" + text + ": the lanes a matrix row are 2, 4, 8, 16 or 32");
    }
    return dimensions == 3 ? 32 : 8;
}

int cellReachFor(std::size_t rowLanes) { return rowLanes == 1 ? 2 : 1; }

// On GPUs the lists are off: on an H100 they made the seed tank's step 36.4 ms instead of 33.0 (writing them
// scattered costs more than the candidate checks they save; RESULTS.md, "the coarse-first cycle, the lists").
// CLMPS_NEAR_LISTS=1 turns them on there, for the benchmarks.
bool nearListsOnGpus() {
    const char* value = std::getenv("CLMPS_NEAR_LISTS");
    return value != nullptr && std::string(value) != "0";
}

// The product's rows on GPUs: by default a barrier tree over each block of rows' lanes (laneRowTimes);
// CLMPS_PRODUCT_BATCHES=1 keeps the lanes' parts of 128 rows in local memory and adds them after one barrier
// (batchRowTimes), for the benchmarks until a GPU has timed it.
bool productBatchesOnGpus() {
    const char* value = std::getenv("CLMPS_PRODUCT_BATCHES");
    return value != nullptr && std::string(value) != "0";
}

// fillRows's work-group on GPUs, in rows of ROW_LANES: a whole group takes as many chunks of candidates as its
// longest row, and every chunk ends at a barrier of the group (ppe.cl). 2 rows of 32 lanes (3D): on an H200
// the seed tank's fillRows took 3.48 ms a step with 8 rows a group, 3.21 with 4, 3.10 with 2 and 3.25 with 1
// (RESULTS.md, 2026-12-24, evening). Rows of fewer lanes (2D) keep the whole work-group, untimed.
// CLMPS_FILL_ROWS_A_GROUP=1|2|4|... (at most the rows of a work-group) sets it, for the benchmarks.
std::size_t fillGroupFor(std::size_t workGroup, std::size_t rowLanes) {
    const std::size_t most = workGroup / rowLanes;
    const std::size_t rows =
        countFromEnvironment("CLMPS_FILL_ROWS_A_GROUP", rowLanes >= 32 ? std::min<std::size_t>(2, most) : most);
    if (rows == 0 || rows > most || (rows & (rows - 1)) != 0)
        throw std::runtime_error("CLMPS_FILL_ROWS_A_GROUP=" + std::to_string(rows) +
                                 ": the rows of fillRows's work-group are a power of two up to " +
                                 std::to_string(most));
    return rows * rowLanes;
}

// The one work-group of the whole-solve launches on GPUs (ONE_GROUP: multigridCellCycle, cgOneGroup). 1,024
// work-items on NVIDIA's cards: on an H200 the cells' cycle took 53.6 us at 256, 42.1 at 512 and 39.1 at 1,024,
// its first level (637 cells of the seed tank) in one turn (RESULTS.md, 2026-12-24, evening). Elsewhere the
// work-group of the other launches, until a card of theirs is timed: a compiler may refuse a larger group for a
// kernel that needs many registers, and the program is built whole. CLMPS_ONE_GROUP=32|64|...|1024 (at most the
// device's work-group) sets another, for the benchmarks and the tests.
std::size_t oneGroupFor(const cl::Device& device) {
    const std::size_t most = std::min<std::size_t>(
        {1024, device.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>(), device.getInfo<CL_DEVICE_MAX_WORK_ITEM_SIZES>()[0]});
    const bool nvidia = device.getInfo<CL_DEVICE_VENDOR>().find("NVIDIA") != std::string::npos;
    const std::size_t items = countFromEnvironment("CLMPS_ONE_GROUP", nvidia ? most : workGroupFor(device));
    if (items < 32 || items > most || (items & (items - 1)) != 0)
        throw std::runtime_error("CLMPS_ONE_GROUP=" + std::to_string(items) +
                                 ": the work-items of the one-launch solves are a power of two from 32 to " +
                                 std::to_string(most) + " on this device");
    return items;
}

// The cells' particles by the column's axis on GPUs (COLUMN_ORDER of grid.cl), so that each walk takes only the
// part of a column's run within its radius: on an H200 the one-work-item walks gained 20-38 % (RESULTS.md). By
// default (1) fillRows also cuts its columns to the Laplacian's radius, a run a column found once a row (ppe.cl's
// FILL_ROWS_RUNS_): the seed tank's fillRows 2.89 -> 2.01 ms and its step 14.96 -> 13.99 ms on an H200 (each of its
// lanes searching the runs itself had lost 61 %). CLMPS_COLUMN_ORDER=0 (the cell's order) and =2 (fillRows walks its
// columns whole: FILL_ROWS_WHOLE_COLUMNS) are for the benchmarks. The setting: 1 (unset or "1"), 0 ("0"), else 2.
int columnOrderOnGpus() {
    const char* value = std::getenv("CLMPS_COLUMN_ORDER");
    if (value == nullptr || std::string(value) == "1") return 1;
    return std::string(value) == "0" ? 0 : 2;
}

std::size_t countFromEnvironment(const char* name, std::size_t fallback) {
    const char* value = std::getenv(name);
    if (value == nullptr) return fallback;
    const std::string text = value;
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 18)
        throw std::runtime_error(std::string(name) + "=" + text + ": a whole number of at least 0 is expected");
    return static_cast<std::size_t>(std::stoull(text));
}

// Room for twice the particles of a lattice within the largest radius, and a few: a particle with more
// walks the cells instead (grid.cl).
int nearCapacityFor(const StepConstants& k) {
    const double r = k.model.largestRadius() / k.model.spacing, pi = 3.14159265358979;
    if (!(r > 0 && r < 20)) return 0;  // no lists: a model that the backend refuses next, or radii past use
    const double lattice = k.dimensions == 3 ? 4.0 / 3.0 * pi * r * r * r : pi * r * r;
    return static_cast<int>(std::ceil(2 * lattice)) + 8;
}

std::string buildOptions(const StepConstants& k, const ProgramFeatures& f, bool isDouble, bool accDouble,
                         std::size_t workGroup, std::size_t rowLanes, std::size_t oneGroup) {
    const MpsModel& m = k.model;
    std::ostringstream o;
    o << "-cl-std=CL1.2 -DREAL=" << (isDouble ? "double" : "float") << " -DDIM=" << k.dimensions
      << " -DWORK_GROUP=" << workGroup << " -DROW_LANES=" << rowLanes
      << " -DCELL_REACH=" << cellReachFor(rowLanes);
    if (rowLanes == 1)  // a CPU device: see linalg.cl, and grid.cl for the lists
        o << " -DPARTIAL_PER_ITEM -DNEAR_CAPACITY=" << nearCapacityFor(k);
    else if (nearListsOnGpus())
        o << " -DNEAR_CAPACITY=" << nearCapacityFor(k) << " -DNEAR_BLOCK=32";
    if (rowLanes > 1 && productBatchesOnGpus()) o << " -DPRODUCT_BATCHES";
    const int columnOrder = rowLanes > 1 ? columnOrderOnGpus() : 0;
    if (columnOrder > 0) o << " -DCOLUMN_ORDER";
    if (columnOrder == 2) o << " -DFILL_ROWS_WHOLE_COLUMNS";
    if (rowLanes > 1)  // a level-1 cell's block: its 3^DIM stencil entries, a work-item each, in a power of two
        o << " -DFILL_GROUP=" << fillGroupFor(workGroup, rowLanes) << " -DONE_GROUP=" << oneGroup
          << " -DCELL_BLOCK=" << (k.dimensions == 3 ? 32 : 16);
    if (accDouble) o << " -DHAS_FP64";
    if (f.motion) o << " -DHAS_MOTION";
    if (m.viscous()) o << " -DHAS_VISCOSITY";
    if (m.collision) o << " -DHAS_COLLISION " << collisionChoices().buildOption(m.collisionType);
    if (m.shifts()) o << " -DHAS_SHIFTING";
    if (!k.solids.empty()) o << " -DHAS_WALL_GUARD";
    o << ' ' << kernelChoices().buildOption(m.kernel) << ' '
      << surfaceDetectionChoices().buildOption(m.surface) << ' '
      << surfacePressureChoices().buildOption(m.surfacePressure) << ' '
      << pressureSourceChoices().buildOption(m.source) << ' '
      << pressureGradientChoices().buildOption(m.gradient) << ' '
      << pressureLaplacianChoices().buildOption(m.pressureLaplacian) << ' ' << shiftingChoices().buildOption(m.shifting);
    return o.str();
}

std::vector<std::string> programFiles(bool accDouble) {
    std::vector<std::string> files;
    if (accDouble) files.push_back("programs/fp64.cl");
    for (const char* f : {"Real.h", "ParticleTypes.h", "Weight.h", "Laplacian.h", "Kinematics.h",
                          "Viscosity.h", "Collision.h", "SurfaceDetection.h", "PressureSource.h",
                          "PressureEquation.h", "PressureGradient.h", "SurfacePressure.h", "Shifting.h", "StepCheck.h", "WallGuard.h", "Multigrid.h"})
        files.push_back(std::string("formulas/") + f);
    for (const char* f : {"SolverSlots.h", "grid.cl", "lanes.cl", "cells.cl", "scan.cl", "mps.cl", "ppe.cl", "linalg.cl",
                          "matrixFree.cl", "multigrid.cl", "check.cl", "lost.cl", "gather.cl"})
        files.push_back(std::string("programs/") + f);
    return files;
}

std::size_t workGroupFor(const cl::Device& d) {
    return std::min<std::size_t>(256, d.getInfo<CL_DEVICE_MAX_WORK_GROUP_SIZE>());
}

}  // namespace mps
