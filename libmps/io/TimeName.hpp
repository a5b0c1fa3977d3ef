#pragma once
// A time as it names folders and files: shortest form, 10 significant digits
// (0, 0.05, 1.25e-05), as OpenFOAM-style time directories read. Ten, so that
// a fixed step's rounding (1e-12 of the time after ~1e5 steps) does not show
// in the name of a stop's folders (6.9621, not 6.96209999999).

#include <sstream>
#include <string>

namespace mps {

inline std::string timeName(double t) {
    std::ostringstream s;
    s.precision(10);
    s << t;
    return s.str();
}

}  // namespace mps
