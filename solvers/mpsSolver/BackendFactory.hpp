#pragma once
// Turns the backend settings into a Backend: the cpu reference or OpenCL.

#include <memory>
#include <ostream>

#include "case/Case.hpp"
#include "mps/Backend.hpp"

namespace mps {

std::unique_ptr<Backend> makeBackend(const Case& c, const StepConstants& constants, std::ostream& log);

// Lists OpenCL devices, or says that this build has no OpenCL backend.
void listDevices(std::ostream& out);

}  // namespace mps
