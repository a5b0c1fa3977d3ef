#pragma once
// The kernel W(r) the case chose; the formulas are in mps_common.h, shared
// with the OpenCL kernels.

#include "mps/MpsModel.hpp"
#include "mps_common.h"

namespace mps {

inline double kernelWeight(KernelType kernel, double r, double re) {
    return kernel == KernelType::Original ? mps_weight_original(r, re) : mps_weight_improved(r, re);
}

}  // namespace mps
