#pragma once
// `surfaceDetection` of system/mpsSchemes: which particles are on the free
// surface, where p = 0 (formulas/SurfaceDetection.h).

#include "case/choices/ChoiceTable.hpp"
#include "formulas/SurfaceDetection.h"

namespace mps {

enum class SurfaceDetectionType : int {
    NumberDensity = MPS_SURFACE_NUMBER_DENSITY,
    Asymmetry = MPS_SURFACE_ASYMMETRY,
};

inline const ChoiceTable<SurfaceDetectionType>& surfaceDetectionChoices() {
    static const ChoiceTable<SurfaceDetectionType> table{
        "surfaceDetection",
        "SURFACE_DETECTION",
        {{"beta", &SchemeSettings::beta, 0, 1}, {"alpha", &SchemeSettings::alpha, 0, 10}},
        {
            {"numberDensity",
             SurfaceDetectionType::NumberDensity,
             MPS_FORMULA(MPS_SURFACE_NUMBER_DENSITY),
             {"beta"},
             "Koshizuka & Oka 1996"},
            {"asymmetry",
             SurfaceDetectionType::Asymmetry,
             MPS_FORMULA(MPS_SURFACE_ASYMMETRY),
             {"beta", "alpha"},
             "Zhang & Wan 2011"},
        }};
    return table;
}

}  // namespace mps
