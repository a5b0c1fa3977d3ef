#pragma once
// `pressureGradient` of system/mpsSchemes: the gradient model of the
// pressure correction (formulas/PressureGradient.h).

#include "case/choices/ChoiceTable.hpp"
#include "formulas/PressureGradient.h"

namespace mps {

enum class PressureGradientType : int {
    Minimum = MPS_GRADIENT_MINIMUM,
    Symmetric = MPS_GRADIENT_SYMMETRIC,
    Corrected = MPS_GRADIENT_CORRECTED,
};

inline const ChoiceTable<PressureGradientType>& pressureGradientChoices() {
    static const ChoiceTable<PressureGradientType> table{"pressureGradient",
                                                         "PRESSURE_GRADIENT",
                                                         {},
                                                         {
                                                             {"minimum",
                                                              PressureGradientType::Minimum,
                                                              MPS_FORMULA(MPS_GRADIENT_MINIMUM),
                                                              {},
                                                              "Koshizuka & Oka 1996, p_min"},
                                                             {"symmetric",
                                                              PressureGradientType::Symmetric,
                                                              MPS_FORMULA(MPS_GRADIENT_SYMMETRIC),
                                                              {},
                                                              "p_i + p_j"},
                                                             {"corrected",
                                                              PressureGradientType::Corrected,
                                                              MPS_FORMULA(MPS_GRADIENT_CORRECTED),
                                                              {},
                                                              "Khayyer & Gotoh 2011, corrective matrix"},
                                                         }};
    return table;
}

}  // namespace mps
