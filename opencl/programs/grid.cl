/* The cell grid every neighbour loop walks: cells of side `cellSize` from
 * (gridX, gridY, gridZ), the low corner of the simulation domain, nx * ny *
 * nz of them (nz = 1 in 2D), with the particles of cell c at
 * [cellStart[c], cellStart[c + 1]) of the sorted arrays, by id within a
 * cell (on GPUs by the column's axis: COLUMN_ORDER below). The cells are
 * the largest radius over CELL_REACH wide (below). The
 * cpu reference's CellList bins otherwise (cells of the largest radius from
 * the particles' lowest corner), so sums over neighbours are added in
 * another order there: the two backends agree to rounding, not to the bit.
 * Build options: -DREAL -DDIM; the formulas (libmps/formulas) come first. */

#define GRID_PARAMS                                                                                        \
    const REAL gridX, const REAL gridY, const REAL gridZ, const REAL cellSize, const int nx, const int ny, \
        const int nz, __global const int *cellStart, __global int *nearCount, __global int *nearList
/* GRID_PARAMS passed on to a function that takes them */
#define GRID_ARGS gridX, gridY, gridZ, cellSize, nx, ny, nz, cellStart, nearCount, nearList

MPS_INLINE int cellCoordinate(const REAL c, const REAL origin, const REAL cellSize, const int n) {
    const REAL f = floor((c - origin) / cellSize);
    if (!(f >= 0)) return 0; /* below the grid, or not finite: the step check reports it */
    return f < n ? (int)f : n - 1;
}

MPS_INLINE int cellKey(const REAL x, const REAL y, const REAL z, const REAL gridX, const REAL gridY,
                   const REAL gridZ, const REAL cellSize, const int nx, const int ny, const int nz) {
    return (cellCoordinate(x, gridX, cellSize, nx) * ny + cellCoordinate(y, gridY, cellSize, ny)) * nz +
           cellCoordinate(z, gridZ, cellSize, nz);
}

/* for every particle j in the cells within CELL_REACH of the cell of
 * (px, py, pz), in ascending cell order, then index, that may lie within
 * `radius` (the walk's, at most the cells' width) of it:
 *   FOR_EACH_NEIGHBOUR(px, py, pz, radius, j) { ... } END_EACH_NEIGHBOUR
 * The walk still tests each j's distance: the radius only lets the column
 * order (below) leave out runs that lie farther.
 * Cells are the neighbour radius over CELL_REACH wide (ProgramOptions.hpp:
 * 2 on CPU devices, 1 on GPUs): with a reach of 2 the cells looked at cover
 * (5/6)^2 of the area of a reach of 1 in 2D, (5/6)^3 of the volume in 3D,
 * so fewer particles are looked at and turned away. The cells of a column
 * (along z in 3D, y in 2D) are consecutive in the key, so each column is
 * one run of particles. */
#ifndef CELL_REACH
#define CELL_REACH 1
#endif
/* The cells along one axis that can hold a particle within `radius` of the
 * coordinate c: from the cell of c - radius to that of c + radius, within
 * the grid (cellCoordinate), and at most CELL_REACH from c's own cell. The
 * radius is taken a thousandth wider, so that rounding in c -+ radius drops
 * no particle that a walk's distance test takes. */
MPS_INLINE void cellsAround(const REAL c, const REAL radius, const REAL origin, const REAL cellSize, const int n,
                            int* from, int* to) {
    const int cell = cellCoordinate(c, origin, cellSize, n);
    const REAL wider = radius * (REAL)1.001;
    *from = max(cellCoordinate(c - wider, origin, cellSize, n), cell - CELL_REACH);
    *to = min(cellCoordinate(c + wider, origin, cellSize, n), cell + CELL_REACH);
}

/* COLUMN_ORDER (GPUs, the default; CLMPS_COLUMN_ORDER=0 leaves it out, ProgramOptions.cpp): each cell's particles lie
 * in the order of the column's axis (z in 3D, y in 2D; rankWithinCells, cells.cl), so that a column's run of
 * cells is in that order end to end and a walk takes only the part of it within its radius (a thousandth
 * wider, as cellsAround takes it) of its particle: two searches of the run for about 2/3 of its candidates at
 * the largest radius, fewer at a smaller one (the seed tank's gradient over 2.1 l0 in cells of 3.5 l0: 0.4).
 * The same particles within the walk's radius, in another order than CPU devices visit them. */
#ifdef COLUMN_ORDER
#if DIM == 3
#define COLUMN_AXIS_ z
#define COLUMN_AT_(px, py, pz) (pz)
#else
#define COLUMN_AXIS_ y
#define COLUMN_AT_(px, py, pz) (py)
#endif
/* The first place of [begin, end) whose c is at least v (or, `past`, more than v); c ascends there. */
MPS_INLINE int firstInRun(__global const REAL* c, int begin, int end, const REAL v, const int past) {
    while (begin < end) {
        const int mid = begin + (end - begin) / 2;
        if (c[mid] < v || (past && c[mid] == v)) begin = mid + 1;
        else end = mid;
    }
    return begin;
}
/* [*begin, *end), a run of a column, cut to the particles within `reach` (a thousandth wider) of `at` along the
 * column. */
MPS_INLINE void trimRun(__global const REAL* c, const REAL at, const REAL reach, int* begin, int* end) {
    const REAL wider = reach * (REAL)1.001;
    *begin = firstInRun(c, *begin, *end, at - wider, 0);
    *end = firstInRun(c, *begin, *end, at + wider, 1);
}
#define COLUMN_RUN_(first, last, begin, end)                     \
    int begin = cellStart[first], end = cellStart[(last) + 1];   \
    trimRun(COLUMN_AXIS_, columnAt_, columnReach_, &begin, &end);
/* A walk's place along the column and how far along it the walk looks: its radius, at most the cells' width. */
#define COLUMN_AT_DECLARED_(px, py, pz, radius) \
    const REAL columnAt_ = COLUMN_AT_(px, py, pz), columnReach_ = min((REAL)(radius), cellSize);
#define RADIUS_CUTS_WALKS 1 /* a walk's radius leaves out the candidates past it along the column */
#else
#define COLUMN_RUN_(first, last, begin, end) const int begin = cellStart[first], end = cellStart[(last) + 1];
#define COLUMN_AT_DECLARED_(px, py, pz, radius)
#define RADIUS_CUTS_WALKS 0 /* a walk takes its cells whole, whatever its radius */
#endif

/* clang-format off: the loop macros are laid out by hand */
/* The columns' loops run over the cells [x0, x1] x [y0, y1] (x [z0, z1] in
 * 3D) of the grid, or once (at 0) where `once`. */
#if DIM == 3
#define COLUMN_START_(ix, iy) (((ix)*ny + (iy)) * nz)
#define FOR_EACH_COLUMN_IN_(x0, x1, y0, y1, z0, z1, once, first, last)                  \
    for (int ix_ = (once) ? 0 : (x0); ix_ <= ((once) ? 0 : (x1)); ++ix_)                  \
        for (int iy_ = (once) ? 0 : (y0); iy_ <= ((once) ? 0 : (y1)); ++iy_) {            \
            const int first = COLUMN_START_(ix_, iy_) + (z0);                             \
            const int last = COLUMN_START_(ix_, iy_) + (z1);
#define END_EACH_COLUMN_ }
#else
#define FOR_EACH_COLUMN_IN_(x0, x1, y0, y1, z0, z1, once, first, last)                  \
    for (int ix_ = (once) ? 0 : (x0); ix_ <= ((once) ? 0 : (x1)); ++ix_) {                \
        const int first = ix_ * ny + (y0);                                                \
        const int last = ix_ * ny + (y1);
#define END_EACH_COLUMN_ }
#endif
/* A walk's cells, declared as the ranges x0_..x1_, y0_..y1_, z0_..z1_ that
 * FOR_EACH_COLUMN_IN_ takes (z [0, 0] in 2D): those within CELL_REACH of the
 * cell of (px, py, pz), within the grid (CELLS_IN_REACH_); or only those that
 * can hold a particle within `radius` of it (CELLS_AROUND_, cellsAround). */
#define CELLS_IN_REACH_(px, py, pz, radius)                                                              \
    COLUMN_AT_DECLARED_(px, py, pz, radius)                                                              \
    const int cx_ = cellCoordinate(px, gridX, cellSize, nx), cy_ = cellCoordinate(py, gridY, cellSize, ny), \
              cz_ = cellCoordinate(pz, gridZ, cellSize, nz);                                              \
    const int x0_ = max(cx_ - CELL_REACH, 0), x1_ = min(cx_ + CELL_REACH, nx - 1),                        \
              y0_ = max(cy_ - CELL_REACH, 0), y1_ = min(cy_ + CELL_REACH, ny - 1),                        \
              z0_ = max(cz_ - CELL_REACH, 0), z1_ = min(cz_ + CELL_REACH, nz - 1);
#define CELLS_AROUND_(px, py, pz, radius)                                       \
    COLUMN_AT_DECLARED_(px, py, pz, cellSize)                                   \
    int x0_, x1_, y0_, y1_, z0_ = 0, z1_ = 0;                                   \
    cellsAround(px, radius, gridX, cellSize, nx, &x0_, &x1_);                   \
    cellsAround(py, radius, gridY, cellSize, ny, &y0_, &y1_);                   \
    if (DIM == 3) cellsAround(pz, radius, gridZ, cellSize, nz, &z0_, &z1_);
/* The same columns one at a time, for a walk that cannot take the loops (fillRows's lanes, ppe.cl): the k-th
 * of the WALK_COLUMNS around cell (cx, cy, cz) with a reach of 1, in FOR_EACH_NEIGHBOUR's order, is the run of
 * particles [*begin, *end), empty outside the grid. */
#define WALK_COLUMNS (DIM == 3 ? 9 : 3)
MPS_INLINE void walkColumn(const int k, const int cx, const int cy, const int cz, const int nx, const int ny,
                           const int nz, __global const int* cellStart, int* begin, int* end) {
#if DIM == 3
    const int ix = cx - 1 + k / 3, iy = cy - 1 + k % 3;
    const int inside = ix >= 0 && ix < nx && iy >= 0 && iy < ny;
    const int first = COLUMN_START_(ix, iy) + max(cz - 1, 0), last = COLUMN_START_(ix, iy) + min(cz + 1, nz - 1);
#else
    const int ix = cx - 1 + k;
    const int inside = ix >= 0 && ix < nx;
    const int first = ix * ny + max(cy - 1, 0), last = ix * ny + min(cy + 1, ny - 1);
#endif
    *begin = inside ? cellStart[first] : 0;
    *end = inside ? cellStart[last + 1] : 0;
}
#ifdef COLUMN_ORDER
/* How far p lies outside cell `cell` along one axis, 0 inside it. The grid's first and last cells reach on without
 * end, since cellCoordinate keeps the particles beyond the grid in them. */
MPS_INLINE REAL gapToCell(const REAL p, const int cell, const int n, const REAL origin, const REAL cellSize) {
    const REAL low = origin + cell * cellSize;
    const REAL below = cell > 0 ? low - p : 0, above = cell < n - 1 ? p - (low + cellSize) : 0;
    return max(max(below, above), (REAL)0);
}
/* walkColumn's k-th run, cut to the particles that can lie within `radius` of (px, py, pz): none where the
 * column's nearest side across its axis is a distance d >= radius away, else those within sqrt(radius^2 - d^2)
 * along its axis (two searches of the run). The radius is taken a thousandth wider, as cellsAround takes it.
 * Every particle within the radius stays, in the run's order. For a walk whose work-items share one row (fillRows's
 * lanes): a work-item a particle would wait on its warp's widest column anyway. */
MPS_INLINE void walkColumnWithin(const int k, const REAL px, const REAL py, const REAL pz, const REAL radius,
                                 const int cx, const int cy, const int cz, const REAL gridX, const REAL gridY,
                                 const REAL cellSize, const int nx, const int ny, const int nz,
                                 __global const int* cellStart, __global const REAL* along, int* begin,
                                 int* end) {
    walkColumn(k, cx, cy, cz, nx, ny, nz, cellStart, begin, end);
#if DIM == 3
    const REAL dx = gapToCell(px, cx - 1 + k / 3, nx, gridX, cellSize);
    const REAL dy = gapToCell(py, cy - 1 + k % 3, ny, gridY, cellSize), at = pz;
#else
    const REAL dx = gapToCell(px, cx - 1 + k, nx, gridX, cellSize), dy = 0, at = py;
#endif
    const REAL wider = radius * (REAL)1.001, left = wider * wider - dx * dx - dy * dy;
    if (!(left > 0)) {
        *end = *begin;
        return;
    }
    const REAL reach = sqrt(left);
    *begin = firstInRun(along, *begin, *end, at - reach, 0);
    *end = firstInRun(along, *begin, *end, at + reach, 1);
}
#endif
/* The particles of the declared cells (CELLS_IN_REACH_, CELLS_AROUND_), a column's cells at a time. */
#define NEIGHBOURS_IN_CELLS_(j)                                        \
    FOR_EACH_COLUMN_IN_(x0_, x1_, y0_, y1_, z0_, z1_, 0, first_, last_) \
    COLUMN_RUN_(first_, last_, begin_, end_)                           \
    for (int j = begin_; j < end_; ++j) {
#define FOR_EACH_NEIGHBOUR(px, py, pz, radius, j) { CELLS_IN_REACH_(px, py, pz, radius) NEIGHBOURS_IN_CELLS_(j)
/* The same over only the cells that can hold a particle within `radius` (at
 * most the largest) of (px, py, pz): along each axis those from the cell of
 * p - radius to that of p + radius (cellsAround). Every particle within the
 * radius is visited in the same order as by FOR_EACH_NEIGHBOUR, so the sums
 * are the same to the bit. Only the collision takes it (its distance is a
 * fraction of a cell, so most particles look at one cell an axis). The
 * walks over the other radii take the whole reach: on a GPU a warp's
 * particles lie in one cell and, walking the same cells, read the same
 * neighbour at once; with ranges of their own they read different ones.
 * numberDensity and correctByPressure over 2.1 l0 in cells of 3.5 l0 took
 * 17 % longer this way on an H200 for 10.6 cells instead of 27 (RESULTS.md). */
#define FOR_EACH_NEIGHBOUR_WITHIN(px, py, pz, radius, j) { CELLS_AROUND_(px, py, pz, radius) NEIGHBOURS_IN_CELLS_(j)
#define END_EACH_NEIGHBOUR \
    }                      \
    END_EACH_COLUMN_       \
    }
/* clang-format on */

/* The particles near each particle (NEAR_CAPACITY > 0: CPU devices, and GPUs where asked, ProgramOptions.cpp):
 * numberDensity lists, for each particle i, those within the largest radius, nearCount[i] of them, the s-th at
 * nearList[NEAR_AT(i, s)], in the order FOR_EACH_NEIGHBOUR finds them. The walks after it at the same positions
 * take them:
 *   FOR_EACH_NEAR(i, px, py, pz, radius, j) { ... } END_EACH_NEAR
 * visits the same j in the same order as FOR_EACH_NEIGHBOUR(px, py, pz, radius, j) does, less those beyond the
 * largest radius (every walk's radius is at most that), so every sum is the same to the bit; it leaves out
 * the cells' ranges and the candidates that lie farther (half of them with CELL_REACH 2 in 2D, nine in ten
 * with CELL_REACH 1 in 3D). A particle with more than NEAR_CAPACITY near (every particle where
 * NEAR_CAPACITY is 0) walks the cells: one loop, whose ranges are the list's or the cells' columns. The lists
 * lie in blocks of NEAR_BLOCK particles, slot by slot (1 on CPU devices, a particle's list in one run; a
 * warp's worth on GPUs, so that neighbouring work-items read neighbouring words). */
#ifndef NEAR_CAPACITY
#define NEAR_CAPACITY 0
#endif
#ifndef NEAR_BLOCK
#define NEAR_BLOCK 1
#endif
/* in long: past 2^31 entries in 3D */
#define NEAR_AT(i, s) ((((long)(i) / NEAR_BLOCK) * NEAR_CAPACITY + (s)) * NEAR_BLOCK + (i) % NEAR_BLOCK)
/* clang-format off */
/* Particle i's list, or the particles of the declared cells where it has none. */
#define NEAR_IN_CELLS_(i, j)                                                                 \
    const int listed_ = NEAR_CAPACITY > 0 && nearCount[i] <= NEAR_CAPACITY;                \
    FOR_EACH_COLUMN_IN_(x0_, x1_, y0_, y1_, z0_, z1_, listed_, first_, last_)               \
    COLUMN_RUN_(first_, last_, runBegin_, runEnd_)                                          \
    const long begin_ = listed_ ? NEAR_AT(i, 0) : runBegin_;                                \
    const long end_ = listed_ ? NEAR_AT(i, nearCount[i]) : runEnd_;                         \
    for (long m_ = begin_; m_ < end_; m_ += listed_ ? NEAR_BLOCK : 1) {                     \
        const int j = listed_ ? nearList[m_] : (int)m_;
#define FOR_EACH_NEAR(i, px, py, pz, radius, j) { CELLS_IN_REACH_(px, py, pz, radius) NEAR_IN_CELLS_(i, j)
#define END_EACH_NEAR \
    }                 \
    END_EACH_COLUMN_  \
    }
/* clang-format on */

/* The offsets along z between particles, in the walks: in 2D the compiler
 * folds them to 0, and z is not read (a third of the loads of a candidate). */
#if DIM == 3
#define Z_OFFSET(z, j, zi) ((z)[j] - (zi))
#else
#define Z_OFFSET(z, j, zi) ((REAL)0)
#endif

