#include "LatticeReference.hpp"

#include <cmath>

#include "mps/KernelWeight.hpp"

namespace mps {

LatticeSums latticeSums(KernelType kernel, int dimensions, double spacing, double re) {
    LatticeSums sums;
    const int reach = static_cast<int>(std::ceil(re / spacing));
    const int reachZ = dimensions == 3 ? reach : 0;
    double F[3] = {0, 0, 0}, weightedR2 = 0;
    for (int i = -reach; i <= reach; ++i)
        for (int j = -reach; j <= reach; ++j)
            for (int k = -reachZ; k <= reachZ; ++k) {
                if (i == 0 && j == 0 && k == 0) continue;
                const double d[3] = {i * spacing, j * spacing, k * spacing};
                const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                if (r >= re) continue;
                const double w = kernelWeight(kernel, r, re);
                ++sums.neighbours;
                sums.n0 += w;
                weightedR2 += w * r * r;
                const int up = dimensions == 3 ? k : j;
                if (up <= 0)
                    for (int a = 0; a < 3; ++a) F[a] -= d[a] / r * w;  // (r_i - r_j) with r_i at the origin
            }
    sums.lambda = weightedR2 / sums.n0;
    sums.F0 = dimensions / sums.n0 * std::sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]);
    return sums;
}

}  // namespace mps
