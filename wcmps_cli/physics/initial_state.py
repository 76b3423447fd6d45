"""The material at t = 0 loaded with its own weight (``numerics.initial_pressure: hydrostatic``).

The scene is built on an undisturbed lattice, where n = n0 and the Tait pressure (model Eq. 13) is zero.  Started
so under full gravity, a column first falls and is then caught by its own compression: an acoustic transient
(pressure swings of about +-50 % of rho g H in a tank, decaying over seconds under alpha = 0.02) that a
weakly-compressible particle method would otherwise have to damp.  Here each vertical column of material
particles is compressed instead by the strain whose EOS pressure is the weight of the material above each
particle, so the first step starts from hydrostatic equilibrium, p = rho g depth, the state the tank cases
reach by ramping gravity and settling (``numerics.gravity_ramp``).

- The weight above particle i in its strip (width dl, the strips of model E1 and of the static p'):
  p_i = |g_y| (sum_{j above i} rho_j dl + rho_i dl / 2) [Pa], each particle standing for a dl x dl cell.
- The number density that carries it, by Tait inverted: n_i / n0 = (1 + gamma p_i / (rho_i c0^2))^(1/gamma).
- The lattice's response to a vertical strain eps: n / n0 - 1 = eps n1 / (d n0) (n1 = -sum_j W'(r_0j) r_0j of
  the lattice, :func:`~wcmps_cli.operators.weights.divergence_constant`; a vertical strain is 1/d of an isotropic
  one on a square lattice), so eps_i = (n_i / n0 - 1) d n0 / n1.
- Each particle's cell is shortened by eps_i dl from the bottom of its strip up: particle k of a strip moves by
  -(sum_{m < k} eps_m + eps_k / 2) dl, so the lowest row comes nearer the wall by eps dl / 2.  With density:
  continuity the particles stay and the pressure is set instead (the step reads the density back from it).

The strains are of order g H / c0^2 (0.3 % at the bottom of 0.1 m of water with c0 = 17 m/s), the moves a
fraction of a millimetre; the masses are unchanged.
"""

from __future__ import annotations

import numpy as np

from .eos import GAMMA


def _sum_before_in_strip(x: np.ndarray, values: np.ndarray, dl: float, lo0: float, downward: bool) -> np.ndarray:
    """For each particle, the sum of ``values`` over the particles of its strip (width dl from lo0 [m]) above it
    (``downward``) or below it: a running sum over the strip's particles in height order, restarted per strip."""
    strip = np.floor((x[:, 0] - lo0) / dl).astype(np.int64)
    order = np.lexsort((-x[:, 1] if downward else x[:, 1], strip))
    v = values[order]
    before = np.cumsum(v) - v  # over everything earlier in the sorted order ...
    s = strip[order]
    first = np.r_[True, s[1:] != s[:-1]]
    start = np.maximum.accumulate(np.where(first, np.arange(len(s)), 0))
    out = np.empty(len(x))
    out[order] = before - before[start]  # ... less the strips before its own
    return out


def weight_above(x: np.ndarray, rho: np.ndarray, dl: float, lo0: float, g_down: float) -> np.ndarray:
    """p_i = g_down (sum over the particles above i in its strip of rho_j dl + rho_i dl / 2) [Pa] (module docstring).

    x : (n, 2) positions [m] of the material particles; rho : (n,) their reference densities [kg/m^3]; dl [m]; lo0 :
    the strips' origin [m]; g_down : gravity's downward component [m/s^2] (0 or less: no weight).
    """
    if g_down <= 0.0 or len(x) == 0:
        return np.zeros(len(x))
    cells = rho * g_down * dl  # the weight of each particle's cell per unit area [Pa]
    return _sum_before_in_strip(x, cells, dl, lo0, downward=True) + 0.5 * cells


def vertical_strain(p: np.ndarray, rho: np.ndarray, c0: float, n0: float, n1: float, dim: int) -> np.ndarray:
    """eps = ((1 + gamma p / (rho c0^2))^(1/gamma) - 1) d n0 / n1 [-]: the vertical strain of the lattice whose Tait
    pressure (Eq. 13) is p [Pa]; rho [kg/m^3], c0 [m/s], n0 and n1 of the lattice [-]."""
    ratio = (1.0 + GAMMA * p / (rho * c0 * c0)) ** (1.0 / GAMMA)
    return (ratio - 1.0) * dim * n0 / n1


def compress_columns(x: np.ndarray, strain: np.ndarray, dl: float, lo0: float) -> None:
    """Shorten each particle's cell by strain dl from the bottom of its strip up (module docstring); x in place."""
    if len(x) == 0:
        return
    shrink = strain * dl
    x[:, 1] -= _sum_before_in_strip(x, shrink, dl, lo0, downward=False) + 0.5 * shrink


def load_hydrostatically(x, p, phase, n_material, rho0, dl, lo0, g_down, c0, n0, n1, dim, move: bool) -> None:
    """Set the first n_material particles (the material, :class:`~wcmps_cli.state.ParticleState` order) to the
    hydrostatic state: p = the weight above (in place) and, with ``move``, the columns compressed to carry it."""
    xm = x[:n_material]
    rho = rho0[phase[:n_material]]
    pm = weight_above(xm, rho, dl, lo0, g_down)
    p[:n_material] = pm
    if move:
        compress_columns(xm, vertical_strain(pm, rho, c0, n0, n1, dim), dl, lo0)
