"""Artificial viscosities that damp particle-scale noise without damping a resolved shear.

The weakly-compressible EOS (model Eq. 13) and the MPS pressure gradient leave particle-scale velocity noise, which
the source paper damps with an artificial viscosity alpha c0 dl in the viscous Laplacian.  That term acts on every
velocity difference, a resolved shear included, and slows granular flows (docs/numerics.md, "Artificial
viscosity").  The two forms here do not act on a smooth shear:

- :func:`corrected_artificial_viscosity`: the Laplacian of the velocity's deviation from its local quadratic
  reconstruction, (u_j - u_i) - (L_i + L_j) r_ij / 2 with L the velocity gradient (the trapezoidal correction that
  Antuono et al. 2010 apply to the density diffusion of delta-SPH).  It is zero on any linear or quadratic velocity
  field, so it damps the lattice-scale noise (which has no such reconstruction) and leaves a resolved shear flow
  alone up to terms of order dl^2 grad^3 u;

- :func:`bulk_viscous_pressure` and :func:`add_bulk_viscous_acceleration`: a bulk viscosity zeta = alpha rho c0 dl,
  a pressure q = -zeta div u (the linear artificial viscous pressure of von Neumann & Richtmyer 1950 and
  Landshoff 1955) whose force is the exact adjoint of the divergence, so that it only dissipates; a pure shear
  flow has div u = 0 and feels nothing.

It uses the velocity divergence of the number density's rate, -(d/n1) sum_j W'(r_ij)/r_ij (u_j - u_i) . r_ij
(:func:`velocity_divergence`).
"""

from __future__ import annotations

from numba import njit, prange

from ..codes import N_MATERIAL_KINDS
from ..neighbours.periodic import pair_dx
from ..operators.weights import PAIR_MATH, weight_r2, weight_slope_over_r


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def velocity_divergence(v, x, nbr, nbr_count, n_dest, re, kernel, period, n1, dim, out):
    """(div u)_i = -(d/n1) sum_j W'(r_ij)/r_ij (u_j - u_i) . r_ij [1/s] for i < n_dest.

    -(n1/d) div u is the rate Dn_i/Dt of the number density n_i = sum_j W(r_ij) (model Eq. 6), so the bulk
    viscosity damps exactly the compression the EOS sees; n1 = -sum_j W'(r) r of the lattice makes it exact for a
    linear field (:func:`~wcmps_cli.operators.weights.divergence_constant`).
    Boundary neighbours enter with their own velocity (walls at rest, the gate's lift), so a particle moving
    into a wall sees a compression.
    """
    c = -dim / n1
    for i in prange(n_dest):
        s = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            r2 = dx * dx + dy * dy
            s += ((v[j, 0] - v[i, 0]) * dx + (v[j, 1] - v[i, 1]) * dy) * weight_slope_over_r(r2, re, kernel)
        out[i] = c * s


@njit(cache=True, parallel=True)
def bulk_viscous_pressure(div_u, phase, rho0, nu_bulk, n_mat, q):
    """q_i = -rho_i nu_bulk (div u)_i [Pa] for the material rows: the bulk viscous pressure, zeta = rho nu_bulk.

    rho_i = rho0[phase_i] [kg/m^3]; nu_bulk = alpha c0 dl [m^2/s].
    """
    for i in prange(n_mat):
        q[i] = -rho0[phase[i]] * nu_bulk * div_u[i]


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def add_bulk_viscous_acceleration(q, x, kind, phase, rho0, nbr, nbr_count, n_mat, re, kernel, period, n1, dim, held,
                                  skip_held, acc):  # fmt: skip
    """acc_i += (d/(n1 rho_i)) sum_j (q_i + q_j) W'(r_ij)/r_ij r_ij [m/s^2], q_j = 0 for boundary neighbours.

    The adjoint of :func:`velocity_divergence`: with it the force's power is exactly -sum_i V_i q_i (div u)_i =
    -sum_i V_i zeta_i (div u)_i^2 <= 0 (V_i = m_i/rho_i), so the term only dissipates, and only compression; the pair
    sum is antisymmetric, so momentum is kept.  Held bed rows (E4, ``skip_held``) are left as they are.
    """
    c = dim / n1
    for i in prange(n_mat):
        if skip_held and held[i] != 0:
            continue
        qi = q[i]
        ax = 0.0
        ay = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            qj = q[j] if kind[j] < N_MATERIAL_KINDS else 0.0
            f = (qi + qj) * weight_slope_over_r(dx * dx + dy * dy, re, kernel)
            ax += f * dx
            ay += f * dy
        s = c / rho0[phase[i]]
        acc[i, 0] += s * ax
        acc[i, 1] += s * ay


@njit(cache=True)
def bulk_viscous_dissipation(div_u, phase, rho0, nu_bulk, dl, n_mat):
    """sum_i V_i zeta_i (div u_i)^2 = sum_i m_i nu_bulk (div u_i)^2 [W/m]: the bulk viscosity's dissipation rate
    (of the continuous form; m_i = rho_i dl^2 per unit depth)."""
    s = 0.0
    for i in range(n_mat):
        s += rho0[phase[i]] * div_u[i] * div_u[i]
    return s * nu_bulk * dl * dl


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def corrected_artificial_viscosity(
    v, x, kind, phase, strain, spin, nbr, nbr_count, n_mat, re, kernel, period, n0, lam, dim, nu_art, held, skip_held,
    out
):  # fmt: skip
    """a_i = 2d/(lambda n0) nu_art sum_{j same phase} [(u_j - u_i) - (L_i + L_j) r_ij / 2] W_ij  [m/s^2] into ``out``.

    L = E + W is the velocity gradient of the rheology pass: L_xx = E_xx, L_xy = du_x/dy = E_xy + W_xy,
    L_yx = du_y/dx = E_xy - W_xy, L_yy = E_yy (``strain`` (n, 3) [1/s], ``spin`` (n,) [1/s]).  The bracket vanishes
    for a linear or quadratic velocity field, so only the part of u that no such field reconstructs (the particle-
    scale noise) is damped.  A pair whose bracket e_ij would do work on it, (u_j - u_i) . e_ij < 0 (where L is poor:
    a thin front, a few particles), is left out, so every pair only dissipates.  The pair term is antisymmetric
    (e_ji = -e_ij), so momentum is kept.  As the Laplacian form, it acts
    between material particles of one phase only (no wall friction).  nu_art : (n_phases,) alpha c0 dl of each
    phase [m^2/s] (0: a phase it leaves alone).  Held bed rows (E4, ``skip_held``) get 0.
    """
    for i in prange(n_mat):
        out[i, 0] = 0.0
        out[i, 1] = 0.0
        ph = phase[i]
        c = 2.0 * dim * nu_art[ph] / (lam * n0)
        if (skip_held and held[i] != 0) or c == 0.0:
            continue
        lxx = strain[i, 0]
        lxy = strain[i, 1] + spin[i]
        lyx = strain[i, 1] - spin[i]
        lyy = strain[i, 2]
        ax = 0.0
        ay = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            w = weight_r2(dx * dx + dy * dy, re, kernel)
            w = w if (kind[j] < N_MATERIAL_KINDS) & (phase[j] == ph) else 0.0  # a select, not a branch
            jxx = lxx + strain[j, 0]
            jxy = lxy + strain[j, 1] + spin[j]
            jyx = lyx + strain[j, 1] - spin[j]
            jyy = lyy + strain[j, 2]
            ux = v[j, 0] - v[i, 0]
            uy = v[j, 1] - v[i, 1]
            ex = ux - 0.5 * (jxx * dx + jxy * dy)
            ey = uy - 0.5 * (jyx * dx + jyy * dy)
            w = w if ux * ex + uy * ey > 0.0 else 0.0  # the limiter: a pair only ever loses energy
            ax += w * ex
            ay += w * ey
        out[i, 0] = c * ax
        out[i, 1] = c * ay
