#pragma once
// Exclusive prefix sum of ints on the device: blocks of one work-group, then
// the block sums scanned the same way (recursively) and added back; on CPU
// devices one loop by one work-item (scan.cl).

#include <vector>

#include "DeviceProgram.hpp"

namespace mps {

class DeviceScan {
  public:
    // out[i] = in[0] + ... + in[i - 1] for i < n; with clearIn, in[i] = 0 once read (a count ready for the next
    // round without a fill).
    void exclusive(DeviceProgram& program, const cl::Buffer& in, cl::Buffer& out, std::size_t n,
                   bool clearIn = false);

  private:
    struct Level {
        std::size_t capacity = 0;
        cl::Buffer sums, scanned;
    };
    std::vector<Level> levels_;
};

}  // namespace mps
