/* The cell grids of the multigrid preconditioner (mps/Multigrid.hpp on the
 * cpu, the OpenCL backend's DeviceMultigrid on the device). Level 1 aggregates the
 * rows of the pressure equation by the cell of the particle, cells as wide as
 * the largest neighbour radius over the box where the particles start
 * (StepConstants' particlesMin, particlesMax; those outside join the edge cells);
 * each coarser level merges 2 x 2 (x 2) cells. A cell is at
 * (cx ny + cy) nz + cz, as the neighbour grid keys its cells (grid.cl). The
 * Laplacian radius is at most a cell wide, so a row couples only to rows of
 * its own and the adjacent cells: each level's Galerkin operator P^T A P is a
 * stencil of 3^DIM entries per cell, stored densely, the entry of offset
 * (dx, dy, dz) in {-1, 0, 1}^DIM at mps_stencil_entry. */
#ifndef MPS_FORMULAS_MULTIGRID_H
#define MPS_FORMULAS_MULTIGRID_H

#ifndef __OPENCL_VERSION__
#include "formulas/Real.h"
#endif

#ifndef __OPENCL_VERSION__
/* The side of a level-1 cell: the largest radius and a hair, so that a pair within the Laplacian radius lies
 * in the same or adjacent cells even where rounding puts it at the radius across a cell edge (host only). */
MPS_INLINE double mps_multigrid_cell_size(double largestRadius) { return largestRadius * (1 + 1e-4); }
#endif

/* The index of cell (cx, cy, cz) of a level of nx x ny x nz cells, and its inverse. */
MPS_INLINE int mps_cell_at(int cx, int cy, int cz, int ny, int nz) { return (cx * ny + cy) * nz + cz; }

MPS_INLINE void mps_cell_coordinates(int c, int ny, int nz, int* cx, int* cy, int* cz) {
    *cx = c / (ny * nz);
    *cy = (c / nz) % ny;
    *cz = c % nz;
}

/* Entries of a cell's stencil: 9 in 2D, 27 in 3D. */
MPS_INLINE int mps_stencil_size(int dimensions) { return dimensions == 3 ? 27 : 9; }

/* The entry of the neighbour at (dx, dy, dz) from the cell, each in {-1, 0, 1} (dz = 0 in 2D). */
MPS_INLINE int mps_stencil_entry(int dx, int dy, int dz, int dimensions) {
    return dimensions == 3 ? ((dx + 1) * 3 + (dy + 1)) * 3 + (dz + 1) : (dx + 1) * 3 + (dy + 1);
}

/* The offset of stencil entry k, the inverse of mps_stencil_entry. */
MPS_INLINE void mps_stencil_offset(int k, int dimensions, int* dx, int* dy, int* dz) {
    if (dimensions == 3) {
        *dx = k / 9 - 1;
        *dy = (k / 3) % 3 - 1;
        *dz = k % 3 - 1;
    } else {
        *dx = k / 3 - 1;
        *dy = k % 3 - 1;
        *dz = 0;
    }
}

/* The cells of a level from those of the level below: halved, rounded up (nz stays 1 in 2D). */
MPS_INLINE int mps_coarser_cells(int n) { return (n + 1) / 2; }

/* The entry at (dx, dy, dz) of coarse cell c, where fine cell f = c's child (fx, fy, fz) couples to fine
 * cell (fx + ex, ...) with entry offset (ex, ey, ez): the coarse offset is the difference of the halved
 * coordinates. */
MPS_INLINE int mps_coarse_offset(int fine, int fineOffset) { return ((fine + fineOffset) >> 1) - (fine >> 1); }

#endif
