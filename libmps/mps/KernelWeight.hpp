#pragma once
// W(r) of the kernel the case chose, for host code (formulas/Weight.h).

#include "case/choices/KernelChoices.hpp"
#include "formulas/Weight.h"

namespace mps {

inline double kernelWeight(KernelType kernel, double r, double re) {
    return mps_weight(static_cast<int>(kernel), r, re);
}

}  // namespace mps
