/* The pressure equation in CSR, one row per particle
 * (formulas/PressureEquation.h: the rows and their rules):
 * the rows' entries counted (in mps.cl's pressureSource) [-> surfacePressure]
 * -> exclusive scan (row starts, host side) -> fillRows (which also seeds the
 * reach: the rows that touch a surface particle), then the rows cut off from
 * every surface particle get their diagonal multiplied (spreadReached until
 * nothing changes, doubleUnreached).
 * Columns come out ascending: neighbours are visited in cell order and the
 * arrays are sorted by cell. */

#if SURFACE_PRESSURE == MPS_SURFACE_PRESSURE_EXTRAPOLATED
/* The surface particles' values (formulas/SurfacePressure.h) from the last
 * step's pressure p; 0 off the surface. */
__kernel void surfacePressure(const int count, __global const REAL* x, __global const REAL* y,
                              __global const REAL* z, __global const int* type, __global const int* surface,
                              GRID_PARAMS, const REAL reGradient, const REAL distance, __global const REAL* p,
                              __global REAL* value) {
    const int i = get_global_id(0);
    if (i >= count) return;
    REAL v = 0;
    if (surface[i] && type[i] == MPS_FLUID) {
        const REAL xi = x[i], yi = y[i], zi = z[i], pi = p[i], re2 = reGradient * reGradient;
        mps_surface_sum sum = mps_surface_sum_zero();
        FOR_EACH_NEAR(i, xi, yi, zi, reGradient, j)
            if (j == i || !mps_gradient_takes(type[j], surface[j])) continue;
            const REAL dx = x[j] - xi, dy = y[j] - yi, dz = Z_OFFSET(z, j, zi);
            const REAL r2 = dx * dx + dy * dy + dz * dz;
            if (r2 < re2) mps_surface_pressure_add(&sum, KERNEL, reGradient, r2, dx, dy, dz, pi, p[j]);
        END_EACH_NEAR
        v = mps_surface_pressure(type[i], DIM, distance, sum);
    }
    value[i] = v;
}

/* The solver's guess on the Dirichlet rows: their value, so they start solved
 * (as the cpu reference's guess). */
__kernel void takeDirichletValues(const int count, __global const int* equationRow, __global const REAL* rhs,
                                  __global REAL* p) {
    const int i = get_global_id(0);
    if (i < count && !equationRow[i]) p[i] = rhs[i];
}
#endif

/* A row out of the equation (a surface or dummy particle): p_i = its Dirichlet value, which reaches the
 * surface by itself. */
MPS_INLINE void fillDirichletRow(const int i, __global const int* rowStart, __global int* column,
                                 __global REAL* value, __global int* diagonalAt, __global REAL* rhs,
                                 __global int* equationRow, __global const REAL* surfaceValue,
                                 __global int* reached) {
    const int e = rowStart[i];
    column[e] = i;
    value[e] = 1;
    diagonalAt[i] = e;
#if SURFACE_PRESSURE == MPS_SURFACE_PRESSURE_EXTRAPOLATED
    rhs[i] = surfaceValue[i]; /* 0 but on a surface fluid particle */
#else
    rhs[i] = 0;
#endif
    equationRow[i] = 0;
    reached[i] = 1;
}

/* The end of a row in the equation, its diagonal entry at d: the diagonal, the right side, and the reach's seed.
 * diagonal and offDiagonal are the sums of the row's entries (offDiagonal of those stored, negated), known the
 * surface values' share of the right side. */
MPS_INLINE void closeEquationRow(const int i, const int d, mps_acc diagonal, const mps_acc offDiagonal,
                                 const mps_acc known, __global const REAL* source, __global REAL* value,
                                 __global int* diagonalAt, __global REAL* rhs, __global int* equationRow,
                                 __global int* reached) {
    diagonalAt[i] = d;
    equationRow[i] = 1;
    REAL b = (REAL)(-source[i] + known);
    mps_close_row(&diagonal, &b);
    rhs[i] = b;
    value[d] = (REAL)diagonal;
    /* From the sums before the diagonal is rounded to REAL: they are equal where no surface particle is near,
     * and the rounding would tell about half of such rows from the others in single precision. */
    reached[i] = mps_row_touches_surface(diagonal, offDiagonal) ? 1 : 0;
}

#if ROW_LANES == 1
/* CPU devices: a work-item a row, the walk's candidates in turn. */
__kernel void fillRows(const int count, __global const REAL* x, __global const REAL* y,
                       __global const REAL* z, __global const int* type, __global const int* surface,
                       GRID_PARAMS, const REAL reLaplacian,
                       const REAL coefficient, /* MpsModel::pressureLaplacianCoefficient */
                       __global const REAL* source, __global const int* rowStart, __global int* column,
                       __global REAL* value, __global int* diagonalAt, __global REAL* rhs,
                       __global int* equationRow,
                       __global const REAL* surfaceValue, /* surfacePressure's, read where it extrapolates */
                       __global int* reached) {
    /* reached: 1 where the row touches a surface particle or is not in the equation, the reach's seed */
    const int i = get_global_id(0);
    if (i >= count) return;
    int e = rowStart[i];
    if (!mps_in_equation(type[i], surface[i])) {
        fillDirichletRow(i, rowStart, column, value, diagonalAt, rhs, equationRow, surfaceValue, reached);
        return;
    }
    const REAL xi = x[i], yi = y[i], zi = z[i], re2 = reLaplacian * reLaplacian;
    mps_acc diagonal = 0, known = 0; /* known: sum of c w_ij p_s,j over the surface neighbours */
    mps_acc offDiagonal = 0;         /* -sum of the stored off-diagonal entries, in their order */
    int diagonalEntry = -1;
    FOR_EACH_NEAR(i, xi, yi, zi, reLaplacian, j)
        if (j == i) {
            diagonalEntry = e++;
            continue;
        }
        if (!mps_has_pressure(type[j])) continue;
        const REAL dx = x[j] - xi, dy = y[j] - yi, dz = Z_OFFSET(z, j, zi);
        const REAL r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= re2) continue;
        const REAL a = mps_laplacian_entry(PRESSURE_LAPLACIAN, KERNEL, DIM, reLaplacian, coefficient, r2);
        diagonal += a;
        if (!surface[j]) {
            column[e] = j;
            value[e++] = -a;
            offDiagonal += a;
        }
#if SURFACE_PRESSURE == MPS_SURFACE_PRESSURE_EXTRAPOLATED
        else
            known += a * surfaceValue[j];
#endif
    END_EACH_NEAR
    column[diagonalEntry] = i;
    closeEquationRow(i, diagonalEntry, diagonal, offDiagonal, known, source, value, diagonalAt, rhs, equationRow,
                     reached);
}

#else
#if CELL_REACH != 1
#error "fillRows's lanes walk the columns of CELL_REACH 1"
#endif
#ifndef FILL_GROUP
#define FILL_GROUP WORK_GROUP /* fillRows's work-group (ProgramOptions.cpp, fillGroupFor) */
#endif
#if ROW_LANES > 32 || (ROW_LANES & (ROW_LANES - 1)) || FILL_GROUP % ROW_LANES
#error "fillRows's lanes: a power of two up to 32 (a bit each in a mask), whole rows in a work-group"
#endif
#define ROWS_A_GROUP (FILL_GROUP / ROW_LANES)
/* In the column's order (grid.cl's COLUMN_ORDER) fillRows takes each column's run cut to the Laplacian's radius
 * (walkColumnWithin), unless FILL_ROWS_WHOLE_COLUMNS (a benchmark's switch: the whole runs). */
#if defined(COLUMN_ORDER) && !defined(FILL_ROWS_WHOLE_COLUMNS)
#define FILL_ROWS_RUNS_
#endif

/* GPUs: ROW_LANES work-items a row. They take the walk's candidates ROW_LANES at a time (a chunk), so that
 * the entries a chunk finds are written by neighbouring work-items into neighbouring words; one work-item a
 * row wrote 32 rows at once, each entry its own transaction. The entries land in the walk's order, as on CPU
 * devices: a lane's place in its chunk is the number of lanes before it that take an entry (a bit mask in
 * local memory, three of them in turn so that one barrier a chunk orders them). The sums are added per lane,
 * then over the lanes. Every row of a work-group takes as many chunks as the longest (the barriers); the
 * others' are empty. CELL_REACH is 1 on GPUs (ProgramOptions.cpp). */
__kernel __attribute__((reqd_work_group_size(FILL_GROUP, 1, 1))) void fillRows(
    const int count, __global const REAL* x, __global const REAL* y, __global const REAL* z,
    __global const int* type, __global const int* surface, GRID_PARAMS, const REAL reLaplacian,
    const REAL coefficient, /* MpsModel::pressureLaplacianCoefficient */
    __global const REAL* source, __global const int* rowStart, __global int* column, __global REAL* value,
    __global int* diagonalAt, __global REAL* rhs, __global int* equationRow,
    __global const REAL* surfaceValue, /* surfacePressure's, read where it extrapolates */
    __global int* reached) {
    __local uint taking[ROWS_A_GROUP][3]; /* per row and chunk (mod 3): the lanes that write an entry */
    __local int chunks[ROWS_A_GROUP], diagonalSlot[ROWS_A_GROUP];
#ifdef FILL_ROWS_RUNS_
    /* Each column's run cut to the radius: it begins at runBegin, and its candidates are the row's
     * [runStart[k], runStart[k + 1]) when the runs are laid end to end. */
    __local int runBegin[ROWS_A_GROUP][WALK_COLUMNS], runStart[ROWS_A_GROUP][WALK_COLUMNS + 1];
#endif
    __local mps_acc sum[FILL_GROUP];
    const int lid = get_local_id(0), lane = lid % ROW_LANES, row = lid / ROW_LANES;
    const int i = (int)(get_global_id(0) / ROW_LANES);
    const int inEquation = i < count && mps_in_equation(type[i], surface[i]);
    if (i < count && !inEquation && lane == 0)
        fillDirichletRow(i, rowStart, column, value, diagonalAt, rhs, equationRow, surfaceValue, reached);
    const REAL xi = inEquation ? x[i] : 0, yi = inEquation ? y[i] : 0, zi = inEquation ? z[i] : 0;
    const int cx = cellCoordinate(xi, gridX, cellSize, nx), cy = cellCoordinate(yi, gridY, cellSize, ny),
              cz = cellCoordinate(zi, gridZ, cellSize, nz);
    /* Where numberDensity listed the row's near particles (NEAR_CAPACITY, grid.cl) the walk is the list, one
     * range of its slots, as pressureSource counted the row; else the cells' columns. */
    const int listed = inEquation && NEAR_CAPACITY > 0 && nearCount[i] <= NEAR_CAPACITY;
    const REAL re2 = reLaplacian * reLaplacian;
#ifdef FILL_ROWS_RUNS_
    /* The row's columns found once, by a lane each, and cut to the Laplacian's radius; the lanes then take the
     * runs end to end, ROW_LANES candidates a chunk across the runs' ends, so that no chunk is part empty but the
     * last (each lane searching the runs itself cost more than the candidates it saved). */
    for (int k = lane; k < WALK_COLUMNS; k += ROW_LANES) {
        int begin = 0, end = 0;
        if (listed && k == 0)
            end = nearCount[i];
        else if (inEquation && !listed)
            walkColumnWithin(k, xi, yi, zi, reLaplacian, cx, cy, cz, gridX, gridY, cellSize, nx, ny, nz, cellStart,
                             COLUMN_AXIS_, &begin, &end);
        runBegin[row][k] = begin;
        runStart[row][k + 1] = end - begin; /* the lengths, added up below */
    }
    barrier(CLK_LOCAL_MEM_FENCE);
    if (lane == 0) {
        runStart[row][0] = 0;
        for (int k = 0; k < WALK_COLUMNS; ++k) runStart[row][k + 1] += runStart[row][k];
        chunks[row] = (runStart[row][WALK_COLUMNS] + ROW_LANES - 1) / ROW_LANES;
        taking[row][0] = 0;
    }
#else
    const int columns = listed ? 1 : WALK_COLUMNS;
    if (lane == 0) {
        int q = 0, begin = 0, end = listed ? nearCount[i] : 0;
        for (int k = 0; inEquation && k < columns; ++k) {
            if (!listed) walkColumn(k, cx, cy, cz, nx, ny, nz, cellStart, &begin, &end);
            q += (end - begin + ROW_LANES - 1) / ROW_LANES;
        }
        chunks[row] = q;
        taking[row][0] = 0;
    }
#endif
    barrier(CLK_LOCAL_MEM_FENCE);
    int longest = 0;
    for (int r = 0; r < ROWS_A_GROUP; ++r) longest = max(longest, chunks[r]);

    mps_acc diagonal = 0, offDiagonal = 0, known = 0; /* this lane's; known: sum of c w_ij p_s,j (surface j) */
    int e = inEquation ? rowStart[i] : 0, k = 0;
#ifndef FILL_ROWS_RUNS_
    int m0 = 0, end = 0;
#endif
    for (int q = 0; q < longest; ++q) {
#ifdef FILL_ROWS_RUNS_
        const int at = q * ROW_LANES + lane; /* the lane's place among the row's candidates */
        while (k + 1 < WALK_COLUMNS && runStart[row][k + 1] <= at) ++k;
        const int m = runBegin[row][k] + at - runStart[row][k];
        const int candidate = inEquation && at < runStart[row][WALK_COLUMNS];
#else
        for (; inEquation && m0 >= end && k < columns; ++k) {
            if (listed) {
                m0 = 0;
                end = nearCount[i];
            } else {
                walkColumn(k, cx, cy, cz, nx, ny, nz, cellStart, &m0, &end);
            }
        }
        const int m = m0 + lane;
        m0 += ROW_LANES;
        const int candidate = inEquation && m < end;
#endif
        const int j = candidate && listed ? nearList[NEAR_AT(i, m)] : m;
        int entry = candidate && j == i;
        REAL a = 0;
        if (candidate && j != i && mps_has_pressure(type[j])) {
            const REAL dx = x[j] - xi, dy = y[j] - yi, dz = Z_OFFSET(z, j, zi);
            const REAL r2 = dx * dx + dy * dy + dz * dz;
            if (r2 < re2) {
                a = mps_laplacian_entry(PRESSURE_LAPLACIAN, KERNEL, DIM, reLaplacian, coefficient, r2);
                diagonal += a;
                if (!surface[j]) {
                    offDiagonal += a;
                    entry = 1;
                }
#if SURFACE_PRESSURE == MPS_SURFACE_PRESSURE_EXTRAPOLATED
                else
                    known += a * surfaceValue[j];
#endif
            }
        }
        /* Chunk q - 2 read this word before the last barrier, and chunk q + 1 sets its bits after the next. */
        if (lane == 0) taking[row][(q + 1) % 3] = 0;
        if (entry) atomic_or(&taking[row][q % 3], 1u << lane);
        barrier(CLK_LOCAL_MEM_FENCE);
        const uint mask = taking[row][q % 3];
        if (entry) {
            const int at = e + popcount(mask & ((1u << lane) - 1u));
            column[at] = j;
            if (j == i)
                diagonalSlot[row] = at;
            else
                value[at] = -a;
        }
        e += popcount(mask);
    }
    diagonal = laneSum(diagonal, sum);
    offDiagonal = laneSum(offDiagonal, sum);
#if SURFACE_PRESSURE == MPS_SURFACE_PRESSURE_EXTRAPOLATED
    known = laneSum(known, sum);
#endif
    if (!inEquation || lane != 0) return;
    closeEquationRow(i, diagonalSlot[row], diagonal, offDiagonal, known, source, value, diagonalAt, rhs,
                     equationRow, reached);
}
#endif

/* One sweep of the reach through the matrix graph, over the rows in increasing or (backwards) decreasing
 * order; races only ever write 1. */
__kernel void spreadReached(const int count, __global const int* rowStart, __global const int* column,
                            const int backwards, __global int* reached, __global int* changed) {
    const int i = backwards ? count - 1 - (int)get_global_id(0) : (int)get_global_id(0);
    if (i < 0 || i >= count || reached[i]) return;
    for (int e = rowStart[i]; e < rowStart[i + 1]; ++e)
        if (reached[column[e]]) {
            reached[i] = 1;
            *changed = 1;
            return;
        }
}

__kernel void doubleUnreached(const int count, __global const int* reached, __global const int* diagonalAt,
                              __global REAL* value, __global int* unreachedRows) {
    const int i = get_global_id(0);
    if (i >= count || reached[i]) return;
    value[diagonalAt[i]] *= MPS_UNCONNECTED_DIAGONAL_FACTOR;
    atomic_inc(unreachedRows);
}
