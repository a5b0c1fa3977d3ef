#include "DeviceScan.hpp"

namespace mps {

void DeviceScan::exclusive(DeviceProgram& program, const cl::Buffer& in, cl::Buffer& out, std::size_t n,
                           bool clearIn) {
    const cl_int clear = clearIn ? 1 : 0;
    if (program.partialPerItem) {
        program.run("scanSerially", 1, static_cast<cl_int>(n), in, clear, out);
        return;
    }
    const std::size_t blocks = program.groupsFor(n);
    std::size_t depth = 0;
    // Levels of block sums, allocated once for the largest n seen.
    for (std::size_t m = n;; m = program.groupsFor(m), ++depth) {
        if (levels_.size() <= depth) levels_.emplace_back();
        Level& level = levels_[depth];
        const std::size_t sums = program.groupsFor(m);
        if (level.capacity < sums) {
            level.capacity = sums;
            level.sums = program.buffer<cl_int>(sums);
            level.scanned = program.buffer<cl_int>(sums);
        }
        if (sums == 1) break;
    }
    program.run("scanBlocks", n, static_cast<cl_int>(n), in, clear, out, levels_[0].sums);
    if (blocks == 1) return;
    // Scan the block sums level by level, then add each level back into the one below.
    std::vector<std::size_t> sizes{blocks};
    for (std::size_t d = 0; sizes.back() > 1; ++d) {
        const std::size_t m = sizes.back();
        program.run("scanBlocks", m, static_cast<cl_int>(m), levels_[d].sums, cl_int(0), levels_[d].scanned,
                    levels_[d + 1].sums);
        sizes.push_back(program.groupsFor(m));
    }
    for (std::size_t d = sizes.size() - 1; d-- > 1;)
        program.run("addBlockSums", sizes[d - 1], static_cast<cl_int>(sizes[d - 1]), levels_[d - 1].scanned,
                    levels_[d].scanned);
    program.run("addBlockSums", n, static_cast<cl_int>(n), out, levels_[0].scanned);
}

}  // namespace mps
