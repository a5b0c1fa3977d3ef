/* The pressure matrix times a vector without the stored matrix (`operator
 * matrixFree;` in mpsSolution, DevicePressureOperator.hpp): each row's
 * off-diagonal entries are computed again from the particles, with fillRows's
 * loop (ppe.cl) and in its order, so the sums are those of the CSR product
 * where it takes a row in one work-item (CPU devices; on GPUs it splits a row
 * over ROW_LANES work-items, which adds in another order);
 * the diagonal is the assembled one (value[diagonalAt[i]]), which carries the
 * reach's and mps_close_row's changes. A row outside the equation is the
 * identity. Positions and the cell list are read instead of the matrix: 16
 * bytes a particle against 8 bytes an entry (about 30 in 2D and 170 in 3D
 * at a Laplacian radius of 3.5 l0). */

MPS_INLINE mps_acc matrixFreeRowTimes(const int i, __global const REAL* x, __global const REAL* y,
                                      __global const REAL* z, __global const int* type,
                                      __global const int* surface, GRID_PARAMS, const REAL reLaplacian,
                                      const REAL coefficient, __global const int* equationRow,
                                      __global const int* diagonalAt, __global const REAL* value,
                                      __global const mps_acc* v) {
    const mps_acc diagonal = value[diagonalAt[i]];
    if (!equationRow[i]) return diagonal * v[i];
    const REAL xi = x[i], yi = y[i], zi = z[i], re2 = reLaplacian * reLaplacian;
    mps_acc sum = 0;
    FOR_EACH_NEAR(i, xi, yi, zi, reLaplacian, j)
        if (j == i) {
            sum += diagonal * v[i];
            continue;
        }
        if (!mps_has_pressure(type[j]) || surface[j]) continue;
        const REAL dx = x[j] - xi, dy = y[j] - yi, dz = Z_OFFSET(z, j, zi);
        const REAL r2 = dx * dx + dy * dy + dz * dz;
        if (r2 >= re2) continue;
        const REAL a = mps_laplacian_entry(PRESSURE_LAPLACIAN, KERNEL, DIM, reLaplacian, coefficient, r2);
        sum += (mps_acc)(-a) * v[j];
    END_EACH_NEAR
    return sum;
}

/* out = A in; partials a.out and out.out (linalg.cl's multiply). */
__kernel __attribute__((reqd_work_group_size(WORK_GROUP, 1, 1))) void multiplyMatrixFree(
    const int count, __global const REAL* x, __global const REAL* y, __global const REAL* z,
    __global const int* type, __global const int* surface, GRID_PARAMS, const REAL reLaplacian,
    const REAL coefficient, __global const int* equationRow, __global const int* diagonalAt,
    __global const REAL* value, __global const mps_acc* in, __global mps_acc* out, __global const mps_acc* a,
    __global mps_acc* partial) {
    __local mps_acc sa[WORK_GROUP], sb[WORK_GROUP];
    const int i = get_global_id(0);
    mps_acc ay = 0, yy = 0;
    if (i < count) {
        const mps_acc yi = matrixFreeRowTimes(i, x, y, z, type, surface, GRID_ARGS, reLaplacian, coefficient,
                                              equationRow, diagonalAt, value, in);
        out[i] = yi;
        ay = a[i] * yi;
        yy = yi * yi;
    }
    groupSums(ay, yy, sa, sb, partial);
}

/* r = b - A x; partials r.r and b.b (linalg.cl's residual). */
__kernel __attribute__((reqd_work_group_size(WORK_GROUP, 1, 1))) void residualMatrixFree(
    const int count, __global const REAL* x, __global const REAL* y, __global const REAL* z,
    __global const int* type, __global const int* surface, GRID_PARAMS, const REAL reLaplacian,
    const REAL coefficient, __global const int* equationRow, __global const int* diagonalAt,
    __global const REAL* value, __global const mps_acc* v, __global const mps_acc* b, __global mps_acc* r,
    __global mps_acc* partial) {
    __local mps_acc sa[WORK_GROUP], sb[WORK_GROUP];
    const int i = get_global_id(0);
    mps_acc rr = 0, bb = 0;
    if (i < count) {
        const mps_acc ri = b[i] - matrixFreeRowTimes(i, x, y, z, type, surface, GRID_ARGS, reLaplacian, coefficient,
                                                     equationRow, diagonalAt, value, v);
        r[i] = ri;
        rr = ri * ri;
        bb = b[i] * b[i];
    }
    groupSums(rr, bb, sa, sb, partial);
}
