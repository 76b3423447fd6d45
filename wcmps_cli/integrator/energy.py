"""The energy and momentum budgets of a step: the work and the impulse of each sub-step on the material particles
(codes.Energy, codes.Momentum).

In the fractional step (model section 7) each term changes the velocities in a sub-step of its own, so the
kinetic energy's change over a step splits exactly into one part per sub-step: sum_i m_i u_mid,i . du_i, with du_i
the sub-step's velocity change and u_mid,i the mean of the velocities before and after it.  Summed over the steps,
these are the work of gravity, of the viscous (and elastic) term, of the pressure correction, of the collisions and
of the bed-mobility stops; the kinetic energy of the run is their sum (to round-off).  Masses are per unit depth,
m_i = rho0[phase_i] dl^2 [kg/m], so the budget is in J/m.

The momentum budget splits the same way, without the mid-point: sum_i m_i du_i of each sub-step, for the fluid and
the sediment particles apart [N s/m].  Between two particles of one kind a pair force that is antisymmetric (the
viscous pairs, the collisions) adds nothing to that kind's impulse, so what a kind's slot holds is what the other
kind, the walls, the held bed and gravity gave it, plus what its own pressure gradient does not conserve (the MPS
gradient with Koshizuka's p_min is not a sum of antisymmetric pairs).
"""

from __future__ import annotations

from numba import njit

from ..codes import Kind, Momentum


@njit(cache=True)
def share_work(v, acc, part, gx, gy, dt, phase, rho0, dl, n_mat):
    """The share of ``part``, a part of a_visc, in the prediction's work [J/m]: sum_i m_i u_mid,i . part_i dt with
    u_mid = u + dt (a_visc + g)/2, the prediction's own; call before the velocities are committed."""
    w = 0.0
    for i in range(n_mat):
        mx = v[i, 0] + 0.5 * dt * (acc[i, 0] + gx)
        my = v[i, 1] + 0.5 * dt * (acc[i, 1] + gy)
        w += rho0[phase[i]] * (mx * part[i, 0] + my * part[i, 1])
    return w * dt * dl * dl


@njit(cache=True, inline="always")
def _add_by_kind(mom, term, c, fx, fy, sx, sy):
    """mom[term] += c ((fx, fy) for the fluid, (sx, sy) for the sediment)."""
    mom[term, 0, 0] += c * fx
    mom[term, 0, 1] += c * fy
    mom[term, 1, 0] += c * sx
    mom[term, 1, 1] += c * sy


@njit(cache=True)
def prediction_work(v, acc, acc_art, gx, gy, dt, kind, phase, rho0, dl, n_mat, held, erosion, mom):
    """(W_gravity, W_viscous, W_artificial) of u* = u + dt (a_visc + g) [J/m]; call before the velocities are
    committed.  W_artificial is the share of ``acc_art``, a part of a_visc (0 when it is empty).

    In the same pass the prediction's impulse goes into ``mom`` (codes.Momentum) [N s/m]: gravity's into GRAVITY,
    a_visc's into VISCOUS, and for the held grains (E4, ``erosion``) their a_visc, which cancels their weight and
    every other force on them, into HOLD."""
    wg = 0.0
    wv = 0.0
    mass_f = 0.0  # by kind: fluid, sediment
    mass_s = 0.0
    fx = 0.0  # sum m a_visc: fluid, free sediment, held sediment
    fy = 0.0
    sx = 0.0
    sy = 0.0
    hx = 0.0
    hy = 0.0
    for i in range(n_mat):
        dux = dt * (acc[i, 0] + gx)
        duy = dt * (acc[i, 1] + gy)
        mx = v[i, 0] + 0.5 * dux
        my = v[i, 1] + 0.5 * duy
        m = rho0[phase[i]]
        wg += m * (mx * gx + my * gy)
        wv += m * (mx * acc[i, 0] + my * acc[i, 1])
        if kind[i] == Kind.FLUID:
            mass_f += m
            fx += m * acc[i, 0]
            fy += m * acc[i, 1]
        else:
            mass_s += m
            if erosion and held[i]:
                hx += m * acc[i, 0]
                hy += m * acc[i, 1]
            else:
                sx += m * acc[i, 0]
                sy += m * acc[i, 1]
    s = dt * dl * dl
    _add_by_kind(mom, Momentum.GRAVITY, s, mass_f * gx, mass_f * gy, mass_s * gx, mass_s * gy)
    _add_by_kind(mom, Momentum.VISCOUS, s, fx, fy, sx, sy)
    _add_by_kind(mom, Momentum.HOLD, s, 0.0, 0.0, hx, hy)
    wa = share_work(v, acc, acc_art, gx, gy, dt, phase, rho0, dl, n_mat) if acc_art.shape[0] > 0 else 0.0
    return wg * s, wv * s, wa


@njit(cache=True)
def pair_shear_work(pair, shear, v, acc, gx, gy, dt, kind, phase, rho0, dl, held, mom):
    """The bed-shear wall function's share of the prediction's work [J/m] (model E5): sum over the strips of
    m u_mid . a_shear for the water particle (a = -tau_b/(rho_w dl)) and the surface grain (+tau_b/(rho_b dl)) of
    each pair, with u_mid = u + dt (a_visc + g)/2 as in :func:`prediction_work`; call before the velocities are
    committed.  pair : (n_strips, 2) (water, grain) or -1; shear : (n_strips, 2) tau_b [Pa].

    In the same pass its impulse, -tau_b dl dt on the water and +tau_b dl dt on a free surface grain (a held grain's
    is undone by the hold), goes into mom[BED_SHEAR] [N s/m]."""
    w = 0.0
    for s in range(pair.shape[0]):
        for side in range(2):
            i = pair[s, side]
            if i < 0:
                continue
            sign = -1.0 if side == 0 else 1.0
            mx = v[i, 0] + 0.5 * dt * (acc[i, 0] + gx)
            my = v[i, 1] + 0.5 * dt * (acc[i, 1] + gy)
            # m_i a_i = rho_i dl^2 (sign tau_b / (rho_i dl)) = sign tau_b dl
            w += sign * (mx * shear[s, 0] + my * shear[s, 1])
            if side == 0 or not held[i]:
                mom[Momentum.BED_SHEAR, kind[i], 0] += sign * dt * dl * shear[s, 0]
                mom[Momentum.BED_SHEAR, kind[i], 1] += sign * dt * dl * shear[s, 1]
    return w * dt * dl


@njit(cache=True)
def increment_work(v, du, scale, kind, phase, rho0, dl, n_mat, mom, term):
    """sum_i m_i (u_i + du_i/2) . du_i with du = scale * ``du`` [J/m]; call before u += du.  In the same pass the
    impulse sum_i m_i du_i of the fluid and of the sediment goes into mom[term] (codes.Momentum) [N s/m]."""
    w = 0.0
    fx = 0.0
    fy = 0.0
    sx = 0.0
    sy = 0.0
    for i in range(n_mat):
        dux = scale * du[i, 0]
        duy = scale * du[i, 1]
        m = rho0[phase[i]]
        w += m * ((v[i, 0] + 0.5 * dux) * dux + (v[i, 1] + 0.5 * duy) * duy)
        if kind[i] == Kind.FLUID:
            fx += m * dux
            fy += m * duy
        else:
            sx += m * dux
            sy += m * duy
    c = dl * dl
    _add_by_kind(mom, term, c, fx, fy, sx, sy)
    return w * c


@njit(cache=True)
def add_impulse(mom, term, du, scale, kind, phase, rho0, dl, n_mat):
    """mom[term, k] += sum_i m_i scale du_i over the material particles i of kind k (Kind.FLUID 0, SEDIMENT 1)
    [N s/m]; du : (n, 2) the sub-step's velocity change over ``scale`` (an acceleration with scale = dt)."""
    fx = 0.0
    fy = 0.0
    sx = 0.0
    sy = 0.0
    for i in range(n_mat):
        m = rho0[phase[i]]
        if kind[i] == Kind.FLUID:
            fx += m * du[i, 0]
            fy += m * du[i, 1]
        else:
            sx += m * du[i, 0]
            sy += m * du[i, 1]
    _add_by_kind(mom, term, scale * dl * dl, fx, fy, sx, sy)


@njit(cache=True)
def kinetic_energy_and_momentum(v, kind, phase, rho0, dl, n_mat, out):
    """sum_i m_i |u_i|^2 / 2 [J/m], and in ``out`` (2, 2) the momentum sum_i m_i u_i of the fluid and of the
    sediment [kg m/s per metre], in one pass."""
    e = 0.0
    out[:] = 0.0
    for i in range(n_mat):
        m = rho0[phase[i]]
        e += m * (v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1])
        out[kind[i], 0] += m * v[i, 0]
        out[kind[i], 1] += m * v[i, 1]
    c = dl * dl
    out *= c
    return 0.5 * e * c
