#pragma once
// `kernel` of system/mpsSchemes: the weight function W(r) (formulas/Weight.h).

#include "case/choices/ChoiceTable.hpp"
#include "formulas/Weight.h"

namespace mps {

enum class KernelType : int { Improved = MPS_KERNEL_IMPROVED, Original = MPS_KERNEL_ORIGINAL };

inline const ChoiceTable<KernelType>& kernelChoices() {
    static const ChoiceTable<KernelType> table{
        "kernel",
        "KERNEL",
        {},
        {
            {"improved", KernelType::Improved, MPS_FORMULA(MPS_KERNEL_IMPROVED), {}, "Zhang & Wan 2011"},
            {"original", KernelType::Original, MPS_FORMULA(MPS_KERNEL_ORIGINAL), {}, "Koshizuka & Oka 1996"},
        }};
    return table;
}

}  // namespace mps
