#pragma once
// `pressureSource` of system/mpsSchemes: the right-hand side of the pressure
// equation (formulas/PressureSource.h).

#include "case/choices/ChoiceTable.hpp"
#include "formulas/PressureSource.h"

namespace mps {

enum class PressureSourceType : int {
    Density = MPS_SOURCE_DENSITY,
    Mixed = MPS_SOURCE_MIXED,
    HigherOrder = MPS_SOURCE_HIGHER_ORDER,
    ErrorCompensating = MPS_SOURCE_ERROR_COMPENSATING,
};

inline const ChoiceTable<PressureSourceType>& pressureSourceChoices() {
    static const ChoiceTable<PressureSourceType> table{"pressureSource",
                                                       "PRESSURE_SOURCE",
                                                       {{"gamma", &SchemeSettings::gamma, 0, 1},
                                                        {"referenceDeltaT", &SchemeSettings::referenceDeltaT, 0, 1}},
                                                       {
                                                           {"density",
                                                            PressureSourceType::Density,
                                                            MPS_FORMULA(MPS_SOURCE_DENSITY),
                                                            {},
                                                            "Koshizuka & Oka 1996"},
                                                           {"mixed",
                                                            PressureSourceType::Mixed,
                                                            MPS_FORMULA(MPS_SOURCE_MIXED),
                                                            {"gamma", "referenceDeltaT"},
                                                            "Tanaka & Masunaga 2010, Lee et al. 2011"},
                                                           {"higherOrder",
                                                            PressureSourceType::HigherOrder,
                                                            MPS_FORMULA(MPS_SOURCE_HIGHER_ORDER),
                                                            {},
                                                            "Khayyer & Gotoh 2009, HS"},
                                                           {"errorCompensating",
                                                            PressureSourceType::ErrorCompensating,
                                                            MPS_FORMULA(MPS_SOURCE_ERROR_COMPENSATING),
                                                            {},
                                                            "Khayyer & Gotoh 2011, HS + ECS"},
                                                       }};
    return table;
}

}  // namespace mps
