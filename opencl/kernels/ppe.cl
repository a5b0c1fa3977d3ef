/* The pressure equation in CSR, one row per particle (PressureEquation.cpp):
 * rowCounts -> exclusive scan (row starts, host side) -> fillRows, then the
 * rows cut off from every surface particle get a doubled diagonal
 * (seedReached, spreadReached until nothing changes, doubleUnreached).
 * Columns come out ascending: neighbours are visited in cell order and the
 * arrays are sorted by cell. */

inline bool inEquation(__global const int* type, __global const int* surface, const int i)
{
    return type[i] != MPS_DUMMY && !surface[i];
}

__kernel void rowCounts(const int count, __global const REAL* x, __global const REAL* y, __global const REAL* z,
                        __global const int* type, __global const int* surface, GRID_PARAMS,
                        const REAL reLaplacian, __global int* rowCount)
{
    const int i = get_global_id(0);
    if (i >= count) return;
    int entries = 1;  /* the diagonal */
    if (inEquation(type, surface, i)) {
        const REAL xi = x[i], yi = y[i], zi = z[i], re2 = reLaplacian * reLaplacian;
        FOR_EACH_NEIGHBOUR(xi, yi, zi, j)
            if (j == i || type[j] == MPS_DUMMY || surface[j]) continue;
            const REAL dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
            if (dx * dx + dy * dy + dz * dz < re2) ++entries;
        END_EACH_NEIGHBOUR
    }
    rowCount[i] = entries;
}

__kernel void fillRows(const int count, __global const REAL* x, __global const REAL* y, __global const REAL* z,
                       __global const int* type, __global const int* surface, GRID_PARAMS,
                       const REAL reLaplacian, const REAL coefficient, /* 2D / (n0 lambda) */
                       __global const REAL* source, __global const int* rowStart,
                       __global int* column, __global REAL* value, __global int* diagonalAt,
                       __global REAL* rhs, __global int* equationRow)
{
    const int i = get_global_id(0);
    if (i >= count) return;
    int e = rowStart[i];
    if (!inEquation(type, surface, i)) {
        column[e] = i;
        value[e] = 1;
        diagonalAt[i] = e;
        rhs[i] = 0;
        equationRow[i] = 0;
        return;
    }
    const REAL xi = x[i], yi = y[i], zi = z[i], re2 = reLaplacian * reLaplacian;
    acc_t diagonal = 0;
    int diagonalEntry = -1;
    FOR_EACH_NEIGHBOUR(xi, yi, zi, j)
        if (j == i) {
            diagonalEntry = e++;
            continue;
        }
        if (type[j] == MPS_DUMMY) continue;
        const REAL dx = x[j] - xi, dy = y[j] - yi, dz = z[j] - zi;
        const REAL r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= re2) continue;
        const REAL a = coefficient * WEIGHT(sqrt(r2), reLaplacian);
        diagonal += a;
        if (!surface[j]) {
            column[e] = j;
            value[e++] = -a;
        }
    END_EACH_NEIGHBOUR
    column[diagonalEntry] = i;
    diagonalAt[i] = diagonalEntry;
    equationRow[i] = 1;
    rhs[i] = -source[i];
    if (diagonal <= 0) {  /* no fluid or wall neighbour at all: p = 0 */
        diagonal = 1;
        rhs[i] = 0;
    }
    value[diagonalEntry] = (REAL)diagonal;
}

/* A row is connected to the surface if it touches a surface particle: its
 * diagonal then exceeds the sum of its off-diagonals. */
__kernel void seedReached(const int count, __global const int* rowStart, __global const REAL* value,
                          __global const int* diagonalAt, __global const int* equationRow, __global int* reached)
{
    const int i = get_global_id(0);
    if (i >= count) return;
    if (!equationRow[i]) {
        reached[i] = 1;
        return;
    }
    acc_t offDiagonal = 0;
    for (int e = rowStart[i]; e < rowStart[i + 1]; ++e)
        if (e != diagonalAt[i]) offDiagonal -= value[e];
    const acc_t diagonal = value[diagonalAt[i]];
    reached[i] = diagonal - offDiagonal > 1e-9 * diagonal ? 1 : 0;
}

/* One sweep of the reach through the matrix graph; races only ever write 1. */
__kernel void spreadReached(const int count, __global const int* rowStart, __global const int* column,
                            __global int* reached, __global int* changed)
{
    const int i = get_global_id(0);
    if (i >= count || reached[i]) return;
    for (int e = rowStart[i]; e < rowStart[i + 1]; ++e)
        if (reached[column[e]]) {
            reached[i] = 1;
            *changed = 1;
            return;
        }
}

__kernel void doubleUnreached(const int count, __global const int* reached, __global const int* diagonalAt,
                              __global REAL* value, __global int* unreachedRows)
{
    const int i = get_global_id(0);
    if (i >= count || reached[i]) return;
    value[diagonalAt[i]] *= 2;
    atomic_inc(unreachedRows);
}
