#pragma once
// The .cl sources, embedded at build time and compiled at run time.

#include <string>

namespace mps {

// The text of opencl/<name> (e.g. "kernels/advance.cl", "mps_common.h").
const std::string& kernelSource(const std::string& name);

}  // namespace mps
