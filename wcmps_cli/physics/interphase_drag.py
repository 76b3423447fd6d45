"""Interphase drag between the water and the suspended grains of an eroding bed (model E6; ``Erosion.drag``).

In the one-velocity mixture of model section 6 a sediment particle (grains and their pore water) meets a water
particle only through the pressure, the water's molecular viscosity (1e-3 Pa s, in the harmonic mean) and the
collisions.  A grain lifted into the flow then feels almost none of the water's motion: the eroded grains of the
dam break move at a few cm/s under water at 0.5 m/s (issue 23), where a real grain of 3.5 mm relaxes to the water's
speed in a few hundredths of a second.  This term gives each grain in suspension (above the bed surface z_b of its
strip, E1; one the bed-mobility term therefore never holds, E4) the drag of the water around it:

- E6a (the drag law): per unit volume of a parcel at grain volume fraction phi, the force on its grains is
  ``f = beta (u_w - u_s)`` with, after Di Felice (1994),

      beta = (3/4) C_D rho_w phi eps^(2 - chi) |u_r| / d,   eps = 1 - phi,
      C_D = (0.63 + 4.8 / sqrt(Re_p))^2 (Dallavalle 1948),   Re_p = eps |u_r| d / nu_w,
      chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_p)^2 / 2),

  where u_r = u_w - u_s is the slip of the water over the grains.  ``C_D |u_r|`` is written as
  ``(0.63 sqrt|u_r| + 4.8 sqrt(nu_w / (eps d)))^2``, which stays finite (Stokes' limit) as the slip vanishes.
- E6b (the water around a grain): u_w is the kernel mean of the water neighbours' velocities, and the force is
  scaled by the water's share of the grain's full neighbourhood, a_w = sum_water W_ij / n0 (0 inside the bed, about
  1/2 on its surface, 1 for a grain alone in the water).
- E6c (pairs): the force is split over the water neighbours by their weights, so that it acts between pairs,
  ``m_j a_j = -m_i a_i = dl^2 (beta_j / n0) W_ij (u_i - u_j)`` for water i and grain j: the momentum of the two
  phases is conserved to round-off and each pair only dissipates (its power is -dl^2 beta_j W_ij |u_i - u_j|^2 / n0).
  beta_j is evaluated once per step from the slip of the grain against the kernel mean of the water.

The grains of the bed, held or in its mobile layer, get no drag: the water that shears the bed's surface is the
bed-shear wall function's (E5).  The drag's slip there would be the one between the grain and the water a kernel
radius above it (0.5 m/s under the dam-break wave, where the slip at the grain scale is of the order of u*): tried
on every grain that moves, it took half the energy the flow dissipates and the front at 1 s from 0.41 to 0.23 of
Ritter's distance (dl = 1 cm; docs/numerics.md).  The term is explicit; its rate beta / rho is a few hundred per
second at a slip of 1 m/s (d = 3.5 mm, phi = 0.58), far below 1/dt.

References
----------
Di Felice, R. (1994) The voidage function for fluid-particle interaction systems. Int. J. Multiphase Flow
20(1):153-159.
Dallavalle, J. M. (1948) Micromeritics: the technology of fine particles. Pitman, New York.
"""

from __future__ import annotations

import math

from numba import njit, prange

from ..codes import Kind
from ..neighbours.cell_list import cell_index
from ..neighbours.periodic import pair_dx
from ..operators.rows import interleaved_row
from ..operators.weights import weight_r2

DALLAVALLE_INERTIAL = 0.63  # sqrt of C_D at large Re_p [-]
DALLAVALLE_VISCOUS = 4.8  # sqrt(C_D Re_p) at small Re_p [-]


@njit(cache=True, inline="always")
def di_felice_drag(slip, d, phi, rho_w, nu_w):
    """beta [kg/(m^3 s)] of E6a: the drag on the grains per unit mixture volume per unit slip speed.

    slip = |u_w - u_s| [m/s], d grain diameter [m], phi grain volume fraction [-], rho_w [kg/m^3], nu_w [m^2/s].
    """
    eps = 1.0 - phi
    re_p = eps * slip * d / nu_w
    lg = math.log10(re_p) if re_p > 1e-30 else -30.0
    chi = 3.7 - 0.65 * math.exp(-0.5 * (1.5 - lg) * (1.5 - lg))
    root = DALLAVALLE_INERTIAL * math.sqrt(slip) + DALLAVALLE_VISCOUS * math.sqrt(nu_w / (eps * d))
    return 0.75 * rho_w * phi * eps ** (2.0 - chi) * root * root / d


@njit(cache=True, parallel=True)
def drag_rates(x, v, kind, phase, nbr, nbr_count, n_mat, re, kernel, n0, period, lo0, dl, top, dragged, d, phi, rho_w,
               nu_w, rate):  # fmt: skip
    """rate_j = beta_j / n0 [kg/(m^3 s)] of each grain j of a dragged phase in suspension (E6a, E6b); 0 elsewhere.

    In suspension: at or above the bed surface z_b = top[s] of its strip s (:func:`~wcmps_cli.physics.bed_mobility.
    bed_shields_number`; strips dl wide from lo0 [m]).  beta_j from the slip of the grain against the kernel mean of
    its water neighbours' velocities.  dragged, d, phi : per-phase arrays (1 where the phase's grains feel the drag;
    grain diameter [m]; volume fraction [-]).  Rows i < n_mat written.
    """
    ns = top.shape[0]
    for q in prange(n_mat):
        i = interleaved_row(q, n_mat)
        rate[i] = 0.0
        ph = phase[i]
        if kind[i] != Kind.SEDIMENT or dragged[ph] == 0 or x[i, 1] < top[cell_index(x[i, 0], lo0, dl, ns)]:
            continue
        sw = 0.0
        ux = 0.0
        uy = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            if kind[j] != Kind.FLUID:
                continue
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            w = weight_r2(dx * dx + dy * dy, re, kernel)
            sw += w
            ux += w * v[j, 0]
            uy += w * v[j, 1]
        if sw > 0.0:
            slip = math.hypot(ux / sw - v[i, 0], uy / sw - v[i, 1])
            rate[i] = di_felice_drag(slip, d[ph], phi[ph], rho_w, nu_w) / n0


@njit(cache=True, parallel=True)
def drag_acceleration(x, v, kind, phase, rho0, nbr, nbr_count, n_mat, re, kernel, period, rate, out):
    """The pair drag of E6c [m/s^2] into ``out`` (n_mat, 2), overwritten: for a grain j with rate_j > 0,
    sum_water rate_j W_ij (u_i - u_j) / rho_j; for water i, sum_grains rate_j W_ij (u_j - u_i) / rho_w."""
    for q in prange(n_mat):
        i = interleaved_row(q, n_mat)
        ax = 0.0
        ay = 0.0
        own = rate[i]
        water = kind[i] == Kind.FLUID
        if water or own > 0.0:
            for k in range(nbr_count[i]):
                j = nbr[i, k]
                c = rate[j] if water and kind[j] == Kind.SEDIMENT else own if kind[j] == Kind.FLUID else 0.0
                if c == 0.0:
                    continue
                dx = pair_dx(x[j, 0], x[i, 0], period)
                dy = x[j, 1] - x[i, 1]
                c *= weight_r2(dx * dx + dy * dy, re, kernel)
                ax += c * (v[j, 0] - v[i, 0])
                ay += c * (v[j, 1] - v[i, 1])
            ax /= rho0[phase[i]]
            ay /= rho0[phase[i]]
        out[i, 0] = ax
        out[i, 1] = ay
