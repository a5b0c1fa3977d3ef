/* One step of the particle state until the pressure step lands: fluid under
 * gravity (symplectic Euler), walls on their prescribed motion; then the
 * divergence check and, per work-group, the fastest fluid speed and the first
 * bad particle, so the host reads back one small block per step.
 *
 * Build options: -DREAL=float|double -DDIM=2|3 -DWORK_GROUP=n
 *                -DHAS_MOTION (only for cases with moving walls)
 * mps_common.h is prepended by the host. */

__kernel __attribute__((reqd_work_group_size(WORK_GROUP, 1, 1)))
void advanceParticles(const int count,
                      __global REAL* x, __global REAL* y, __global REAL* z,
                      __global REAL* u, __global REAL* v, __global REAL* w,
                      __global const int* type,
#ifdef HAS_MOTION
                      __global const int* motion,
                      __global const REAL* homeX, __global const REAL* homeY, __global const REAL* homeZ,
                      __global const REAL* motionState, /* per motion: offset xyz, velocity xyz */
#endif
                      const REAL dt, const REAL gx, const REAL gy, const REAL gz,
                      const REAL minX, const REAL minY, const REAL minZ,
                      const REAL maxX, const REAL maxY, const REAL maxZ,
                      __global REAL* groupMaxSpeed, __global int* groupBadParticle)
{
    __local REAL speeds[WORK_GROUP];
    __local int bads[WORK_GROUP];
    const int i = get_global_id(0);
    const int lid = get_local_id(0);
    REAL speed = 0;
    int bad = INT_MAX;

    if (i < count) {
        REAL xi = x[i], yi = y[i], zi = z[i], ui = u[i], vi = v[i], wi = w[i];
        if (type[i] == MPS_FLUID) {
            ui += gx * dt;
            vi += gy * dt;
            wi += gz * dt;
            xi += ui * dt;
            yi += vi * dt;
            zi += wi * dt;
            speed = sqrt(ui * ui + vi * vi + wi * wi);
        }
#ifdef HAS_MOTION
        else if (motion[i] >= 0) {
            __global const REAL* m = motionState + 6 * motion[i];
            xi = homeX[i] + m[0];
            yi = homeY[i] + m[1];
            zi = homeZ[i] + m[2];
            ui = m[3];
            vi = m[4];
            wi = m[5];
        }
#endif
        x[i] = xi; y[i] = yi; z[i] = zi;
        u[i] = ui; v[i] = vi; w[i] = wi;
        const bool finite = isfinite(xi) && isfinite(yi) && isfinite(zi) &&
                            isfinite(ui) && isfinite(vi) && isfinite(wi);
        bool inside = xi >= minX && xi <= maxX && yi >= minY && yi <= maxY;
#if DIM == 3
        inside = inside && zi >= minZ && zi <= maxZ;
#endif
        if (!finite || !inside) bad = i;
    }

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
        groupBadParticle[get_group_id(0)] = bads[0];
    }
}
