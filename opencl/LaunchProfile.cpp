#include "LaunchProfile.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace mps {

bool LaunchProfile::requested() {
    for (const char* name : {"CLMPS_PROFILE_LAUNCHES", "CLMPS_PROFILE_KERNELS"}) {
        const char* value = std::getenv(name);
        if (value != nullptr && std::strcmp(value, "0") != 0) return true;
    }
    return false;
}

void LaunchProfile::add(const char* function, const cl::Event& launch, cl::CommandQueue& queue) {
    pending_.emplace_back(function, launch);
    if (pending_.size() >= 4096) collect(queue);  // events hold device resources: don't keep too many
}

void LaunchProfile::collect(cl::CommandQueue& queue) {
    queue.finish();
    for (auto& [name, event] : pending_) {
        const cl_ulong start = event.getProfilingInfo<CL_PROFILING_COMMAND_START>();
        const cl_ulong end = event.getProfilingInfo<CL_PROFILING_COMMAND_END>();
        Totals& t = totals_[name];
        t.seconds += (end - start) * 1e-9;
        if (lastEnd_ > 0 && start > lastEnd_) t.idleBefore += (start - lastEnd_) * 1e-9;
        ++t.launches;
        lastEnd_ = end;
    }
    pending_.clear();
}

void LaunchProfile::print(std::ostream& out) const {
    double busy = 0, idle = 0;
    for (const auto& [name, t] : totals_) {
        busy += t.seconds;
        idle += t.idleBefore;
    }
    char line[160];
    out << "Launch profile (CLMPS_PROFILE_LAUNCHES): device time per function, and the device's idle time\n"
           "before its launches (launch latency, host round trips, and the host's own work between steps)\n";
    std::snprintf(line, sizeof line, "    %-24s %10s %9s %10s %12s\n", "function", "launches", "s", "us each",
                  "idle before");
    out << line;
    for (const auto& [name, t] : totals_) {
        std::snprintf(line, sizeof line, "    %-24s %10ld %9.3f %10.1f %10.3f s\n", name.c_str(), t.launches,
                      t.seconds, 1e6 * t.seconds / t.launches, t.idleBefore);
        out << line;
    }
    std::snprintf(line, sizeof line, "    %-24s %10s %9.3f %10s %10.3f s\n", "all", "", busy, "", idle);
    out << line;
}

}  // namespace mps
