#pragma once
// `surfacePressure` of system/mpsSchemes: the pressure set on the surface
// particles (formulas/SurfacePressure.h); zero by default, as in the seed.

#include "case/choices/ChoiceTable.hpp"
#include "formulas/SurfacePressure.h"

namespace mps {

enum class SurfacePressureType : int {
    Zero = MPS_SURFACE_PRESSURE_ZERO,
    Extrapolated = MPS_SURFACE_PRESSURE_EXTRAPOLATED,
};

inline const ChoiceTable<SurfacePressureType>& surfacePressureChoices() {
    static const ChoiceTable<SurfacePressureType> table{
        "surfacePressure",
        "SURFACE_PRESSURE",
        {{"distance", &SchemeSettings::surfaceDistance, 0, 2}},
        {
            {"zero", SurfacePressureType::Zero, MPS_FORMULA(MPS_SURFACE_PRESSURE_ZERO), {},
             "Koshizuka & Oka 1996, p = 0 on the surface particles"},
            {"extrapolated",
             SurfacePressureType::Extrapolated,
             MPS_FORMULA(MPS_SURFACE_PRESSURE_EXTRAPOLATED),
             {"distance"},
             "p = 0 at distance l0 beyond the surface particles, along the corrected gradient"},
        }};
    return table;
}

}  // namespace mps
