/* Fluid particles that left the domain, taken out of the run on the device
 * (DeviceLostParticles.hpp), so that a step that loses one costs a few passes
 * over the particles instead of a state downloaded and set again:
 * markLeaving (the step check's verdict, formulas/StepCheck.h) -> a scan of
 * the marks (the leaving particles before each) -> gatherLeaving (their rows,
 * for the host's record) -> keptOrder (the order gatherParticles of cells.cl
 * takes the kept ones in) -> leavingByIndex, a scan of it, and renumberIndex
 * (host indices as the host's Particles::remove leaves them). */

/* count + 1 work-items: the mark past the last is 0, so that the scan's last value is the count leaving. */
__kernel void markLeaving(const int count, __global const REAL* x, __global const REAL* y, __global const REAL* z,
                          __global const REAL* u, __global const REAL* v, __global const REAL* w,
                          __global const int* type, const REAL minX, const REAL minY, const REAL minZ,
                          const REAL maxX, const REAL maxY, const REAL maxZ, __global int* leaving) {
    const int i = get_global_id(0);
    if (i > count) return;
    leaving[i] = i < count && mps_particle_verdict(DIM, type[i], x[i], y[i], z[i], u[i], v[i], w[i], minX, minY,
                                                   minZ, maxX, maxY, maxZ) == MPS_PARTICLE_LOST;
}

/* The k-th leaving particle's host index, and its position and velocity in rows[6k..6k+5]. */
__kernel void gatherLeaving(const int count, __global const int* leaving, __global const int* before,
                            __global const int* index, __global const REAL* x, __global const REAL* y,
                            __global const REAL* z, __global const REAL* u, __global const REAL* v,
                            __global const REAL* w, __global int* rowIndex, __global REAL* rows) {
    const int i = get_global_id(0);
    if (i >= count || !leaving[i]) return;
    const int k = before[i];
    rowIndex[k] = index[i];
    rows[6 * k] = x[i];
    rows[6 * k + 1] = y[i];
    rows[6 * k + 2] = z[i];
    rows[6 * k + 3] = u[i];
    rows[6 * k + 4] = v[i];
    rows[6 * k + 5] = w[i];
}

/* order[j] is the j-th particle kept, in the arrays' order. */
__kernel void keptOrder(const int count, __global const int* leaving, __global const int* before,
                        __global int* order) {
    const int i = get_global_id(0);
    if (i >= count || leaving[i]) return;
    order[i - before[i]] = i;
}

/* The marks by host index (count + 1 work-items, the last 0), for the scan that renumbers. */
__kernel void leavingByIndex(const int count, __global const int* leaving, __global const int* index,
                             __global int* byIndex) {
    const int i = get_global_id(0);
    if (i > count) return;
    if (i == count)
        byIndex[count] = 0;
    else
        byIndex[index[i]] = leaving[i];
}

/* A kept particle's host index less the leaving particles before it in the host's order. */
__kernel void renumberIndex(const int count, __global const int* removedBefore, __global int* index) {
    const int i = get_global_id(0);
    if (i >= count) return;
    index[i] -= removedBefore[index[i]];
}
