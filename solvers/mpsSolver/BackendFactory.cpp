#include "BackendFactory.hpp"

#include <stdexcept>

#include "mps/ReferenceBackend.hpp"
#ifdef MPS_WITH_OPENCL
#include "OpenClBackend.hpp"
#endif

namespace mps {

std::unique_ptr<Backend> makeBackend(const Case& c, const StepConstants& constants, std::ostream& log) {
    const BackendSettings& b = c.control.backend;
    if (b.type == "cpu") {
        if (b.precision == "single") log << "Note: the cpu reference computes in double precision\n";
        return std::make_unique<ReferenceBackend>(constants);
    }
#ifdef MPS_WITH_OPENCL
    ProgramFeatures features;
    features.motion = !c.motions.empty();
    return makeOpenClBackend(b, constants, features, log);
#else
    (void)log;
    throw std::runtime_error(
        "this mpsSolver is built without OpenCL (MPS_WITH_OPENCL=OFF); valid backend: cpu");
#endif
}

void listDevices(std::ostream& out) {
#ifdef MPS_WITH_OPENCL
    listOpenClDevices(out);
#else
    out << "This mpsSolver is built without OpenCL (MPS_WITH_OPENCL=OFF)\n";
#endif
}

}  // namespace mps
