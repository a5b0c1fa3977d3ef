#pragma once
// A time as it names folders and files: shortest form, 12 significant digits
// (0, 0.05, 1.25e-05), as OpenFOAM-style time directories read.

#include <sstream>
#include <string>

namespace mps {

inline std::string timeName(double t) {
    std::ostringstream s;
    s.precision(12);
    s << t;
    return s.str();
}

}  // namespace mps
