#pragma once
// Device time per launched function of the program, from OpenCL profiling
// events, for performance work (tests/benchmarks/RESULTS.md). Switched on by
// the environment variable CLMPS_PROFILE_LAUNCHES=1 (CLMPS_PROFILE_KERNELS,
// its earlier name, too): every launch then keeps its event, and the table
// goes to stderr when the process ends. Besides each function's own time it
// counts the device's idle time before each launch (start minus the end of
// the launch before), which is where launch latency and host round trips show.

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "ClBindings.hpp"

namespace mps {

class LaunchProfile {
  public:
    static bool requested();  // CLMPS_PROFILE_LAUNCHES (or CLMPS_PROFILE_KERNELS) is set and not "0"

    void add(const char* function, const cl::Event& launch, cl::CommandQueue& queue);
    // Waits for the queue and adds up the events kept so far.
    void collect(cl::CommandQueue& queue);
    void print(std::ostream& out) const;

  private:
    struct Totals {
        double seconds = 0, idleBefore = 0;
        long launches = 0;
    };
    std::vector<std::pair<std::string, cl::Event>> pending_;
    std::map<std::string, Totals> totals_;
    cl_ulong lastEnd_ = 0;
};

}  // namespace mps
