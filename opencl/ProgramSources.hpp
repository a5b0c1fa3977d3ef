#pragma once
// The OpenCL program sources and the formulas they share with the cpu
// reference, embedded at build time (EmbedPrograms.cmake) and compiled at
// run time.

#include <string>

namespace mps {

// The text of a source by its name, e.g. "programs/mps.cl" or "formulas/Weight.h".
const std::string& programSource(const std::string& name);

}  // namespace mps
