/* The formulas of the method (libmps/formulas), one copy of the maths for
 * the cpu reference (compiled by g++) and for the OpenCL programs (embedded
 * and compiled at run time), in the common subset of C++ and OpenCL C: plain
 * functions of numbers and private pointers, no templates, no references.
 * On the device the headers are concatenated in the order of
 * ProgramOptions.cpp, so their #includes are for the host only.
 *
 * The number types:
 *  - mps_real: a particle's numbers and the per-pair terms; double on the
 *    host, REAL on the device (the build option -DREAL=float|double);
 *  - mps_acc: sums over neighbours, double wherever the device has it
 *    (HAS_FP64), so single precision keeps its sums. */
#ifndef MPS_FORMULAS_REAL_H
#define MPS_FORMULAS_REAL_H

#ifdef __OPENCL_VERSION__
typedef REAL mps_real;
#ifdef HAS_FP64
typedef double mps_acc;
#else
typedef float mps_acc;
#endif
/* static: C99's plain inline leaves an undefined symbol wherever the compiler does not inline. */
#define MPS_INLINE static inline
#else
#include <math.h>
typedef double mps_real;
typedef double mps_acc;
#define MPS_INLINE inline
#endif

#endif
