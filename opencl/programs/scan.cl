/* Exclusive prefix sum of ints, one work-group per block of WORK_GROUP
 * elements; the host scans the block sums the same way and adds them back.
 * With `clear` the input is zeroed as it is read, so a count scanned every
 * step needs no fill of its own before the next (DeviceCellList).
 * CPU devices (PARTIAL_PER_ITEM) use scanSerially instead: there each
 * barrier of the tree is another pass over the work-group, and one loop
 * over the whole array is cheaper than the levels' launches. */

#ifdef PARTIAL_PER_ITEM
__kernel void scanSerially(const int n, __global int* in, const int clear, __global int* out) {
    if (get_global_id(0) != 0) return;
    int sum = 0;
    for (int i = 0; i < n; ++i) {
        const int value = in[i];
        if (clear) in[i] = 0;
        out[i] = sum;
        sum += value;
    }
}
#endif

__kernel __attribute__((reqd_work_group_size(WORK_GROUP, 1, 1))) void scanBlocks(const int n,
                                                                                 __global int* in,
                                                                                 const int clear,
                                                                                 __global int* out,
                                                                                 __global int* blockSums) {
    __local int partial[WORK_GROUP];
    const int i = get_global_id(0), lid = get_local_id(0);
    const int value = i < n ? in[i] : 0;
    if (clear && i < n) in[i] = 0;
    partial[lid] = value;
    barrier(CLK_LOCAL_MEM_FENCE);
    for (int offset = 1; offset < WORK_GROUP; offset <<= 1) { /* Hillis-Steele, inclusive */
        const int add = lid >= offset ? partial[lid - offset] : 0;
        barrier(CLK_LOCAL_MEM_FENCE);
        partial[lid] += add;
        barrier(CLK_LOCAL_MEM_FENCE);
    }
    if (i < n) out[i] = partial[lid] - value;
    if (lid == WORK_GROUP - 1) blockSums[get_group_id(0)] = partial[lid];
}

__kernel void addBlockSums(const int n, __global int* out, __global const int* scannedBlockSums) {
    const int i = get_global_id(0);
    if (i < n) out[i] += scannedBlockSums[get_group_id(0)];
}
