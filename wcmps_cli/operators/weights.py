"""MPS weight functions W(r) (model section 2) and the lattice constants n0 and lambda."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ..codes import Kernel

# LLVM fast-math flags for pair loops: reassociation lets sums vectorise. NaN and inf
# semantics ("nnan", "ninf") are kept so that the guards still see a blow-up.
PAIR_MATH = {"nsz", "arcp", "contract", "afn", "reassoc"}


@njit(cache=True, inline="always", fastmath=PAIR_MATH)
def weight(r, re, kernel):
    """W(r) for 0 < r < re, else 0 [-]. ``kernel`` is a :class:`~wcmps_cli.codes.Kernel`.

    Written without data-dependent branches (max instead of if) so that pair
    loops vectorise; the kernel choice is a run constant that the compiler
    hoists out of the loop.
    """
    if kernel == Kernel.CUBIC:
        q = max(1.0 - r / re, 0.0)
        return q * q * q
    return max(re / r - 1.0, 0.0)


@njit(cache=True, inline="always", fastmath=PAIR_MATH)
def weight_r2(r2, re, kernel):
    """W from the squared distance r2 [m^2] (r2 > 0)."""
    return weight(math.sqrt(r2), re, kernel)


@njit(cache=True, inline="always", fastmath=PAIR_MATH)
def weight_slope_over_r(r2, re, kernel):
    """W'(r)/r from the squared distance r2 = r^2 [m^2] (0 < r; 0 beyond re) [1/m^2].

    The rate of the number density is sum_j W'(r_ij)/r_ij (u_j - u_i) . r_ij: this weight makes a velocity
    divergence whose compression is the one n* sees (:func:`~wcmps_cli.physics.acoustic.velocity_divergence`).
    Branch-free like :func:`weight`.
    """
    r = math.sqrt(r2)
    if kernel == Kernel.CUBIC:
        q = max(1.0 - r / re, 0.0)
        return -3.0 * q * q / (re * r)
    return -re / (r2 * r) if r < re else 0.0


def weight_slope_of_distances(r: np.ndarray, re: float, kernel: int) -> np.ndarray:
    """W'(r) of an array of distances 0 < r [m] (0 beyond re), in numpy [1/m]."""
    if kernel == Kernel.CUBIC:
        q = np.maximum(1.0 - r / re, 0.0)
        return -3.0 * q * q / re
    return np.where(r < re, -re / r**2, 0.0)


def weight_of_distances(r: np.ndarray, re: float, kernel: int) -> np.ndarray:
    """:func:`weight` of an array of distances r > 0 [m], in numpy (no compiled call per element)."""
    if kernel == Kernel.CUBIC:
        q = np.maximum(1.0 - r / re, 0.0)
        return q * q * q
    return np.maximum(re / r - 1.0, 0.0)


def lattice_constants(dl: float, re: float, kernel: int, dim: int = 2) -> tuple[float, float]:
    """n0 (Eq. 6) and lambda (Eq. 12) of a particle inside a full square lattice.

    Returns
    -------
    n0 : sum_j W(r_0j) [-]
    lam : sum_j r_0j^2 W / sum_j W [m^2]
    """
    k = int(np.ceil(re / dl)) + 1
    ax = np.arange(-k, k + 1) * dl
    grid = np.stack(np.meshgrid(*([ax] * dim)), axis=-1).reshape(-1, dim)
    r = np.sqrt((grid**2).sum(axis=1))
    r = r[r > 0]  # j != i
    w = weight_of_distances(r, re, kernel)
    n0 = float(w.sum())
    lam = float((r**2 * w).sum() / n0)
    return n0, lam


def divergence_constant(dl: float, re: float, kernel: int, dim: int = 2) -> float:
    """n1 = -sum_j W'(r_0j) r_0j of a particle inside a full square lattice [-].

    With it, -(d/n1) sum_j W'(r_ij)/r_ij (u_j - u_i) . r_ij is exact for a linear velocity field on the lattice
    (the rate of n*, normalised to a divergence; in the continuum n1 = d n0).
    """
    k = int(np.ceil(re / dl)) + 1
    ax = np.arange(-k, k + 1) * dl
    grid = np.stack(np.meshgrid(*([ax] * dim)), axis=-1).reshape(-1, dim)
    r = np.sqrt((grid**2).sum(axis=1))
    r = r[r > 0]
    return float(-(weight_slope_of_distances(r, re, kernel) * r).sum())
