#pragma once
// A point or direction in space; 2D cases leave z at 0.

#include <array>
#include <cmath>

namespace mps {

using Vector3 = std::array<double, 3>;

inline double norm(const Vector3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

}  // namespace mps
