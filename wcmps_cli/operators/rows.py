"""Row loops: the scheduling of parallel ones (rows stored by kind, work that depends on the kind) and copies.

The copies are loops rather than numpy slice assignments (``dst[:n] = src[:n]``): numpy's shape check there
has an error path (message formatting) that cost the compiled step seconds of compile time.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True, inline="always")
def interleaved_row(q, n):
    """Row i of the q-th iteration of a prange over n rows: 0, ceil(n/2), 1, ceil(n/2) + 1, ... (a permutation).

    The parallel loop hands each thread a contiguous block of iterations; the rows are stored by kind (water,
    then sediment, then walls), so in a pass whose cost depends on the kind, a block of rows in order gives one
    thread most of the work.  Interleaving the two halves gives each block rows of every part (the outputs,
    one per row, are the same bit for bit).
    """
    return (q >> 1) + (q & 1) * ((n + 1) >> 1)


@njit(cache=True, inline="always")
def copy_values(src, dst, n):
    """dst[i] = src[i] for i < n (1-D arrays)."""
    for i in range(n):
        dst[i] = src[i]


@njit(cache=True, inline="always")
def add_points(src, dst, n):
    """dst[:n] += src[:n] for (n, 2) arrays."""
    for i in range(n):
        dst[i, 0] += src[i, 0]
        dst[i, 1] += src[i, 1]


@njit(cache=True, inline="always")
def copy_points(src, dst, n):
    """dst[i, 0:2] = src[i, 0:2] for i < n ((n, 2) arrays)."""
    for i in range(n):
        dst[i, 0] = src[i, 0]
        dst[i, 1] = src[i, 1]
