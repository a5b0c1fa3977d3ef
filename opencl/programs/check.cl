/* The divergence test after a step (formulas/StepCheck.h) and, per work-group, the
 * fastest fluid speed and the smallest id of a bad particle, so the host
 * reads back one small block per step. */

__kernel __attribute__((reqd_work_group_size(WORK_GROUP, 1, 1))) void checkStep(
    const int count, __global const REAL* x, __global const REAL* y, __global const REAL* z,
    __global const REAL* u, __global const REAL* v, __global const REAL* w, __global const int* type,
    __global const int* id, const REAL minX, const REAL minY, const REAL minZ, const REAL maxX,
    const REAL maxY, const REAL maxZ, __global REAL* groupMaxSpeed, __global int* groupBadId) {
    __local REAL speeds[WORK_GROUP];
    __local int bads[WORK_GROUP];
    const int i = get_global_id(0);
    const int lid = get_local_id(0);
    REAL speed = 0;
    int bad = INT_MAX;
    if (i < count) {
        const REAL xi = x[i], yi = y[i], zi = z[i], ui = u[i], vi = v[i], wi = w[i];
        if (type[i] == MPS_FLUID) speed = mps_speed(ui, vi, wi);
        const bool finite = mps_particle_is_finite(xi, yi, zi, ui, vi, wi);
        const bool inside = mps_particle_is_inside(DIM, xi, yi, zi, minX, minY, minZ, maxX, maxY, maxZ);
        if (!finite || !inside) bad = id[i];
        if (!finite && type[i] == MPS_FLUID) speed = INFINITY;
    }
#ifdef PARTIAL_PER_ITEM
    /* CPU devices: one value per work-item, the host takes the largest (a
     * barrier tree there costs more than the host's loop). */
    groupMaxSpeed[i] = speed;
    groupBadId[i] = bad;
#else
    speeds[lid] = speed;
    bads[lid] = bad;
    barrier(CLK_LOCAL_MEM_FENCE);
    for (int stride = WORK_GROUP / 2; stride > 0; stride >>= 1) {
        if (lid < stride) {
            speeds[lid] = fmax(speeds[lid], speeds[lid + stride]);
            bads[lid] = min(bads[lid], bads[lid + stride]);
        }
        barrier(CLK_LOCAL_MEM_FENCE);
    }
    if (lid == 0) {
        groupMaxSpeed[get_group_id(0)] = speeds[0];
        groupBadId[get_group_id(0)] = bads[0];
    }
#endif
}
