#include "DeviceProgram.hpp"

#include <chrono>

#include "OpenClDevices.hpp"

namespace mps {

DeviceProgram::DeviceProgram(const cl::Device& d, const std::vector<std::string>& sources,
                             const std::string& options, std::size_t wg)
    : device(d), context(d), queue(context, d), workGroup(wg) {
    const auto start = std::chrono::steady_clock::now();
    program = buildProgram(context, device, "clMPS step", sources, options);
    buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

cl::Kernel& DeviceProgram::kernelNamed(const char* name) {
    auto it = kernels_.find(name);
    if (it == kernels_.end()) it = kernels_.emplace(name, cl::Kernel(program, name)).first;
    return it->second;
}

}  // namespace mps
