"""Fickian particle shifting (model M8; Lind et al. 2012, with the velocity scale of Sun et al. 2017).

After each step the particles of a shifted phase (the Newtonian fluids) move down the gradient of their
concentration C, the volume fraction sum_j V_j W_ij/(V0 n0):

    dr_i = -D grad C_i,    grad C_i = sum_j W'(r_ij) (r_i - r_j)/(r_ij n_j^+)    [1/m],
    D = A re U dt    [m^2],  U = c0/10 (the Mach-0.1 velocity the sound speed is chosen for),

with each particle's volume V_j = V0 n0/n_j^+, n_j^+ = max(n_j, n0) (the material particles' and wall rows'
number density of the step, n0 for ghosts).  Particles leave crowded places for sparse ones, so a disordered
lattice becomes regular (tests/unit/test_density_and_shifting.py), while a fluid compressed uniformly, as water
at rest is by its own weight, has no gradient of C and is not shifted.  (With n/n0 for C the hydrostatic
compression is a gradient that shifting pushes up against gravity in every step: measured, a tank at rest
then reaches spurious speeds of 0.26 m/s.)  With A = 2 this is the velocity-independent coefficient of Sun et
al. (2017), CFL Ma (2h)^2 with 2h = re; Lind et al. (2012) take A = 1-6 with the particle's own speed for U.
Velocities are not changed: momentum and kinetic energy are exactly those of the step.

Free surface: a particle whose number density is below ``surface_ratio`` n0 lies within the kernel's reach of
the surface; its concentration gradient is mostly the missing outside, so only the part of the shift along the
surface (normal to grad C) is kept, as in Lind et al. (2012).  A particle below ``isolated_ratio`` n0 (a splash
with few neighbours) is not shifted.  Each shift is capped at ``max_shift``.

Off by default: with the MPS pressure, which the number density sets, each shift is also a pressure change,
and in the water measured so far shifting made the noise larger, not smaller (docs/numerics.md, "Particle
shifting and the continuity density").

References
----------
Lind, S. J., Xu, R., Stansby, P. K., Rogers, B. D. (2012) Incompressible smoothed particle hydrodynamics for
free-surface flows: a generalised diffusion-based algorithm for stability and validations for impulsive flows
and propagating waves. J. Comput. Phys. 231:1499-1523.
Sun, P. N., Colagrossi, A., Marrone, S., Zhang, A. M. (2017) The delta-plus-SPH model: simple procedures for a
further improvement of the SPH scheme. Comput. Methods Appl. Mech. Engrg. 315:25-49.
"""

from __future__ import annotations

import math

from numba import njit, prange

from ..neighbours.periodic import pair_dx, wrap_x
from ..operators.weights import PAIR_MATH, weight_r2, weight_slope_over_r


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def shifting_displacement(
    x, phase, nd, shifted, nbr, nbr_count, n_mat, n_press, re, kernel, period, n0, diffusivity, max_shift,
    surface_ratio, isolated_ratio, out,
):  # fmt: skip
    """dr_i = -D grad C_i of each material particle [m] (module docstring), out: (n_mat, 2).

    Parameters
    ----------
    nd : (>= n_press,) number density of the material particles and the wall rows (this step's pressure pass) [-]
    shifted : (n_phases,) 1 for a phase whose particles are shifted, else 0 (their dr is 0)
    diffusivity : D = A re U dt [m^2]; max_shift : cap on |dr| [m]
    surface_ratio, isolated_ratio : n_i/n0 below which the shift is tangential only / nothing [-]
    """
    for i in prange(n_mat):
        out[i, 0] = 0.0
        out[i, 1] = 0.0
        if shifted[phase[i]] == 0:
            continue
        n = 0.0
        gx = 0.0
        gy = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            r2 = dx * dx + dy * dy
            if r2 == 0.0:
                continue
            n += weight_r2(r2, re, kernel)
            s = weight_slope_over_r(r2, re, kernel) * n0 / (max(nd[j], n0) if j < n_press else n0)  # W'/r V_j/V0
            # (r_i - r_j = -(dx, dy))
            gx -= s * dx
            gy -= s * dy
        if n < isolated_ratio * n0:
            continue
        sx = -diffusivity * gx / n0
        sy = -diffusivity * gy / n0
        if n < surface_ratio * n0:  # near the surface: keep the part along it
            g2 = gx * gx + gy * gy
            if g2 > 0.0:
                along = (sx * gx + sy * gy) / g2
                sx -= along * gx
                sy -= along * gy
        size = math.sqrt(sx * sx + sy * sy)
        if size > max_shift:
            sx *= max_shift / size
            sy *= max_shift / size
        out[i, 0] = sx
        out[i, 1] = sy


@njit(cache=True, parallel=True)
def apply_shift(x, dr, n_mat, lo0, period):
    """r += dr [m]; x wrapped into [lo0, lo0 + period) on a periodic axis (period [m] > 0)."""
    for i in prange(n_mat):
        x[i, 0] = wrap_x(x[i, 0] + dr[i, 0], lo0, period)
        x[i, 1] += dr[i, 1]
