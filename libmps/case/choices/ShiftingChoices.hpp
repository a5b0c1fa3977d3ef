#pragma once
// `shifting` of system/mpsSchemes: the regularisation of the particles'
// arrangement (formulas/Shifting.h); none by default.

#include "case/choices/ChoiceTable.hpp"
#include "formulas/Shifting.h"

namespace mps {

enum class ShiftingType : int { None = MPS_SHIFTING_NONE, Fickian = MPS_SHIFTING_FICKIAN };

inline const ChoiceTable<ShiftingType>& shiftingChoices() {
    static const ChoiceTable<ShiftingType> table{
        "shifting",
        "SHIFTING",
        {{"coefficient", &SchemeSettings::shiftingCoefficient, 0, 0.5},
         {"maxShift", &SchemeSettings::maxShift, 0, 0.5},
         {"beta", &SchemeSettings::shiftingBeta, 0, 1}},
        {
            {"none", ShiftingType::None, MPS_FORMULA(MPS_SHIFTING_NONE), {}, "no shifting"},
            {"fickian",
             ShiftingType::Fickian,
             MPS_FORMULA(MPS_SHIFTING_FICKIAN),
             {"coefficient", "maxShift", "beta"},
             "Lind et al. 2012, surface of Khayyer et al. 2017"},
        }};
    return table;
}

}  // namespace mps
