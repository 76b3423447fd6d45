"""Equation of state (model section 3, Eq. 13): Tait with gamma = 7 and the free-surface rule."""

from __future__ import annotations

from numba import njit, prange

from ..neighbours.periodic import pair_dx
from ..operators.weights import PAIR_MATH, weight_r2

GAMMA = 7.0


@njit(cache=True, inline="always")
def tait_pressure(ratio, rho_ref, c0, gamma):
    """p = rho_ref c0^2/gamma ((n/n0)^gamma - 1) [Pa], ratio = n/n0 [-], rho_ref [kg/m^3], c0 [m/s]."""
    return rho_ref * c0 * c0 / gamma * (ratio**gamma - 1.0)


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def density_and_pressure(
    x, phase, nbr, nbr_count, n_dest, re, kernel, period, n0, rho0, c0, beta, clip, nd, p, n_first=0
):
    """Number density n* at the predicted positions and the EOS pressure, fused in one pass.

    Parameters
    ----------
    rho0 : (n_phases,) reference density of each phase [kg/m^3]
    beta : free-surface threshold: p = 0 where n* < beta n0 [-]
    clip : if true, negative pressures are set to zero
    nd, p : (n,) out, number density [-] and pressure [Pa] for n_first <= i < n_dest
    """
    for i in prange(n_first, n_dest):
        s = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            s += weight_r2(dx * dx + dy * dy, re, kernel)
        nd[i] = s
        if s < beta * n0:
            p[i] = 0.0
        else:
            pi = tait_pressure(s / n0, rho0[phase[i]], c0, GAMMA)
            p[i] = max(pi, 0.0) if clip else pi
