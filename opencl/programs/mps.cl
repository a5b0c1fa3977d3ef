/* The MPS models on the sorted particle arrays, one work-item per particle:
 * each program walks the neighbours and calls the formulas of
 * libmps/formulas, as the cpu reference's loops do. Structure comes from
 * defines: the features HAS_VISCOSITY, HAS_MOTION, HAS_COLLISION, HAS_SHIFTING, and per
 * model family the id of its choice (KERNEL, SURFACE_DETECTION,
 * PRESSURE_SOURCE, PRESSURE_GRADIENT: a constant the compiler folds, so a
 * case runs only the code of its choices); numbers are arguments. */

/* The explicit step (formulas/Viscosity.h, Kinematics.h): fluid
 * u* = u + dt (nu lap u + g), r* = r + dt u*; walls and dummies to their
 * prescribed motion. Reads the start-of-step arrays, writes the *Next ones. */
__kernel void explicitStep(const int count, __global const REAL* x, __global const REAL* y,
                           __global const REAL* z, __global const REAL* u, __global const REAL* v,
                           __global const REAL* w, __global const int* type,
#ifdef HAS_MOTION
                           __global const int* motion, __global const REAL* homeX, __global const REAL* homeY,
                           __global const REAL* homeZ,
                           __global const REAL* motionState, /* per motion: offset xyz, velocity xyz */
#endif
                           GRID_PARAMS, const REAL dt, const REAL gx, const REAL gy, const REAL gz,
                           const REAL viscosity, /* mps_viscosity_coefficient */
                           const REAL reLaplacian, __global REAL* xNext, __global REAL* yNext,
                           __global REAL* zNext, __global REAL* uNext, __global REAL* vNext,
                           __global REAL* wNext) {
    const int i = get_global_id(0);
    if (i >= count) return;
    REAL xi = x[i], yi = y[i], zi = z[i], ui = u[i], vi = v[i], wi = w[i];
    if (type[i] == MPS_FLUID) {
        mps_acc lap[3] = {0, 0, 0};
#ifdef HAS_VISCOSITY
        const REAL re2 = reLaplacian * reLaplacian;
        FOR_EACH_NEIGHBOUR(xi, yi, zi, reLaplacian, j)
            /* All that the pair takes, read before any test (pressureSource says why; 0.99 -> 0.86 ms). */
            const REAL dx = x[j] - xi, dy = y[j] - yi, dz = Z_OFFSET(z, j, zi);
            const REAL du = u[j] - ui, dv = v[j] - vi, dw = w[j] - wi;
            if (j == i) continue;
            const REAL r2 = dx * dx + dy * dy + dz * dz;
            if (r2 >= re2) continue;
            mps_viscosity_add(lap, KERNEL, reLaplacian, r2, du, dv, dw);
        END_EACH_NEIGHBOUR
#endif
        mps_predict(&xi, &ui, dt, mps_viscous_acceleration(viscosity, lap[0]), gx);
        mps_predict(&yi, &vi, dt, mps_viscous_acceleration(viscosity, lap[1]), gy);
        mps_predict(&zi, &wi, dt, mps_viscous_acceleration(viscosity, lap[2]), gz);
    }
#ifdef HAS_MOTION
    else if (motion[i] >= 0) {
        __global const REAL* m = motionState + 6 * motion[i];
        mps_follow_motion(&xi, &ui, homeX[i], m[0], m[3]);
        mps_follow_motion(&yi, &vi, homeY[i], m[1], m[4]);
        mps_follow_motion(&zi, &wi, homeZ[i], m[2], m[5]);
    }
#endif
    xNext[i] = xi;
    yNext[i] = yi;
    zNext[i] = zi;
    uNext[i] = ui;
    vNext[i] = vi;
    wNext[i] = wi;
}

#ifdef HAS_COLLISION
/* Collision (formulas/Collision.h): the velocity change of each fluid
 * particle from the velocities before any collision; applyVelocityChange
 * adds it. */
__kernel void collide(const int count, __global const REAL* x, __global const REAL* y, __global const REAL* z,
                      __global const REAL* u, __global const REAL* v, __global const REAL* w,
                      __global const int* type, GRID_PARAMS, const REAL distance,
                      const REAL massShare, /* mps_collision_mass_share */ const REAL dt,
                      const REAL walkRadius, /* the distance and how far the particles moved since the sort */
                      __global REAL* du, __global REAL* dv, __global REAL* dw) {
    const int i = get_global_id(0);
    if (i >= count) return;
    REAL change[3] = {0, 0, 0};
    if (type[i] == MPS_FLUID) {
        const REAL xi = x[i], yi = y[i], zi = z[i], d2 = distance * distance;
        FOR_EACH_NEIGHBOUR_WITHIN(xi, yi, zi, walkRadius, j) /* the few cells a collision needs */
            if (j == i) continue;
            const REAL ex = x[j] - xi, ey = y[j] - yi, ez = Z_OFFSET(z, j, zi);
            const REAL r2 = ex * ex + ey * ey + ez * ez;
            if (r2 > d2) continue;
            mps_collision_pair(COLLISION, change, massShare, distance, dt, r2, ex, ey, ez, u[i] - u[j], v[i] - v[j],
                               w[i] - w[j]);
        END_EACH_NEIGHBOUR
    }
    du[i] = change[0];
    dv[i] = change[1];
    dw[i] = change[2];
}

__kernel void applyVelocityChange(const int count, const REAL dt, __global const REAL* du,
                                  __global const REAL* dv, __global const REAL* dw, __global REAL* x,
                                  __global REAL* y, __global REAL* z, __global REAL* u, __global REAL* v,
                                  __global REAL* w) {
    const int i = get_global_id(0);
    if (i >= count) return;
    REAL xi = x[i], yi = y[i], zi = z[i], ui = u[i], vi = v[i], wi = w[i];
    mps_change_velocity(&xi, &ui, dt, du[i]);
    mps_change_velocity(&yi, &vi, dt, dv[i]);
    mps_change_velocity(&zi, &wi, dt, dw[i]);
    x[i] = xi;
    y[i] = yi;
    z[i] = zi;
    u[i] = ui;
    v[i] = vi;
    w[i] = wi;
}
#endif

#ifdef HAS_SHIFTING
/* Particle shifting (formulas/Shifting.h): the shifted positions and moved
 * velocities of the fluid to the *Next arrays, from the arrangement before
 * any shift. */
__kernel void shiftParticles(const int count, __global const REAL* x, __global const REAL* y,
                             __global const REAL* z, __global const REAL* u, __global const REAL* v,
                             __global const REAL* w, __global const int* type, GRID_PARAMS, const REAL re,
                             const REAL n0, const REAL scale, /* mps_gradient_scale at re */
                             const REAL beta, const REAL strength, const REAL largest, __global REAL* xNext,
                             __global REAL* yNext, __global REAL* zNext, __global REAL* uNext,
                             __global REAL* vNext, __global REAL* wNext) {
    const int i = get_global_id(0);
    if (i >= count) return;
    REAL xi = x[i], yi = y[i], zi = z[i], ui = u[i], vi = v[i], wi = w[i];
    if (type[i] == MPS_FLUID) {
        const REAL re2 = re * re;
        mps_shift_sum sum = {0, {0, 0, 0}, {0, 0, 0}, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}};
        FOR_EACH_NEIGHBOUR(xi, yi, zi, re, j)
            if (j == i) continue;
            const REAL dx = x[j] - xi, dy = y[j] - yi, dz = Z_OFFSET(z, j, zi);
            const REAL r2 = dx * dx + dy * dy + dz * dz;
            if (r2 >= re2) continue;
            mps_shift_add(&sum, KERNEL, re, r2, dx, dy, dz, u[j] - ui, v[j] - vi, w[j] - wi);
        END_EACH_NEIGHBOUR
        REAL dr[3], du[3];
        mps_shift(&sum, n0, scale, beta, strength, largest, dr, du);
        xi += dr[0];
        yi += dr[1];
        zi += dr[2];
        ui += du[0];
        vi += du[1];
        wi += du[2];
    }
    xNext[i] = xi;
    yNext[i] = yi;
    zNext[i] = zi;
    uNext[i] = ui;
    vNext[i] = vi;
    wNext[i] = wi;
}
#endif

/* Number density n* and the surface flag (formulas/SurfaceDetection.h), and whether
 * no other particle lies within the largest radius (spray in free flight, which
 * checkStep leaves out of the coupled fluid's speed). */
__kernel void numberDensity(const int count, __global const REAL* x, __global const REAL* y,
                            __global const REAL* z, __global const int* type, GRID_PARAMS, const REAL re,
                            const REAL n0, const REAL beta,
                            const REAL asymmetryThreshold, /* mps_asymmetry_threshold */
                            const REAL largestRadius, const int listNear, /* 0: the lists do not fit */
                            __global REAL* nStar, __global int* surface, __global int* isolated) {
    const int i = get_global_id(0);
    if (i >= count) return;
    const REAL xi = x[i], yi = y[i], zi = z[i], re2 = re * re, near2 = largestRadius * largestRadius;
    mps_density_sum sum = {0, {0, 0, 0}};
    int nearby = 0; /* the list of the particles near i (grid.cl), i itself included */
    int alone = 1;
    /* The walk's radius: the number density's where the radius cuts the walk (in the column's order a walk takes
     * only its radius's part of a column: the seed tank's 2.1 l0 in cells of 3.5 l0, 0.6 of it) and the walk lists
     * no near particles; else the largest, which costs nothing more. A particle with no other within the number
     * density's radius is walked again over the largest, for `alone`. */
    const REAL walkRadius = RADIUS_CUTS_WALKS && !(NEAR_CAPACITY > 0 && listNear) ? re : largestRadius;
    FOR_EACH_NEIGHBOUR(xi, yi, zi, walkRadius, j)
        const REAL dx = xi - x[j], dy = yi - y[j], dz = -Z_OFFSET(z, j, zi);
        const REAL r2 = dx * dx + dy * dy + dz * dz;
        if (j != i && r2 < near2) alone = 0;
#if NEAR_CAPACITY > 0
        if (r2 < near2 && listNear) {
            if (nearby < NEAR_CAPACITY) nearList[NEAR_AT(i, nearby)] = j;
            ++nearby;
        }
#endif
        if (j == i || r2 >= re2) continue;
        mps_density_add(&sum, KERNEL, re, r2, dx, dy, dz);
    END_EACH_NEIGHBOUR
    if (alone && walkRadius < largestRadius) {
        FOR_EACH_NEIGHBOUR(xi, yi, zi, largestRadius, j)
            const REAL dx = xi - x[j], dy = yi - y[j], dz = -Z_OFFSET(z, j, zi);
            if (j != i && dx * dx + dy * dy + dz * dz < near2) alone = 0;
        END_EACH_NEIGHBOUR
    }
#if NEAR_CAPACITY > 0
    nearCount[i] = listNear ? nearby : NEAR_CAPACITY + 1; /* more than a list holds: walk the cells */
#endif
    nStar[i] = (REAL)sum.n;
    surface[i] = mps_on_surface(SURFACE_DETECTION, type[i], sum, DIM, n0, beta, asymmetryThreshold) ? 1 : 0;
    isolated[i] = alone;
}

/* Source of the pressure equation (formulas/PressureSource.h), and in the same
 * walk over the neighbours the entries of each CSR row (ppe.cl's fillRows
 * writes them): the diagonal and the neighbours with pressure, off the
 * surface, within the Laplacian radius. One walk for both saves a neighbour
 * pass of the assembly. */
__kernel void pressureSource(const int count, __global const REAL* x, __global const REAL* y,
                             __global const REAL* z, __global const REAL* u, __global const REAL* v,
                             __global const REAL* w, __global const int* type, __global const int* surface,
                             GRID_PARAMS, __global const REAL* nStar, const REAL n0,
                             const REAL densityFactor,    /* mps_density_source_factor */
                             const REAL divergenceFactor, /* mps_divergence_source_factor */
                             const REAL gamma, const REAL reGradient,
                             const REAL gradientScale, /* mps_gradient_scale */
                             const REAL rateFactor,    /* mps_rate_source_factor */
                             const REAL rateNorm, const REAL reNumberDensity, const REAL reLaplacian,
                             __global REAL* source, __global int* rowCount) {
    const int i = get_global_id(0);
    if (i >= count) return;
    /* One velocity sum: the divergence (mixed) or Dn/Dt (higherOrder, errorCompensating), at its radius. */
    const bool divergence = mps_source_needs_divergence(PRESSURE_SOURCE, type[i]);
    const bool rate = mps_source_needs_rate(PRESSURE_SOURCE, type[i]);
    const bool inEquation = mps_in_equation(type[i], surface[i]);
    mps_acc sum = 0;
    int entries = 1; /* the diagonal */
    if (divergence || rate || inEquation) {
        const REAL xi = x[i], yi = y[i], zi = z[i], ui = u[i], vi = v[i], wi = w[i];
        const REAL re = rate ? reNumberDensity : reGradient;
        const REAL re2 = (divergence || rate) ? re * re : 0;
        const REAL rowRe2 = inEquation ? reLaplacian * reLaplacian : 0;
        FOR_EACH_NEAR(i, xi, yi, zi, max(re, reLaplacian), j)
            /* All that the pair takes, read before any test: one trip to memory a candidate instead of up to
             * three one after the other, where the warp waits for the slowest of its work-items (on an H200
             * 1.42 -> 1.38 ms a step for the seed tank; the same in correctByPressure made it slower). */
            const int typeJ = type[j], surfaceJ = surface[j];
            const REAL dx = x[j] - xi, dy = y[j] - yi, dz = Z_OFFSET(z, j, zi);
            const REAL du = u[j] - ui, dv = v[j] - vi, dw = w[j] - wi;
            if (j == i) continue;
            const REAL r2 = dx * dx + dy * dy + dz * dz;
            if (r2 < rowRe2 && mps_has_pressure(typeJ) && !surfaceJ) ++entries;
            if (r2 >= re2) continue;
            if (rate)
                mps_density_rate_add(&sum, KERNEL, re, r2, dx, dy, dz, du, dv, dw);
            else
                mps_divergence_add(&sum, KERNEL, re, r2, dx, dy, dz, du, dv, dw);
        END_EACH_NEAR
    }
    source[i] = mps_pressure_source(PRESSURE_SOURCE, type[i], nStar[i], n0, densityFactor, divergenceFactor,
                                    gamma, divergence ? mps_velocity_divergence(gradientScale, sum) : 0,
                                    rateFactor, rateNorm, rate ? sum : 0);
    rowCount[i] = entries;
}

__kernel void clampNegative(const int count, __global REAL* p) {
    const int i = get_global_id(0);
    if (i < count && p[i] < 0) p[i] = 0;
}

/* Pressure-gradient correction (formulas/PressureGradient.h): writes the
 * corrected positions and velocities to the *Next arrays. */
__kernel void correctByPressure(const int count, __global const REAL* x, __global const REAL* y,
                                __global const REAL* z, __global const REAL* u, __global const REAL* v,
                                __global const REAL* w, __global const REAL* p, __global const int* type,
                                __global const int* surface, GRID_PARAMS, const REAL reGradient,
                                const REAL gradientScale, /* mps_gradient_scale */
                                const REAL rho, const REAL dt, __global REAL* xNext, __global REAL* yNext,
                                __global REAL* zNext, __global REAL* uNext, __global REAL* vNext,
                                __global REAL* wNext) {
    const int i = get_global_id(0);
    if (i >= count) return;
    REAL xi = x[i], yi = y[i], zi = z[i], ui = u[i], vi = v[i], wi = w[i];
    if (type[i] == MPS_FLUID) {
        const REAL re2 = reGradient * reGradient;
        REAL reference = mps_gradient_reference(PRESSURE_GRADIENT, p[i]);
        mps_gradient_sums sums = {{0, 0, 0}, {0, 0, 0}}; /* one walk: p_min is taken at its end */
        mps_acc correction[6] = {0, 0, 0, 0, 0, 0};
        FOR_EACH_NEAR(i, xi, yi, zi, reGradient, j)
            if (j == i || !mps_gradient_takes(type[j], surface[j])) continue;
            const REAL dx = x[j] - xi, dy = y[j] - yi, dz = Z_OFFSET(z, j, zi);
            const REAL r2 = dx * dx + dy * dy + dz * dz;
            if (r2 >= re2) continue;
            if (mps_gradient_uses_minimum(PRESSURE_GRADIENT)) mps_lower_reference(&reference, p[j]);
            mps_gradient_sums_add(&sums, KERNEL, reGradient, r2, dx, dy, dz, p[j]);
            if (mps_gradient_is_corrected(PRESSURE_GRADIENT))
                mps_correction_add(correction, KERNEL, reGradient, r2, dx, dy, dz);
        END_EACH_NEAR
        mps_acc sum[3];
        mps_gradient_difference(&sums, reference, sum);
        REAL gradient[3];
        mps_pressure_gradient(PRESSURE_GRADIENT, DIM, gradientScale, sum, correction, gradient);
        mps_change_velocity(&xi, &ui, dt, mps_velocity_correction(dt, rho, gradient[0]));
        mps_change_velocity(&yi, &vi, dt, mps_velocity_correction(dt, rho, gradient[1]));
        mps_change_velocity(&zi, &wi, dt, mps_velocity_correction(dt, rho, gradient[2]));
    }
    xNext[i] = xi;
    yNext[i] = yi;
    zNext[i] = zi;
    uNext[i] = ui;
    vNext[i] = vi;
    wNext[i] = wi;
}

#ifdef HAS_WALL_GUARD
/* Fluid particles inside a wall solid back onto a face (formulas/WallGuard.h),
 * in place, on the side of (xFrom, yFrom, zFrom), the positions before the
 * pressure correction: the solids as the host placed them for the step, 11
 * numbers each: kind, thickness, lo (3), hi (3), the wall's velocity (3). */
__kernel void keepOutOfWalls(const int count, __global REAL* x, __global REAL* y, __global REAL* z,
                             __global REAL* u, __global REAL* v, __global REAL* w, __global const int* type,
                             __global const REAL* xFrom, __global const REAL* yFrom, __global const REAL* zFrom,
                             const int solidCount, __global const REAL* solids) {
    const int i = get_global_id(0);
    if (i >= count || type[i] != MPS_FLUID) return;
    REAL r[3] = {x[i], y[i], z[i]}, velocity[3] = {u[i], v[i], w[i]};
    const REAL from[3] = {xFrom[i], yFrom[i], zFrom[i]};
    bool moved = false;
    for (int s = 0; s < solidCount; ++s) {
        __global const REAL* d = solids + 11 * s;
        const REAL lo[3] = {d[2], d[3], d[4]}, hi[3] = {d[5], d[6], d[7]}, wall[3] = {d[8], d[9], d[10]};
        if (mps_keep_out_of_solid(DIM, (int)d[0], d[1], lo, hi, wall, from, r, velocity)) moved = true;
    }
    if (!moved) return;
    x[i] = r[0], y[i] = r[1], z[i] = r[2];
    u[i] = velocity[0], v[i] = velocity[1], w[i] = velocity[2];
}
#endif
