/* Formulas shared by the host (g++) and the device (OpenCL C): one copy of
 * the maths, so the CPU reference and the kernels cannot drift apart.
 * On the device REAL comes from the build options (-DREAL=float|double). */
#ifndef MPS_COMMON_H
#define MPS_COMMON_H

#ifdef __OPENCL_VERSION__
typedef REAL mps_real;
#else
typedef double mps_real;
#endif

/* Particle types, as written to the `type` array. */
#define MPS_FLUID 0
#define MPS_WALL 1
#define MPS_DUMMY 2

/* Improved kernel (Zhang & Wan 2011), non-singular at r = 0:
 * W(r) = re / (0.85 r + 0.15 re) - 1 for r < re. */
inline mps_real mps_weight_improved(mps_real r, mps_real re) {
    return r < re ? re / ((mps_real)0.85 * r + (mps_real)0.15 * re) - (mps_real)1 : (mps_real)0;
}

/* Original kernel (Koshizuka & Oka 1996): W(r) = re / r - 1, singular at 0. */
inline mps_real mps_weight_original(mps_real r, mps_real re) {
    return r < re ? re / r - (mps_real)1 : (mps_real)0;
}

#endif
