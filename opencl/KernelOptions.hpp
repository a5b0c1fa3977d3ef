#pragma once
// The program every OpenCL backend stage is built from: its source files and
// its -D defines (structure only; numbers are kernel arguments).

#include <string>
#include <vector>

#include "ClWrapper.hpp"
#include "OpenCl.hpp"

namespace mps {

// Work-items per matrix row in the product (ROW_LANES of linalg.cl); one
// lane a row is the layout for CPU devices (PARTIAL_PER_ITEM).
std::size_t rowLanesFor(const cl::Device& device, int dimensions);

// Cells of the device's neighbour search are the largest radius over this
// wide, and the loops look this many cells each way (CELL_REACH of grid.cl):
// 2 for CPU devices, where looking at fewer particles pays; 1 on GPUs, where
// 2 cost more in the scan and the sort over 8x the cells in 3D than it saved
// (tests/benchmarks/RESULTS.md).
int cellReachFor(std::size_t rowLanes);

std::string buildOptions(const StepConstants& k, const KernelFeatures& f, bool isDouble, bool accDouble,
                         std::size_t workGroup, std::size_t rowLanes);

// The sources, fp64.cl first where the sums are in double.
std::vector<std::string> kernelFiles(bool accDouble);

// The work-group size of every kernel.
std::size_t workGroupFor(const cl::Device& device);

}  // namespace mps
