"""Elastic-viscoplastic granular material: an elastic solid below yield, a viscoplastic fluid above (model S1).

A regularised viscoplastic law (model Eq. 4-5) carries every stress below yield
with a finite viscosity, so material that should rest creeps at tau/mu_max.  Here
the deviatoric stress below yield is elastic instead, as in the elastic-perfectly
plastic SPH models of soils (Bui et al. 2008, Int. J. Numer. Anal. Meth.
Geomech. 32) and the elastic-viscoplastic model of Ghaitanellis et al. (2018,
Adv. Water Resour. 111): a pile at rest deforms by its (small) elastic strain and
then holds still.

Per particle, the in-plane deviatoric stress s = (s_xx, s_xy, s_yy), s_yy = -s_xx, evolves by
Hooke's law in Jaumann rate form and is returned radially onto the yield surface:

    s* = s + dt [2 G (E - tr(E)/2 I) + W s - s W],       W = (grad u - grad u^T)/2
    s  = s* min(1, tau_y / |s*|),                        |s| = sqrt(((s_xx - s_yy)/2)^2 + s_xy^2)

|s| is the radius of the in-plane Mohr circle, so |s| <= c cos(phi) + p' sin(phi) is the
Mohr-Coulomb criterion of a plane-strain state with mean effective stress p'.  The force
is the MPS divergence of s (model Eq. 9 applied to the tensor, as the indirect form of
Eq. 22-23); the rate-dependent part of the law (mu0 g^(N-1), or the excess of mu(I) over mu_s)
acts through the direct viscous term.  The stress is prognostic (checkpointed in
``ParticleState.stress``).  Wall rows evolve a stress of their own from their strain rate
(with the elastic material's tables), so the friction of a no-slip floor is carried by the
stress gradient; ghosts copy their wall row; gate rows are left out.  A non-elastic material
neighbour (water) carries no deviatoric stress: the grains see only its pressure.

Numerical shear modulus: G = 3 K (1 - 2 nu)/(2 (1 + nu)) with the bulk modulus of the
equation of state K = rho0 c0^2 and Poisson's ratio nu (0.3 unless given), so the shear wave
speed sqrt(G/rho0) = 0.68 c0 stays inside the CFL step, as c0 itself is a numerical sound speed.
"""

from __future__ import annotations

import math

from numba import njit, prange

from ..codes import N_MATERIAL_KINDS, Kind
from ..neighbours.periodic import pair_dx
from ..operators.rows import interleaved_row
from ..operators.weights import PAIR_MATH, weight_r2
from .bed_mobility import skipped_held_row
from .rheology import (
    clear_rate_row,
    is_gate,
    neighbour_stress,
    skips_rate,
    smoothing_pair,
    velocity_gradient_sums,
    viscous_pair_sums,
)


@njit(cache=True, inline="always")
def _inverse_or_identity(mxx, mxy, myy):
    """(C_xx, C_xy, C_yy) = M^{-1} of the symmetric 2 x 2 M, or the identity where M is near singular."""
    det = mxx * myy - mxy * mxy
    tr = mxx + myy
    if det > 0.05 * tr * tr:
        return myy / det, -mxy / det, mxx / det
    return 1.0, 0.0, 1.0


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def gradient_correction(x, kind, nbr, nbr_count, n_dest, re, kernel, period, n0, dim, corr):
    """C_i = M_i^{-1}, M_i = d/n0 sum_j r_ij (x) r_ij W_ij / |r_ij|^2 over non-gate neighbours (model S3).

    The corrected MPS gradient C_i d/n0 sum_j (phi_j - phi_i) r_ij W_ij/|r_ij|^2 is exact for a
    linear field on any stencil that spans the plane, a full lattice (M = I, the MPS
    normalisation) or the one-sided stencil of a free-surface particle, where the plain form
    sees about half the gradient (Khayyer & Gotoh 2011; the kernel-gradient correction of SPH,
    Bonet & Lok 1999).  Where M is near singular (a lone particle, a line of particles) C = I.
    corr : (n, 3) out, (C_xx, C_xy, C_yy) for i < n_dest.  (The step uses the fused
    :func:`corrected_strain_rate_and_pressure`; this is the same correction on its own.)
    """
    c = dim / n0
    for i in prange(n_dest):
        mxx = 0.0
        mxy = 0.0
        myy = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            if is_gate(kind[j]):
                continue
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            r2 = dx * dx + dy * dy
            f = weight_r2(r2, re, kernel) / r2  # 0 beyond re: no branch (see the pressure gradient)
            mxx += dx * dx * f
            mxy += dx * dy * f
            myy += dy * dy * f
        corr[i, 0], corr[i, 1], corr[i, 2] = _inverse_or_identity(c * mxx, c * mxy, c * myy)


@njit(cache=True, inline="always")
def _corrected_rates(i, gxx, gxy, gyx, gyy, c, corr, e_out, gdot_out, spin_out):
    """E, g and the spin from the raw velocity-gradient sums G and the correction C_i: grad u = c G C."""
    cxx = corr[i, 0]
    cxy = corr[i, 1]
    cyy = corr[i, 2]
    uxx = c * (gxx * cxx + gxy * cxy)  # du_x/dx
    uxy = c * (gxx * cxy + gxy * cyy)  # du_x/dy
    uyx = c * (gyx * cxx + gyy * cxy)  # du_y/dx
    uyy = c * (gyx * cxy + gyy * cyy)  # du_y/dy
    exy = 0.5 * (uxy + uyx)
    e_out[i, 0] = uxx
    e_out[i, 1] = exy
    e_out[i, 2] = uyy
    gdot_out[i] = math.sqrt(2.0 * (uxx * uxx + 2.0 * exy * exy + uyy * uyy))
    spin_out[i] = 0.5 * (uxy - uyx)


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def corrected_strain_rate(
    v, x, kind, nbr, nbr_count, n_dest, re, kernel, period, n0, dim, free_slip, corr, e_out, gdot_out, spin_out
):
    """Strain rate, shear rate and spin from the corrected MPS velocity gradient (:func:`gradient_correction`).

    grad u = G C with G_ab = d/n0 sum_j (u_a,j - u_a,i) r_b W/r^2 (as
    :func:`~wcmps_cli.physics.rheology.strain_rate`, walls with their velocity unless free slip,
    gate left out); E = (grad u + grad u^T)/2, g = sqrt(2 E:E), W_xy = (du_x/dy - du_y/dx)/2.
    e_out : (n, 3) [1/s]; gdot_out, spin_out : (n,) [1/s]; for i < n_dest.
    """
    c = dim / n0
    for i in prange(n_dest):
        gxx, gxy, gyx, gyy = velocity_gradient_sums(v, x, kind, nbr, nbr_count, i, re, kernel, period, free_slip)
        _corrected_rates(i, gxx, gxy, gyx, gyy, c, corr, e_out, gdot_out, spin_out)


@njit(cache=True, inline="always")
def rate_and_pressure_sums(v, x, kind, phase, p, rho0, rho_i, gx, gy, hydrostatic, nbr, nbr_count, i, re, kernel,
                           period, free_slip):  # fmt: skip
    """The pair sums of :func:`corrected_strain_rate_and_pressure` over the row of i: the moment matrix M (xx, xy,
    yy) [-], the raw velocity-gradient sums G (xx, xy, yx, yy) [1/s], and the smoothed-pressure sums
    sum_j p_j W_ij [Pa] and sum_j W_ij [-] (:func:`smoothing_pair`).

    Branch-free, so that the loop vectorises: a gate neighbour enters M and G with W = 0, a boundary one enters G
    with 0 under free slip.
    """
    mxx = 0.0
    mxy = 0.0
    myy = 0.0
    gxx = 0.0
    gxy = 0.0
    gyx = 0.0
    gyy = 0.0
    sp = 0.0
    sw = 0.0
    for k in range(nbr_count[i]):
        j = nbr[i, k]
        kj = kind[j]
        dx = pair_dx(x[j, 0], x[i, 0], period)
        dy = x[j, 1] - x[i, 1]
        r2 = dx * dx + dy * dy
        w = weight_r2(r2, re, kernel)
        pw, ww = smoothing_pair(p, kind, phase, rho0, rho_i, j, dx, dy, gx, gy, w, hydrostatic)
        sp += pw
        sw += ww
        f = w / r2
        f = 0.0 if is_gate(kj) else f
        mxx += dx * dx * f
        mxy += dx * dy * f
        myy += dy * dy * f
        fv = f if (kj < N_MATERIAL_KINDS) | (not free_slip) else 0.0
        du = (v[j, 0] - v[i, 0]) * fv
        dv = (v[j, 1] - v[i, 1]) * fv
        gxx += du * dx
        gxy += du * dy
        gyx += dv * dx
        gyy += dv * dy
    return mxx, mxy, myy, gxx, gxy, gyx, gyy, sp, sw


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def corrected_strain_rate_and_pressure(
    v, x, kind, phase, rate_free, rho0, gx, gy, hydrostatic, p, nbr, nbr_count, n_dest, re, kernel, period, n0, dim,
    free_slip, still, calm, skip_still, corr, e_out, gdot_out, spin_out, p_smooth, p_last,
):  # fmt: skip
    """One pass over the neighbour rows: :func:`gradient_correction`, :func:`corrected_strain_rate` and the
    smoothed pressure sum_j p_j W_ij / sum_j W_ij (model Eq. 20, clipped at >= 0), fused (they walk the same rows).

    Matches the three separate kernels (a test checks it).  p : (n,) EOS pressure of the previous
    step [Pa]; p_smooth : (n,) out [Pa]; the other outputs as the separate kernels, for i < n_dest.
    ``hydrostatic``, rho0, (gx, gy): the smoothing of :func:`~wcmps_cli.physics.rheology.smoothed_pressure`.
    Rows of a ``rate_free`` phase (:func:`~wcmps_cli.physics.rheology.skips_rate`) get the identity
    correction and zero rates and p'.  With ``skip_still``, a row with still[i] = 1 keeps its correction and rates
    (its particle and neighbours have not moved since they were computed:
    :func:`~wcmps_cli.physics.bed_mobility.still_rows`) and sums only p', whose pressures change; a row with
    calm[i] = 1 (still, and none of those pressures changed: :func:`~wcmps_cli.physics.bed_mobility.still_rows`)
    takes p' from ``p_last``, where every other row leaves the value it sums (may be empty: not written).
    """
    c = dim / n0
    track = p_last.shape[0] > 0
    for q in prange(n_dest):
        i = interleaved_row(q, n_dest)  # water rows are skipped, grain rows are not: spread both over the threads
        if skips_rate(kind, phase, rate_free, i):
            corr[i, 0], corr[i, 1], corr[i, 2] = 1.0, 0.0, 1.0
            clear_rate_row(i, e_out, gdot_out, spin_out)
            p_smooth[i] = 0.0
            continue
        if skip_still and calm[i] != 0:
            p_smooth[i] = p_last[i]
            continue
        moving = not (skip_still and still[i] != 0)
        rho_i = rho0[phase[i]]
        # A still row sums the rates too and drops them: one loop for every row, so that its p' is the same bit for
        # bit whether the row reuses its rates or not (a restart reuses nothing in its first step).
        mxx, mxy, myy, gxx, gxy, gyx, gyy, sp, sw = rate_and_pressure_sums(
            v, x, kind, phase, p, rho0, rho_i, gx, gy, hydrostatic, nbr, nbr_count, i, re, kernel, period, free_slip
        )
        if moving:
            corr[i, 0], corr[i, 1], corr[i, 2] = _inverse_or_identity(c * mxx, c * mxy, c * myy)
            _corrected_rates(i, gxx, gxy, gyx, gyy, c, corr, e_out, gdot_out, spin_out)
        p_smooth[i] = max(sp / sw, 0.0) if sw > 0.0 else max(p[i], 0.0)
        if track:
            p_last[i] = p_smooth[i]


@njit(cache=True, parallel=True)
def update_elastic_stress(
    strain, spin, tau_y, kind, phase, n_dest, wall_phase, shear_modulus, use_share, share, dt, stress
):
    """Hooke's law in Jaumann rate form, then radial return onto |s| <= tau_y (module docstring) [Pa].

    With ``use_share`` a material row's G is scaled by share[i] = p'_i/p_i, the grains' share of the
    mixture's pressure (model S1d, :func:`grain_load_share`); wall rows keep their G.

    strain : (n, 3) (E_xx, E_xy, E_yy) [1/s]; spin : (n,) W_xy [1/s]; tau_y : (n,) yield stress [Pa];
    shear_modulus : (n_phases,) G [Pa] (0: not elastic, stress set to 0); wall rows use ``wall_phase``;
    dt [s]; stress : (n, 3) in/out, (s_xx, s_xy, s_yy) [Pa] for i < n_dest (gate rows are zeroed).
    """
    for i in prange(n_dest):
        k = phase[i] if kind[i] < N_MATERIAL_KINDS else wall_phase
        g = shear_modulus[k]
        if use_share and kind[i] < N_MATERIAL_KINDS:
            g *= share[i]
        if g <= 0.0 or is_gate(kind[i]):
            stress[i, 0] = 0.0
            stress[i, 1] = 0.0
            stress[i, 2] = 0.0
            continue
        exx = strain[i, 0]
        exy = strain[i, 1]
        eyy = strain[i, 2]
        half_tr = 0.5 * (exx + eyy)
        sxx = stress[i, 0]
        sxy = stress[i, 1]
        syy = stress[i, 2]
        w = spin[i]
        nxx = sxx + dt * (2.0 * g * (exx - half_tr) + 2.0 * w * sxy)
        nyy = syy + dt * (2.0 * g * (eyy - half_tr) - 2.0 * w * sxy)
        nxy = sxy + dt * (2.0 * g * exy + w * (syy - sxx))
        radius = math.sqrt(0.25 * (nxx - nyy) * (nxx - nyy) + nxy * nxy)
        if radius > tau_y[i]:
            f = tau_y[i] / radius
            mean = 0.5 * (nxx + nyy)
            nxx = mean + f * (nxx - mean)
            nyy = mean + f * (nyy - mean)
            nxy = f * nxy
        stress[i, 0] = nxx
        stress[i, 1] = nxy
        stress[i, 2] = nyy


@njit(cache=True, parallel=True)
def grain_load_share(p_eff, kind, phase, grain_share, n_dest, share):
    """share_i <- p'_i / p_i: the grains' share of the mixture's pressure (model S1d) [-].

    In a saturated bed the EOS compresses the grains and the pore water together, but the water's part of
    the load is isotropic and strains no skeleton; Hooke's law of S1 then takes G p'/p, so the skeleton's
    deviatoric stress follows the effective stress (a bed at rest under water below yield, K0 unchanged).
    share : (n,) in: the smoothed total pressure p_i (before the pore water was taken out) [Pa]; out: the
    share, 1 for rows not of a ``grain_share`` sediment phase or with p_i <= 0.  p_eff : (n,) p'_i [Pa].
    """
    for i in prange(n_dest):
        total = share[i]
        if kind[i] == Kind.SEDIMENT and grain_share[phase[i]] != 0 and total > 0.0:
            share[i] = min(p_eff[i] / total, 1.0)
        else:
            share[i] = 1.0


@njit(cache=True, inline="always")
def corrected_divergence(corr, i, axx, axy, bxx, bxy, cyx, cyy):
    """div s = (d s_xx/dx + d s_xy/dy, d s_xy/dx + d s_yy/dy) from the raw gradient sums of s_xx (a), s_xy (b)
    and s_yy (c), each derivative corrected by C_i = corr[i] (model S3), without the d/n0 factor."""
    kxx = corr[i, 0]
    kxy = corr[i, 1]
    kyy = corr[i, 2]
    fx = (axx * kxx + axy * kxy) + (bxx * kxy + bxy * kyy)
    fy = (bxx * kxx + bxy * kxy) + (cyx * kxy + cyy * kyy)
    return fx, fy


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def add_elastic_stress_acceleration(
    stress, x, kind, phase, shear_modulus, rho0, nbr, nbr_count, n_mat, re, kernel, period, n0, dim, corr, acc
):
    """acc_i += (div s)_i / rho_i for elastic material particles (model Eq. 9 on the tensor, corrected) [m/s^2].

    (div s)_a,i = sum_b [C_i d/n0 sum_j (s_ab,j - s_ab,i) r_ij W_ij / |r_ij|^2]_b, with the gradient
    correction C_i of :func:`gradient_correction` (so a surface particle feels the whole stress
    gradient, not half of it); a non-elastic material neighbour (water) counts with s_j = 0 (it
    exerts only its pressure), gate neighbours are left out, wall and ghost rows count with their
    own stress.  acc : (n, 2) in/out for i < n_mat.
    """
    c = dim / n0
    for i in prange(n_mat):
        if shear_modulus[phase[i]] <= 0.0:
            continue
        sxx = stress[i, 0]
        sxy = stress[i, 1]
        syy = stress[i, 2]
        axx = 0.0
        axy = 0.0
        bxx = 0.0
        bxy = 0.0
        cyx = 0.0
        cyy = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            if is_gate(kind[j]):
                continue
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            r2 = dx * dx + dy * dy
            f = weight_r2(r2, re, kernel) / r2  # 0 beyond re: no branch
            jxx, jxy, jyy = neighbour_stress(stress, kind, phase, shear_modulus, j)
            # raw gradients of s_xx, s_xy, s_yy (components x, y)
            axx += (jxx - sxx) * dx * f
            axy += (jxx - sxx) * dy * f
            bxx += (jxy - sxy) * dx * f
            bxy += (jxy - sxy) * dy * f
            cyx += (jyy - syy) * dx * f
            cyy += (jyy - syy) * dy * f
        fx, fy = corrected_divergence(corr, i, axx, axy, bxx, bxy, cyx, cyy)
        s = c / rho0[phase[i]]
        acc[i, 0] += s * fx
        acc[i, 1] += s * fy


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def viscous_and_elastic_acceleration(
    v, stress, x, kind, phase, mu, shear_modulus, rho0, nbr, nbr_count, n_mat, re, kernel, period, n0, lam, dim, nu_art,
    free_slip, mean, corr, held, skip_held, bed_wall, acc,
):  # fmt: skip
    """The direct viscous term (model Eq. 21) and the divergence of the elastic stress (S1c), in one pass.

    acc_i = :func:`~wcmps_cli.physics.rheology.viscous_acceleration_variable` +
    :func:`add_elastic_stress_acceleration` (they walk the same rows; a test checks the match);
    the elastic part only for elastic material particles.  acc : (n, 2) out for i < n_mat.  With ``skip_held``
    the held bed rows (model E4) get 0: the step overwrites them; with ``bed_wall`` the water rows leave the held
    grains out of the viscous sum (the wall function E5 is the bed's shear on them).
    """
    cv = 2.0 * dim / (lam * n0)
    cg = dim / n0
    a = mean[0]
    b = mean[1]
    cc = mean[2]
    sm = mean[3]
    for q in prange(n_mat):
        i = interleaved_row(q, n_mat)  # only the elastic rows sum the stress: spread them over the threads
        if skipped_held_row(held, skip_held, i, acc):
            continue
        rho_i = rho0[phase[i]]
        inv_rho = 1.0 / rho_i
        elastic_i = shear_modulus[phase[i]] > 0.0
        k_wall = 0.0 if free_slip else mu[i]  # a boundary neighbour counts with mu_j = mu_i (no-slip) or not at all
        # one copy of the pair loop for each kind of row: a flag that is a constant inside the loop lets it vectorise
        if elastic_i:
            ax, ay, gxx, gxy, hxx, hxy, kyx, kyy = viscous_pair_sums(
                v, stress, x, kind, phase, mu, shear_modulus, nbr, nbr_count, i, re, kernel, period, nu_art, k_wall,
                rho_i, a, b, cc, sm, True, held, False,
            )  # fmt: skip
        elif bed_wall and kind[i] == Kind.FLUID:
            ax, ay, gxx, gxy, hxx, hxy, kyx, kyy = viscous_pair_sums(
                v, stress, x, kind, phase, mu, shear_modulus, nbr, nbr_count, i, re, kernel, period, nu_art, k_wall,
                rho_i, a, b, cc, sm, False, held, True,
            )  # fmt: skip
        else:
            ax, ay, gxx, gxy, hxx, hxy, kyx, kyy = viscous_pair_sums(
                v, stress, x, kind, phase, mu, shear_modulus, nbr, nbr_count, i, re, kernel, period, nu_art, k_wall,
                rho_i, a, b, cc, sm, False, held, False,
            )  # fmt: skip
        fx = 0.0
        fy = 0.0
        if elastic_i:
            fx, fy = corrected_divergence(corr, i, gxx, gxy, hxx, hxy, kyx, kyy)
        acc[i, 0] = cv * ax + cg * inv_rho * fx
        acc[i, 1] = cv * ay + cg * inv_rho * fy


def numerical_shear_modulus(rho0: float, c0: float, poisson_ratio: float) -> float:
    """G = 3 K (1 - 2 nu) / (2 (1 + nu)) with K = rho0 c0^2 [Pa] (module docstring)."""
    k = rho0 * c0 * c0
    return 3.0 * k * (1.0 - 2.0 * poisson_ratio) / (2.0 * (1.0 + poisson_ratio))
