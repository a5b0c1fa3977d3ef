#pragma once
// mpsSolver's command line: -case DIR and the flags that override controlDict.

#include <optional>
#include <string>
#include <vector>

#include "case/Case.hpp"

namespace mps {

struct Arguments {
    std::string caseDir = ".";
    std::optional<std::string> backend, device, platform, precision;
    std::optional<double> endTime;
    bool listDevices = false;
    bool help = false;
};

// Throws InputError naming the bad flag and listing the valid ones.
Arguments parseArguments(const std::vector<std::string>& args);
// Applies the overrides to the case read from its folder.
void applyArguments(const Arguments& args, Case& c);
std::string usage();

}  // namespace mps
