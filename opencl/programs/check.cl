/* The test after a step (formulas/StepCheck.h) and, per work-group, the
 * fastest speed of the fluid inside the domain, the same over the fluid with a
 * particle within the largest radius (numberDensity's `isolated` 0), and the
 * smallest index of a bad and of a lost particle, so the host reads back one
 * small block per step. */

__kernel __attribute__((reqd_work_group_size(WORK_GROUP, 1, 1))) void checkStep(
    const int count, __global const REAL* x, __global const REAL* y, __global const REAL* z,
    __global const REAL* u, __global const REAL* v, __global const REAL* w, __global const int* isolated,
    __global const int* type, __global const int* index, const REAL minX, const REAL minY, const REAL minZ,
    const REAL maxX, const REAL maxY, const REAL maxZ, __global REAL* groupMaxSpeed,
    __global REAL* groupMaxCoupledSpeed, __global int* groupBadIndex, __global int* groupLostIndex) {
    __local REAL speeds[WORK_GROUP], coupledSpeeds[WORK_GROUP];
    __local int bads[WORK_GROUP], losts[WORK_GROUP];
    const int i = get_global_id(0);
    const int lid = get_local_id(0);
    REAL speed = 0, coupledSpeed = 0;
    int bad = INT_MAX, lost = INT_MAX;
    if (i < count) {
        const REAL ui = u[i], vi = v[i], wi = w[i];
        const int verdict =
            mps_particle_verdict(DIM, type[i], x[i], y[i], z[i], ui, vi, wi, minX, minY, minZ, maxX, maxY, maxZ);
        if (type[i] == MPS_FLUID && verdict != MPS_PARTICLE_LOST)
            speed = verdict == MPS_PARTICLE_BAD ? INFINITY : mps_speed(ui, vi, wi);
        if (!isolated[i]) coupledSpeed = speed;
        if (verdict == MPS_PARTICLE_BAD) bad = index[i];
        if (verdict == MPS_PARTICLE_LOST) lost = index[i];
    }
#ifdef PARTIAL_PER_ITEM
    /* CPU devices: one value per work-item, the host takes the largest (a
     * barrier tree there costs more than the host's loop). */
    groupMaxSpeed[i] = speed;
    groupMaxCoupledSpeed[i] = coupledSpeed;
    groupBadIndex[i] = bad;
    groupLostIndex[i] = lost;
#else
    speeds[lid] = speed;
    coupledSpeeds[lid] = coupledSpeed;
    bads[lid] = bad;
    losts[lid] = lost;
    barrier(CLK_LOCAL_MEM_FENCE);
    for (int stride = WORK_GROUP / 2; stride > 0; stride >>= 1) {
        if (lid < stride) {
            speeds[lid] = fmax(speeds[lid], speeds[lid + stride]);
            coupledSpeeds[lid] = fmax(coupledSpeeds[lid], coupledSpeeds[lid + stride]);
            bads[lid] = min(bads[lid], bads[lid + stride]);
            losts[lid] = min(losts[lid], losts[lid + stride]);
        }
        barrier(CLK_LOCAL_MEM_FENCE);
    }
    if (lid == 0) {
        groupMaxSpeed[get_group_id(0)] = speeds[0];
        groupMaxCoupledSpeed[get_group_id(0)] = coupledSpeeds[0];
        groupBadIndex[get_group_id(0)] = bads[0];
        groupLostIndex[get_group_id(0)] = losts[0];
    }
#endif
}
