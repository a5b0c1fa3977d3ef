#pragma once
// Finding OpenCL devices and building programs for them (inside opencl/ only).

#include <string>
#include <vector>

#include "ClBindings.hpp"
#include "case/ControlDict.hpp"

namespace mps {

struct DeviceChoice {
    cl::Platform platform;
    cl::Device device;
    int index = 0;  // in the numbering of listOpenClDevices
};

// Every device of every platform whose name contains `platformFilter`
// (case-insensitive; empty: all), in listing order.
std::vector<DeviceChoice> openClDevices(const std::string& platformFilter);
DeviceChoice chooseDevice(const BackendSettings& settings);
std::string deviceName(const cl::Device& device);
bool supportsDouble(const cl::Device& device);

// Builds `sources` concatenated; on failure throws with the program name,
// the options, the device and the build log.
cl::Program buildProgram(const cl::Context& context, const cl::Device& device, const std::string& name,
                         const std::vector<std::string>& sources, const std::string& options);

}  // namespace mps
