/* The MPS models on the sorted particle arrays, one work-item per particle;
 * the same formulas, in the same order of operations, as libmps/mps.
 * Structure comes from defines: HAS_VISCOSITY, HAS_MOTION, KERNEL_ORIGINAL,
 * SURFACE_ASYMMETRY, SOURCE_MIXED, GRADIENT_SYMMETRIC; numbers are arguments. */

/* Explicit step (ExplicitStep.cpp): fluid u* = u + dt (nu lap u + g),
 * r* = r + dt u*; walls and dummies to their prescribed motion. Reads the
 * start-of-step arrays, writes the *Next ones. */
__kernel void explicitStep(const int count,
                           __global const REAL* x, __global const REAL* y, __global const REAL* z,
                           __global const REAL* u, __global const REAL* v, __global const REAL* w,
                           __global const int* type,
#ifdef HAS_MOTION
                           __global const int* motion,
                           __global const REAL* homeX, __global const REAL* homeY, __global const REAL* homeZ,
                           __global const REAL* motionState, /* per motion: offset xyz, velocity xyz */
#endif
                           GRID_PARAMS, const REAL dt, const REAL gx, const REAL gy, const REAL gz,
                           const REAL viscosity, /* nu 2D / (n0 lambda) at the Laplacian radius */
                           const REAL reLaplacian,
                           __global REAL* xNext, __global REAL* yNext, __global REAL* zNext,
                           __global REAL* uNext, __global REAL* vNext, __global REAL* wNext)
{
    const int i = get_global_id(0);
    if (i >= count) return;
    REAL xi = x[i], yi = y[i], zi = z[i], ui = u[i], vi = v[i], wi = w[i];
    if (type[i] == MPS_FLUID) {
        acc_t lap[3] = {0, 0, 0};
#ifdef HAS_VISCOSITY
        const REAL re2 = reLaplacian * reLaplacian;
        FOR_EACH_NEIGHBOUR(xi, yi, zi, j)
            if (j == i) continue;
            const REAL dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
            const REAL r2 = dx * dx + dy * dy + dz * dz;
            if (r2 >= re2) continue;
            const REAL wgt = WEIGHT(sqrt(r2), reLaplacian);
            lap[0] += (u[j] - ui) * wgt;
            lap[1] += (v[j] - vi) * wgt;
            lap[2] += (w[j] - wi) * wgt;
        END_EACH_NEIGHBOUR
#endif
        ui += dt * ((REAL)(viscosity * lap[0]) + gx);
        vi += dt * ((REAL)(viscosity * lap[1]) + gy);
        wi += dt * ((REAL)(viscosity * lap[2]) + gz);
        xi += dt * ui;
        yi += dt * vi;
        zi += dt * wi;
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
    xNext[i] = xi; yNext[i] = yi; zNext[i] = zi;
    uNext[i] = ui; vNext[i] = vi; wNext[i] = wi;
}

#ifdef HAS_COLLISION
/* Collision (Collision.cpp): the velocity change of each fluid particle from
 * the velocities before any collision; applyVelocityChange adds it. */
__kernel void collide(const int count,
                      __global const REAL* x, __global const REAL* y, __global const REAL* z,
                      __global const REAL* u, __global const REAL* v, __global const REAL* w,
                      __global const int* type, GRID_PARAMS,
                      const REAL distance, const REAL massShare,
                      __global REAL* du, __global REAL* dv, __global REAL* dw)
{
    const int i = get_global_id(0);
    if (i >= count) return;
    REAL change[3] = {0, 0, 0};
    if (type[i] == MPS_FLUID) {
        const REAL xi = x[i], yi = y[i], zi = z[i], d2 = distance * distance;
        FOR_EACH_NEIGHBOUR(xi, yi, zi, j)
            if (j == i) continue;
            const REAL e[3] = {x[j] - xi, y[j] - yi, z[j] - zi};
            const REAL r2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
            if (r2 > d2 || r2 <= 0) continue;
            const REAL r = sqrt(r2);
            const REAL approach = ((u[i] - u[j]) * e[0] + (v[i] - v[j]) * e[1] + (w[i] - w[j]) * e[2]) / r;
            if (approach <= 0) continue;
            for (int a = 0; a < 3; ++a) change[a] -= massShare * approach * e[a] / r;
        END_EACH_NEIGHBOUR
    }
    du[i] = change[0];
    dv[i] = change[1];
    dw[i] = change[2];
}

__kernel void applyVelocityChange(const int count, const REAL dt,
                                  __global const REAL* du, __global const REAL* dv, __global const REAL* dw,
                                  __global REAL* x, __global REAL* y, __global REAL* z,
                                  __global REAL* u, __global REAL* v, __global REAL* w)
{
    const int i = get_global_id(0);
    if (i >= count) return;
    u[i] += du[i]; v[i] += dv[i]; w[i] += dw[i];
    x[i] += dt * du[i]; y[i] += dt * dv[i]; z[i] += dt * dw[i];
}
#endif

/* Number density n* and the surface flag (SurfaceDetection.cpp). */
__kernel void numberDensity(const int count, __global const REAL* x, __global const REAL* y,
                            __global const REAL* z, __global const int* type, GRID_PARAMS,
                            const REAL re, const REAL n0, const REAL beta, const REAL sparse,
                            const REAL alphaF0, /* alpha |F|0 */
                            __global REAL* nStar, __global int* surface)
{
    const int i = get_global_id(0);
    if (i >= count) return;
    const REAL xi = x[i], yi = y[i], zi = z[i], re2 = re * re;
    acc_t n = 0, F[3] = {0, 0, 0};
    FOR_EACH_NEIGHBOUR(xi, yi, zi, j)
        if (j == i) continue;
        const REAL d[3] = {xi - x[j], yi - y[j], zi - z[j]};
        const REAL r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (r2 >= re2) continue;
        const REAL r = sqrt(r2), wgt = WEIGHT(r, re);
        n += wgt;
        if (r > 0)
            for (int a = 0; a < 3; ++a) F[a] += d[a] / r * wgt;
    END_EACH_NEIGHBOUR
    nStar[i] = (REAL)n;
    bool onSurface = n < beta * n0;
#ifdef SURFACE_ASYMMETRY
    if (onSurface && n >= sparse * n0)
        onSurface = DIM / n0 * sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]) > alphaF0;
#endif
    surface[i] = type[i] != MPS_DUMMY && onSurface ? 1 : 0;
}

/* Source of the pressure equation (PressureSource.cpp). */
__kernel void pressureSource(const int count, __global const REAL* x, __global const REAL* y,
                             __global const REAL* z, __global const REAL* u, __global const REAL* v,
                             __global const REAL* w, __global const int* type, GRID_PARAMS,
                             __global const REAL* nStar, const REAL n0, const REAL densityFactor, /* -rho/dt^2 */
                             const REAL divergenceFactor, /* (1 - gamma) rho/dt D/n0 at the gradient radius */
                             const REAL gamma, const REAL reGradient, __global REAL* source)
{
    const int i = get_global_id(0);
    if (i >= count) return;
    const REAL compression = densityFactor * (nStar[i] - n0) / n0;
#ifdef SOURCE_MIXED
    if (type[i] == MPS_DUMMY) {
        source[i] = compression;
        return;
    }
    const REAL xi = x[i], yi = y[i], zi = z[i], re2 = reGradient * reGradient;
    acc_t sum = 0;
    FOR_EACH_NEIGHBOUR(xi, yi, zi, j)
        if (j == i) continue;
        const REAL dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
        const REAL r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= re2 || r2 <= 0) continue;
        sum += ((u[j] - u[i]) * dx + (v[j] - v[i]) * dy + (w[j] - w[i]) * dz) / r2 * WEIGHT(sqrt(r2), reGradient);
    END_EACH_NEIGHBOUR
    source[i] = (REAL)(divergenceFactor * sum) + gamma * compression;
#else
    source[i] = compression;
#endif
}

__kernel void clampNegative(const int count, __global REAL* p)
{
    const int i = get_global_id(0);
    if (i < count && p[i] < 0) p[i] = 0;
}

/* Pressure-gradient correction (PressureGradient.cpp): writes the corrected
 * positions and velocities to the *Next arrays. */
__kernel void correctByPressure(const int count,
                                __global const REAL* x, __global const REAL* y, __global const REAL* z,
                                __global const REAL* u, __global const REAL* v, __global const REAL* w,
                                __global const REAL* p, __global const int* type, GRID_PARAMS,
                                const REAL reGradient, const REAL gradientFactor, /* -dt/rho D/n0 */
                                const REAL dt,
                                __global REAL* xNext, __global REAL* yNext, __global REAL* zNext,
                                __global REAL* uNext, __global REAL* vNext, __global REAL* wNext)
{
    const int i = get_global_id(0);
    if (i >= count) return;
    REAL xi = x[i], yi = y[i], zi = z[i], ui = u[i], vi = v[i], wi = w[i];
    if (type[i] == MPS_FLUID) {
        const REAL re2 = reGradient * reGradient;
#ifdef GRADIENT_SYMMETRIC
        const REAL reference = -p[i];
#else
        REAL reference = p[i];
        FOR_EACH_NEIGHBOUR(xi, yi, zi, j)
            if (j == i || type[j] == MPS_DUMMY) continue;
            const REAL dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
            if (dx * dx + dy * dy + dz * dz < re2) reference = min(reference, p[j]);
        END_EACH_NEIGHBOUR
#endif
        acc_t sum[3] = {0, 0, 0};
        FOR_EACH_NEIGHBOUR(xi, yi, zi, j)
            if (j == i || type[j] == MPS_DUMMY) continue;
            const REAL d[3] = {x[j] - xi, y[j] - yi, z[j] - zi};
            const REAL r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
            if (r2 >= re2 || r2 <= 0) continue;
            const REAL f = (p[j] - reference) / r2 * WEIGHT(sqrt(r2), reGradient);
            for (int a = 0; a < 3; ++a) sum[a] += f * d[a];
        END_EACH_NEIGHBOUR
        const REAL du = (REAL)(gradientFactor * sum[0]), dv = (REAL)(gradientFactor * sum[1]),
                   dw = (REAL)(gradientFactor * sum[2]);
        ui += du; vi += dv; wi += dw;
        xi += dt * du; yi += dt * dv; zi += dt * dw;
    }
    xNext[i] = xi; yNext[i] = yi; zNext[i] = zi;
    uNext[i] = ui; vNext[i] = vi; wNext[i] = wi;
}
