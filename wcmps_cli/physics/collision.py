"""Particle collision model (Lee et al. 2011, after Koshizuka's MPS code).

Pairs that come closer than ``alpha dl`` while approaching exchange part of
their normal relative velocity, as an inelastic collision with restitution
``e``.  It keeps particles from overlapping and from passing through walls
where the pressure cannot push (free-surface particles and dry wall rows both
have p = 0).

References
----------
Lee, B.-H. et al. (2011) Step-by-step improvement of MPS method in simulating
violent free-surface motions and impact-loads. CMAME 200:1113-1125.
"""

from __future__ import annotations

import math

from numba import njit, prange

from ..codes import N_MATERIAL_KINDS
from ..neighbours.periodic import pair_dx, wrap_x
from ..operators.rows import interleaved_row
from ..operators.weights import PAIR_MATH
from .bed_mobility import skipped_held_row
from .multiphase import interface_offset


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def collision_velocity(
    v, x, kind, phase, nbr, nbr_count, n_mat, r_col, restitution, period, rho0, held, skip_held, normal, smooth, out
):
    """Velocity change of each material particle from its colliding pairs [m/s].

    For an approaching pair (w = (u_j - u_i).n < 0, n = r_ij/|r_ij|, |r_ij| < r_col):
    du_i = (1 + e) m_j/(m_i + m_j) w n, with m_j/(m_i + m_j) = 1 for boundary particles.
    Uses the velocities before any collision (order independent). out: (n_mat, 2).  With ``skip_held`` the
    held bed rows (model E4) get 0: they do not move.  With ``smooth``, n of a pair across phases is the interface
    normal of the pair (:func:`~wcmps_cli.physics.multiphase.interface_offset` with ``normal`` (n, 2)): the
    collision keeps the phases apart without taking the tangential momentum of water sliding over a grain surface.
    """
    r2c = r_col * r_col
    for q in prange(n_mat):
        i = interleaved_row(q, n_mat)
        if skipped_held_row(held, skip_held, i, out):
            continue
        dvx = 0.0
        dvy = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            r2 = dx * dx + dy * dy
            if r2 >= r2c or r2 == 0.0:
                continue
            if smooth and kind[j] < N_MATERIAL_KINDS and phase[j] != phase[i]:
                dx, dy, _, _ = interface_offset(normal, rho0, phase, i, j, dx, dy)
                r = math.sqrt(dx * dx + dy * dy)
                if r == 0.0:
                    continue
            else:
                r = math.sqrt(r2)
            nx = dx / r
            ny = dy / r
            w = (v[j, 0] - v[i, 0]) * nx + (v[j, 1] - v[i, 1]) * ny
            if w >= 0.0:
                continue
            if kind[j] < N_MATERIAL_KINDS:
                mi = rho0[phase[i]]
                mj = rho0[phase[j]]
                share = mj / (mi + mj)
            else:
                share = 1.0
            f = (1.0 + restitution) * share * w
            dvx += f * nx
            dvy += f * ny
        out[i, 0] = dvx
        out[i, 1] = dvy


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def apply_collision(x, v, dv, dt, n_mat, lo0, period):
    """u += du, r += dt du; x wrapped into [lo0, lo0 + period) on a periodic axis (period [m] > 0)."""
    for i in prange(n_mat):
        v[i, 0] += dv[i, 0]
        v[i, 1] += dv[i, 1]
        x[i, 0] = wrap_x(x[i, 0] + dt * dv[i, 0], lo0, period)
        x[i, 1] += dt * dv[i, 1]
