// Device-to-device copy bandwidth through OpenCL (bytes read + written per
// second), the ceiling the floors in RESULTS.md are computed with.
//   deviceBandwidth [platform substring]

#include <chrono>
#include <cstdio>
#include <string>

#include "ClBindings.hpp"
#include "OpenClDevices.hpp"

int main(int argc, char** argv) {
    mps::BackendSettings settings;
    if (argc > 1) settings.platform = argv[1];
    const mps::DeviceChoice choice = mps::chooseDevice(settings);
    cl::Context context(choice.device);
    cl::CommandQueue queue(context, choice.device);
    const std::size_t bytes = std::size_t(1) << 30;
    cl::Buffer a(context, CL_MEM_READ_WRITE, bytes), b(context, CL_MEM_READ_WRITE, bytes);
    queue.enqueueFillBuffer(a, cl_float(1), 0, bytes);
    queue.enqueueCopyBuffer(a, b, 0, 0, bytes);  // warm-up
    queue.finish();
    double best = 1e30;
    for (int k = 0; k < 10; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        queue.enqueueCopyBuffer(a, b, 0, 0, bytes);
        queue.finish();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::printf("%s: copy of 1 GiB in %.3f ms: %.2f TB/s (read + write)\n",
                mps::deviceName(choice.device).c_str(), best * 1e3, 2.0 * bytes / best / 1e12);
}
