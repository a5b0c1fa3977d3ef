/* Neighbour search, step 1 of 2: sort the particles by cell.
 * cellKeys (count per cell) -> exclusive scan (cell starts, on the host side;
 * it zeroes the counts for the next sort) -> scatterToCells (atomics: any
 * order) -> sortWithinCells (by index, so the order is deterministic and the
 * same after a restart; it zeroes the cells' fill counters for the next sort;
 * on GPUs rankWithinCells, the same order made another way)
 * -> gatherParticles (reorder the particle arrays into the sorted order). The
 * domain's cells outnumber the particles several times, so clearing them in
 * passes that read them anyway saves two fills of the whole grid a sort. */

__kernel void cellKeys(const int count, __global const REAL* x, __global const REAL* y,
                       __global const REAL* z, const REAL gridX, const REAL gridY, const REAL gridZ,
                       const REAL cellSize, const int nx, const int ny, const int nz, __global int* key,
                       __global int* cellCount) {
    const int i = get_global_id(0);
    if (i >= count) return;
    const int k = cellKey(x[i], y[i], z[i], gridX, gridY, gridZ, cellSize, nx, ny, nz);
    key[i] = k;
    atomic_inc(&cellCount[k]);
}

__kernel void scatterToCells(const int count, __global const int* key, __global const int* cellStart,
                             __global int* cellFill, __global int* order) {
    const int i = get_global_id(0);
    if (i >= count) return;
    const int k = key[i];
    order[cellStart[k] + atomic_inc(&cellFill[k])] = i;
}

__kernel void sortWithinCells(const int cells, __global const int* cellStart, __global const int* id,
                              __global int* order, __global int* cellFill) {
    const int c = get_global_id(0);
    if (c >= cells) return;
    cellFill[c] = 0; /* scatterToCells is done with it */
    const int begin = cellStart[c], end = cellStart[c + 1];
    for (int a = begin + 1; a < end; ++a) { /* insertion sort: cells hold tens of particles */
        const int moving = order[a];
        const int movingId = id[moving];
        int b = a - 1;
        while (b >= begin && id[order[b]] > movingId) {
            order[b + 1] = order[b];
            --b;
        }
        order[b + 1] = moving;
    }
}

/* sortWithinCells's order on GPUs, where a work-item a cell sorting tens of
 * particles one after the other leaves most of the card idle: a work-item a
 * place of the scattered order counts the particles of its cell with a
 * smaller index (indices are unique), which is its place in the sorted
 * order. The cell's work-items read the same few indices, from the cache.
 * Writes `sorted`; zeroes the fill counters of the cells it sees (the empty
 * ones are zero already). Keys at or past `cells` (the multigrid's bin of the
 * rows off the equation, which nothing reads in order) keep the scattered
 * order, as sortWithinCells leaves them. With `byCoordinate` the order is by
 * `coordinate` first, then index (COLUMN_ORDER, grid.cl), a value that is not
 * finite taken as the largest, so that the ranks stay a permutation. */
MPS_INLINE REAL orderedAt(const REAL c) { return isfinite(c) ? c : (REAL)INFINITY; }

__kernel void rankWithinCells(const int count, const int cells, __global const int* key,
                              __global const int* cellStart, __global const int* id,
                              __global const REAL* coordinate, const int byCoordinate, __global const int* order,
                              __global int* sorted, __global int* cellFill) {
    const int a = get_global_id(0);
    if (a >= count) return;
    const int particle = order[a], c = key[particle];
    if (c >= cells) {
        sorted[a] = particle;
        return;
    }
    const int begin = cellStart[c], end = cellStart[c + 1], mine = id[particle];
    int rank = 0;
    if (byCoordinate) {
        const REAL at = orderedAt(coordinate[particle]);
        for (int b = begin; b < end; ++b) {
            const int other = order[b];
            const REAL otherAt = orderedAt(coordinate[other]);
            rank += otherAt < at || (otherAt == at && id[other] < mine);
        }
    } else {
        for (int b = begin; b < end; ++b) rank += id[order[b]] < mine;
    }
    sorted[begin + rank] = particle;
    if (a == begin) cellFill[c] = 0; /* scatterToCells is done with it */
}

/* Every array that a step carries across a sort, reordered in one launch:
 * position, velocity, pressure, type and index, and with wall motion the
 * home positions and motion indices. Not n* and the surface flags: each step
 * makes them after its last sort (numberDensity) and nothing reads them
 * before. */
__kernel void gatherParticles(const int count, __global const int* order, __global const REAL* x,
                              __global const REAL* y, __global const REAL* z, __global const REAL* u,
                              __global const REAL* v, __global const REAL* w, __global const REAL* p,
                              __global const int* type, __global const int* index,
#ifdef HAS_MOTION
                              __global const REAL* homeX, __global const REAL* homeY,
                              __global const REAL* homeZ, __global const int* motion,
#endif
                              __global REAL* xTo, __global REAL* yTo, __global REAL* zTo, __global REAL* uTo,
                              __global REAL* vTo, __global REAL* wTo, __global REAL* pTo, __global int* typeTo,
                              __global int* indexTo
#ifdef HAS_MOTION
                              ,
                              __global REAL* homeXTo, __global REAL* homeYTo, __global REAL* homeZTo,
                              __global int* motionTo
#endif
) {
    const int i = get_global_id(0);
    if (i >= count) return;
    const int from = order[i];
    xTo[i] = x[from];
    yTo[i] = y[from];
    zTo[i] = z[from];
    uTo[i] = u[from];
    vTo[i] = v[from];
    wTo[i] = w[from];
    pTo[i] = p[from];
    typeTo[i] = type[from];
    indexTo[i] = index[from];
#ifdef HAS_MOTION
    homeXTo[i] = homeX[from];
    homeYTo[i] = homeY[from];
    homeZTo[i] = homeZ[from];
    motionTo[i] = motion[from];
#endif
}

/* One array reordered (the neighbour test's entry). */
__kernel void gatherReal(const int count, __global const int* order, __global const REAL* from,
                         __global REAL* to) {
    const int i = get_global_id(0);
    if (i < count) to[i] = from[order[i]];
}

__kernel void gatherInt(const int count, __global const int* order, __global const int* from,
                        __global int* to) {
    const int i = get_global_id(0);
    if (i < count) to[i] = from[order[i]];
}

/* For tests: the ids of up to `capacity` particles within `radius` of each
 * particle (itself excluded), and how many there are. */
__kernel void listNeighbours(const int count, __global const REAL* x, __global const REAL* y,
                             __global const REAL* z, __global const int* id, GRID_PARAMS, const REAL radius,
                             const int capacity, __global int* found, __global int* neighbourIds) {
    const int i = get_global_id(0);
    if (i >= count) return;
    const REAL xi = x[i], yi = y[i], zi = z[i];
    int k = 0;
    FOR_EACH_NEIGHBOUR(xi, yi, zi, radius, j)
        if (j == i) continue;
        const REAL dx = x[j] - xi, dy = y[j] - yi, dz = Z_OFFSET(z, j, zi);
        if (dx * dx + dy * dy + dz * dz <= radius * radius) {
            if (k < capacity) neighbourIds[id[i] * capacity + k] = id[j];
            ++k;
        }
    END_EACH_NEIGHBOUR
    found[id[i]] = k;
}
