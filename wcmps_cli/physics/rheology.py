"""Viscoplastic rheology of the granular phase (model section 5, Eq. 2-5, 16, 18-23).

Conventions (fixed here, used everywhere):

- strain-rate tensor ``E = (grad u + grad u^T)/2`` from the MPS gradient (Eq. 9);
- its magnitude ``|E| = sqrt(E:E/2)`` and the *shear rate* ``g = 2|E| = sqrt(2 E:E)``.
  For simple shear ``u = (G y, 0)`` this gives ``g = G`` exactly, so every law
  below is written in the engineering shear rate g [1/s] and reads like the
  1-D laws of docs/validation.md section 2: ``|tau| = mu_eff g`` with ``tau = 2 mu_eff E``;
- laws (mu0 = consistency [Pa s^N], N = flow index, tau_y = yield stress [Pa]):

  * Newtonian: ``mu = mu0``;
  * Herschel-Bulkley, bi-viscosity (Eq. 4): ``mu = min(mu_max, tau_y/g + mu0 g^(N-1))``;
  * Herschel-Bulkley-Papanastasiou (Eq. 5):
    ``mu = min(mu_max, tau_y (1 - exp(-m g))/g + mu0 g^(N-1))``, which tends to
    ``m tau_y + mu0`` (N = 1) as g -> 0.

  The ceiling ``mu_max`` applies to every non-Newtonian law: it is the
  bi-viscosity plateau, and for Papanastasiou (and N < 1, whose power-law term
  diverges at g = 0) it bounds the explicit viscous time step dt <= C_v dl^2 rho/mu_max.
- yield stress (Eq. 3): ``tau_y = c cos(phi) + max(p', 0) sin(phi)``, with p' the
  dynamic (Eq. 20, smoothed EOS pressure) or static (Eq. 19, overburden) effective pressure.

The gate exerts no shear on the material in these kernels (its particles are left
out of the strain rate and of div tau, as a free-slip wall): a no-slip gate lifted at
v_g would drag the highly viscous unyielded grains next to it upwards.

Particle-loop kernels write into caller-supplied arrays, allocate nothing and
return None (reductions return their scalar).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ..codes import N_MATERIAL_KINDS, Kind, Law, ViscosityMean
from ..neighbours.cell_list import cell_index
from ..neighbours.periodic import pair_dx, wrapped_cell
from ..operators.rows import interleaved_row
from ..operators.weights import PAIR_MATH, weight_r2
from .bed_mobility import skipped_held_row

# Interaction viscosity mu_ij = (a mu_i^2 + b mu_i mu_j + c mu_j^2) / (s (mu_i + mu_j)); coefficients (a, b, c, s).
# One branch-free formula covers the three means, so the pair loop never branches on configuration.
MEAN_COEFFICIENTS = {
    ViscosityMean.OWN: (1.0, 1.0, 0.0, 1.0),  # mu_i (mu_i + mu_j) / (mu_i + mu_j) = mu_i
    ViscosityMean.ARITHMETIC: (1.0, 2.0, 1.0, 2.0),  # (mu_i + mu_j)^2 / (2 (mu_i + mu_j)) = (mu_i + mu_j)/2
    ViscosityMean.HARMONIC: (0.0, 2.0, 0.0, 1.0),  # 2 mu_i mu_j / (mu_i + mu_j)
}


# --------------------------------------------------------------------------- point functions
@njit(cache=True, inline="always")
def power_law_viscosity(gdot, mu0, n):
    """mu0 g^(N-1) [Pa s] for shear rate g [1/s] >= 0; +inf at g = 0 when N < 1."""
    if gdot > 0.0:
        return mu0 * gdot ** (n - 1.0)
    if n == 1.0:
        return mu0
    return 0.0 if n > 1.0 else math.inf


@njit(cache=True, inline="always")
def plastic_viscosity(gdot, tau_y):
    """tau_y/g [Pa s], the unregularised yield part; +inf at g = 0 for tau_y > 0 (the callers cap it)."""
    if gdot > 0.0:
        return tau_y / gdot
    return math.inf if tau_y > 0.0 else 0.0


@njit(cache=True, inline="always")
def bi_viscosity(gdot, tau_y, mu0, n, mu_max):
    """Herschel-Bulkley with a bi-viscosity cap (model Eq. 4) [Pa s].

    mu = min(mu_max, tau_y/g + mu0 g^(N-1)); the unyielded branch mu_max holds below
    the critical shear rate where the two are equal (g_c = tau_y/(mu_max - mu0) for N = 1).
    gdot = g = 2|E| [1/s], tau_y [Pa], mu0 [Pa s^N], mu_max [Pa s].
    """
    return min(mu_max, plastic_viscosity(gdot, tau_y) + power_law_viscosity(gdot, mu0, n))


@njit(cache=True, inline="always")
def papanastasiou(gdot, tau_y, mu0, n, m, mu_max):
    """Herschel-Bulkley-Papanastasiou (model Eq. 5, Zhu et al. 2005) [Pa s].

    mu = min(mu_max, tau_y (1 - exp(-m g))/g + mu0 g^(N-1)); the yield part tends to
    m tau_y as g -> 0 (evaluated by its series below m g = 1e-8).  m [s].
    """
    mg = m * gdot
    if mg < 1.0e-8:
        plastic = tau_y * m * (1.0 - 0.5 * mg)
    else:
        plastic = -tau_y * math.expm1(-mg) / gdot
    return min(mu_max, plastic + power_law_viscosity(gdot, mu0, n))


@njit(cache=True, inline="always")
def mu_i_excess(gdot, p_eff, d_mu, i0, d, rho_s):
    """(mu(I) - mu_s) p'/g [Pa s]: the rate-dependent part of the mu(I) viscosity (Jop, Forterre & Pouliquen 2006).

    mu(I) = mu_s + (mu_2 - mu_s)/(I0/I + 1), inertial number I = g d/sqrt(p'/rho_s), so the excess
    (mu_2 - mu_s) p' I/((I0 + I) g) = (mu_2 - mu_s) d sqrt(rho_s p')/(I0 + I) stays finite as g -> 0.
    gdot = g [1/s], p_eff [Pa], d_mu = mu_2 - mu_s [-], i0 [-], d grain diameter [m], rho_s grain density [kg/m^3].
    """
    if p_eff <= 0.0:
        return 0.0
    inertial = gdot * d * math.sqrt(rho_s / p_eff)
    return d_mu * d * math.sqrt(rho_s * p_eff) / (i0 + inertial)


@njit(cache=True, inline="always")
def mu_i_viscosity(gdot, tau_y, p_eff, d_mu, i0, d, rho_s, mu_max):
    """Regularised mu(I) viscosity mu = min(mu_max, mu_s p'/g + (mu(I) - mu_s) p'/g) [Pa s], tau_y = mu_s p'."""
    return min(mu_max, plastic_viscosity(gdot, tau_y) + mu_i_excess(gdot, p_eff, d_mu, i0, d, rho_s))


@njit(cache=True, inline="always")
def effective_viscosity(gdot, tau_y, law, mu0, n, m, mu_max):
    """mu_eff [Pa s] of one particle for a Herschel-Bulkley :class:`~wcmps_cli.codes.Law` (Eq. 2-5); NaN for MU_I."""
    if law == Law.NEWTONIAN:
        return mu0
    if law == Law.BI_VISCOSITY:
        return bi_viscosity(gdot, tau_y, mu0, n, mu_max)
    if law == Law.PAPANASTASIOU:
        return papanastasiou(gdot, tau_y, mu0, n, m, mu_max)
    return math.nan  # Law.MU_I needs p': mu_i_viscosity


@njit(cache=True, inline="always")
def yield_stress(p_eff, tau_c, friction):
    """tau_y = c cos(phi) + max(p', 0) f [Pa] (model Eq. 3); tau_c = c cos(phi) [Pa], p' [Pa].

    f = sin(phi) for the Drucker-Prager / Mohr-Coulomb yield of Herschel-Bulkley materials, mu_s for mu(I).
    """
    return tau_c + max(p_eff, 0.0) * friction


@njit(cache=True, inline="always")
def is_gate(k):
    """True for GATE and GATE_GHOST particles (kind code k)."""
    return k == Kind.GATE or k == Kind.GATE_GHOST


@njit(cache=True, inline="always")
def skips_rate(kind, phase, rate_free, i):
    """True for a material row whose phase needs no strain rate nor p' (``Params.rheology.rate_free``)."""
    return kind[i] < N_MATERIAL_KINDS and rate_free[phase[i]] != 0


@njit(cache=True, inline="always")
def clear_rate_row(i, e_out, gdot_out, spin_out):
    """E, |E| and the spin of a skipped row set to 0."""
    e_out[i, 0] = 0.0
    e_out[i, 1] = 0.0
    e_out[i, 2] = 0.0
    gdot_out[i] = 0.0
    spin_out[i] = 0.0


@njit(cache=True, inline="always")
def interaction_viscosity(mi, mj, a, b, c, s):
    """mu_ij = (a mu_i^2 + b mu_i mu_j + c mu_j^2) / (s (mu_i + mu_j)) [Pa s]; 0 if both vanish.

    (a, b, c, s) = MEAN_COEFFICIENTS[:class:`~wcmps_cli.codes.ViscosityMean`] (model Eq. 21).
    """
    den = s * (mi + mj)
    pos = den > 0.0
    q = (a * mi * mi + b * mi * mj + c * mj * mj) / (den if pos else 1.0)  # selects, not branches: loops vectorise
    return q if pos else 0.0


@njit(cache=True, inline="always")
def material_pair_viscosity(mi, mj, same_phase, rho_i, nu_art, a, b, c, s):
    """K_ij = mu_ij + nu_art rho_i within a phase, mu_ij across phases [Pa s].

    The one place that decides where the artificial viscosity acts (docs/numerics.md): it is a
    numerical damping of one fluid, so across a water-sediment interface only the rheology's
    mu_ij couples the phases.  Used by the explicit, indirect and implicit viscous terms alike.
    """
    k = interaction_viscosity(mi, mj, a, b, c, s)
    return k + nu_art * rho_i if same_phase else k


@njit(cache=True, inline="always")
def neighbour_stress(stress, kind, phase, shear_modulus, j):
    """The elastic stress neighbour j contributes to div s [Pa]: its own, or 0 for a non-elastic material (water).

    Loads and selects, no branch, so that pair loops vectorise.  stress : (n, 3); shear_modulus : (n_phases,) [Pa].
    """
    carries = (kind[j] >= N_MATERIAL_KINDS) | (shear_modulus[phase[j]] > 0.0)
    s_xx = stress[j, 0]
    s_xy = stress[j, 1]
    s_yy = stress[j, 2]
    return (s_xx if carries else 0.0), (s_xy if carries else 0.0), (s_yy if carries else 0.0)


@njit(cache=True, inline="always")
def viscous_pair_sums(
    v, stress, x, kind, phase, mu, shear_modulus, nbr, nbr_count, i, re, kernel, period, nu_art, k_wall, rho_i, a, b,
    cc, sm, elastic, held, bed_wall,
):  # fmt: skip
    """The pair sums of the direct viscous term (model Eq. 21) over the row of i: sum_j nu_ij (u_j - u_i) W_ij
    [m^2/s^2] and, with ``elastic``, the raw gradients of the elastic stress s_xx, s_xy, s_yy (model S1c) [Pa/m^2]:
    8 values (the last 6 are 0 without ``elastic``).  nu_art : (n_phases,) the Laplacian artificial viscosity of
    each phase [m^2/s].  With ``bed_wall`` the held bed grains (held[j] = 1, model E4) are left out of the viscous
    sum (not of the elastic one): for a water row under the bed-shear wall function (E5), whose log law is the
    bed's whole shear on the water.

    Branch-free, so that the loop vectorises: every choice is a select, a gate neighbour has W = 0, the pair
    viscosity's division is done for every pair, and ``elastic`` and ``bed_wall`` are literals at each call (held
    is read only with ``bed_wall``).  k_wall: mu_j of a boundary neighbour [Pa s].
    """
    mi = mu[i]
    ph_i = phase[i]
    nu_i = nu_art[ph_i]
    inv_rho = 1.0 / rho_i
    sxx = stress[i, 0]
    sxy = stress[i, 1]
    syy = stress[i, 2]
    ax = 0.0
    ay = 0.0
    gxx = 0.0  # raw gradients of s_xx, s_xy, s_yy (components x, y)
    gxy = 0.0
    hxx = 0.0
    hxy = 0.0
    kyx = 0.0
    kyy = 0.0
    for k in range(nbr_count[i]):
        j = nbr[i, k]
        kj = kind[j]
        dx = pair_dx(x[j, 0], x[i, 0], period)
        dy = x[j, 1] - x[i, 1]
        r2 = dx * dx + dy * dy
        w = weight_r2(r2, re, kernel)
        w = 0.0 if is_gate(kj) else w
        material = kj < N_MATERIAL_KINDS
        ph_j = phase[j]
        k_mat = material_pair_viscosity(mi, mu[j], ph_j == ph_i, rho_i, nu_i, a, b, cc, sm)
        nij = (k_mat if material else k_wall) * inv_rho
        if bed_wall:
            nij = 0.0 if held[j] != 0 else nij
        ax += (v[j, 0] - v[i, 0]) * nij * w
        ay += (v[j, 1] - v[i, 1]) * nij * w
        if elastic:
            f = w / r2
            jxx, jxy, jyy = neighbour_stress(stress, kind, phase, shear_modulus, j)
            gxx += (jxx - sxx) * dx * f
            gxy += (jxx - sxx) * dy * f
            hxx += (jxy - sxy) * dx * f
            hxy += (jxy - sxy) * dy * f
            kyx += (jyy - syy) * dx * f
            kyy += (jyy - syy) * dy * f
    return ax, ay, gxx, gxy, hxx, hxy, kyx, kyy


# --------------------------------------------------------------------------- particle loops
@njit(cache=True, inline="always")
def velocity_gradient_sums(v, x, kind, nbr, nbr_count, i, re, kernel, period, free_slip):
    """(G_xx, G_xy, G_yx, G_yy) = sum_j (u_a,j - u_a,i) r_b W_ij/r_ij^2 over the neighbours of i [1/s].

    The MPS velocity gradient d/n0 G (model Eq. 9); boundary rows count with their velocity unless
    ``free_slip``, gate rows never.  G_xy is the du_x/dy sum, G_yx the du_y/dx sum.
    """
    gxx = 0.0
    gxy = 0.0
    gyx = 0.0
    gyy = 0.0
    for k in range(nbr_count[i]):
        j = nbr[i, k]
        if kind[j] >= N_MATERIAL_KINDS and (free_slip or is_gate(kind[j])):
            continue
        dx = pair_dx(x[j, 0], x[i, 0], period)
        dy = x[j, 1] - x[i, 1]
        r2 = dx * dx + dy * dy
        f = weight_r2(r2, re, kernel) / r2  # 0 beyond re: no branch on it
        du = (v[j, 0] - v[i, 0]) * f
        dv = (v[j, 1] - v[i, 1]) * f
        gxx += du * dx
        gxy += du * dy
        gyx += dv * dx
        gyy += dv * dy
    return gxx, gxy, gyx, gyy


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def strain_rate(
    v, x, kind, phase, rate_free, nbr, nbr_count, n_dest, re, kernel, period, n0, dim, free_slip, still, skip_still,
    e_out, gdot_out, spin_out
):  # fmt: skip
    """Strain-rate tensor from the MPS velocity gradient (model Eq. 9, section 5).

    <grad u>_i = d/n0 sum_j (u_j - u_i) (x) r_ij/|r_ij|^2 W_ij,  E = (grad u + grad u^T)/2,
    g_i = 2|E_i| = sqrt(2 E:E).  Exact for a linear velocity field on a full lattice.
    Wall neighbours enter with their own velocity (no-slip) or are left out (free slip);
    gate neighbours are always left out (module note).

    Parameters
    ----------
    v, x : (n, 2) velocity [m/s], position [m]
    kind, phase : (n,) particle kinds and phases; rate_free : (n_phases,) rows of these phases are skipped
    (left 0: :func:`skips_rate`); nbr, nbr_count : neighbour rows of i < n_dest
    still, skip_still : with ``skip_still``, rows with still[i] = 1 keep their outputs (their particle and
    neighbours have not moved since they were computed: :func:`~wcmps_cli.physics.bed_mobility.still_rows`)
    e_out : (n, 3) out, (E_xx, E_xy, E_yy) [1/s] for i < n_dest
    gdot_out : (n,) out, shear rate g = 2|E| [1/s]
    spin_out : (n,) out, spin W_xy = (du_x/dy - du_y/dx)/2 [1/s] (the Jaumann rate of the elastic stress)
    """
    c = dim / n0
    for q in prange(n_dest):
        i = interleaved_row(q, n_dest)  # skipped and evaluated rows spread over the threads
        if skips_rate(kind, phase, rate_free, i):
            clear_rate_row(i, e_out, gdot_out, spin_out)
            continue
        if skip_still and still[i] != 0:
            continue
        uxx, uxy, uyx, uyy = velocity_gradient_sums(v, x, kind, nbr, nbr_count, i, re, kernel, period, free_slip)
        exx = c * uxx
        eyy = c * uyy
        exy = 0.5 * c * (uxy + uyx)
        e_out[i, 0] = exx
        e_out[i, 1] = exy
        e_out[i, 2] = eyy
        gdot_out[i] = math.sqrt(2.0 * (exx * exx + 2.0 * exy * exy + eyy * eyy))
        spin_out[i] = 0.5 * c * (uxy - uyx)


@njit(cache=True, inline="always")
def smoothing_pair(p, kind, phase, rho0, rho_i, j, dx, dy, gx, gy, w, hydrostatic):
    """(pressure x weight, weight) of neighbour j in the sum of Eq. 20 at i: (p_j W_ij, W_ij) [Pa, -].

    ``hydrostatic``: a material neighbour's pressure carried to i's height along the pair's hydrostatic
    gradient, p_j - rho_ij g.r_ij with rho_ij = (rho_i + rho0_j)/2 [kg/m^3] and r_ij = (dx, dy) = x_j - x_i [m];
    a boundary row counts (0, 0): its pressure, set by the number density of a fixed lattice, is not the
    material's (beside a saturated bed at rest it is 30 % low, docs/numerics.md).
    """
    # arithmetic with 0/1 factors instead of branches, so that pair loops vectorise (exact: x * 1 = x, x - 0 = x)
    shift = 1.0 if hydrostatic else 0.0
    boundary = 0.0 if hydrostatic else 1.0
    pj_at_i = p[j] - shift * (0.5 * (rho_i + rho0[phase[j]])) * (gx * dx + gy * dy)
    ww = w * (1.0 if kind[j] < N_MATERIAL_KINDS else boundary)
    return pj_at_i * ww, ww


@njit(cache=True, parallel=True)
def smoothed_pressure(
    p, x, kind, phase, rate_free, rho0, gx, gy, hydrostatic, nbr, nbr_count, n_dest, re, kernel, period, out
):
    """Dynamic effective pressure p'_i = sum_j p_j W_ij / sum_j W_ij, clipped at >= 0 (model Eq. 20) [Pa].

    p : (n,) EOS pressure of the previous step [Pa] (ghosts hold their extrapolated value);
    out : (n,) for i < n_dest.  A particle without neighbours keeps its own pressure; rows that
    :func:`skips_rate` skips get 0.  ``hydrostatic``: the neighbours' pressures as
    :func:`smoothing_pair` takes them (rho0 : (n_phases,) [kg/m^3], (gx, gy) gravity [m/s^2]).
    """
    for q in prange(n_dest):
        i = interleaved_row(q, n_dest)
        if skips_rate(kind, phase, rate_free, i):
            out[i] = 0.0
            continue
        rho_i = rho0[phase[i]]
        sp = 0.0
        sw = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            w = weight_r2(dx * dx + dy * dy, re, kernel)
            pw, ww = smoothing_pair(p, kind, phase, rho0, rho_i, j, dx, dy, gx, gy, w, hydrostatic)
            sp += pw
            sw += ww
        out[i] = max(sp / sw, 0.0) if sw > 0.0 else max(p[i], 0.0)


@njit(cache=True)
def bin_strips(x, n_mat, lo0, dl, strip_start, strip_order):
    """Counting sort of material particles into vertical strips of width dl [m] starting at lo0 [m].

    strip_start : (n_strips + 1,) int32 out; strip s holds strip_order[strip_start[s]:strip_start[s+1]].
    strip_order : (>= n_mat,) int32 out.
    """
    ns = strip_start.shape[0] - 1
    strip_start[:] = 0
    for i in range(n_mat):
        s = cell_index(x[i, 0], lo0, dl, ns)
        strip_start[s + 1] += 1
    for s in range(ns):
        strip_start[s + 1] += strip_start[s]
    for i in range(n_mat):  # place, advancing strip_start[s] as a fill pointer ...
        s = cell_index(x[i, 0], lo0, dl, ns)
        strip_order[strip_start[s]] = i
        strip_start[s] += 1
    for s in range(ns, 0, -1):  # ... then shift the pointers back to the strip starts
        strip_start[s] = strip_start[s - 1]
    strip_start[0] = 0


@njit(cache=True, inline="always")
def count_above(x, i, lo0, dl, period, strip_start, strip_order):
    """Binned particles j in the strip |x_j - x_i| < dl/2 above particle i (its overburden in rows) [-].

    strip_start, strip_order : the vertical strips of :func:`bin_strips` (width dl, origin lo0 [m]); period : x
    period [m] (0: none; else the strips wrap).
    """
    ns = strip_start.shape[0] - 1
    xi = x[i, 0]
    yi = x[i, 1]
    s0 = cell_index(xi, lo0, dl, ns)
    count = 0
    for ds in range(-1, 2):
        s = wrapped_cell(s0 + ds, ns, period > 0.0)
        if s < 0:
            continue
        for q in range(strip_start[s], strip_start[s + 1]):
            j = strip_order[q]
            if abs(pair_dx(x[j, 0], xi, period)) < 0.5 * dl and x[j, 1] > yi:
                count += 1
    return count


@njit(cache=True, parallel=True)
def static_pressure(x, phase, n_dest, lo0, dl, period, rho0, g, strip_start, strip_order, out):
    """Static effective pressure p'_i = rho_b g h_i (model Eq. 19) [Pa].

    h_i is the depth of granular material above particle i in a vertical strip one
    spacing wide: h_i = dl #{j material : |x_j - x_i| < dl/2, y_j > y_i} + dl/2, each
    particle standing for a dl x dl cell.  Two choices differ from Eq. 19 as written:
    the strip is dl wide, not 2 dl (|x_j - x_i| < dl puts the neighbour columns of the
    initial lattice exactly on the strip edge, so the count would be 1 or 3 columns by
    rounding), and the depth counts the material above (its overburden) instead of
    locating the surface where the strip's volume fraction drops below 0.5; the two
    agree for a compact column and the count is not fooled by gaps.  Exact on a lattice.
    Needs :func:`bin_strips` first.

    rho0 : (n_phases,) bulk density rho_b [kg/m^3]; g = |g| [m/s^2]; period : x period [m] (0: none);
    out : (n,) [Pa] for i < n_dest.
    """
    for i in prange(n_dest):
        out[i] = rho0[phase[i]] * g * dl * (count_above(x, i, lo0, dl, period, strip_start, strip_order) + 0.5)


@njit(cache=True, parallel=True)
def material_viscosity(
    gdot, p_eff, kind, phase, n_dest, wall_phase, law, mu0, flow_index, tau_c, friction, pap_m, mu_max, shear_modulus,
    d_mu, i0, grain_d, rho_s, mu_out, tau_y_out,
):  # fmt: skip
    """Yield stress and effective viscosity of each particle from the law of its phase (model Eq. 2-5, S1-S3).

    tau_y_i = tau_c + max(p'_i, 0) f with f = sin(phi) (Herschel-Bulkley, Drucker-Prager) or mu_s (mu(I)).
    A viscoplastic phase (shear_modulus 0) gets the regularised viscosity of its law; an
    elastic-viscoplastic phase (shear_modulus > 0), whose yield stress is carried by the elastic
    stress (:mod:`~wcmps_cli.physics.elasticity`), gets only the rate-dependent part:
    mu0 g^(N-1) (Herschel-Bulkley) or (mu(I) - mu_s) p'/g (mu(I)), capped at mu_max.
    Wall rows (kind >= N_MATERIAL_KINDS) take the tables of ``wall_phase``.

    Parameters
    ----------
    gdot : (n,) shear rate 2|E| [1/s]; p_eff : (n,) effective pressure p' [Pa]; kind, phase : (n,)
    law, mu0, flow_index, tau_c, friction, pap_m, mu_max, shear_modulus, d_mu, i0, grain_d, rho_s :
        (n_phases,) tables: Law code, consistency [Pa s^N], N [-], c cos(phi) [Pa], f [-], m [s], cap [Pa s],
        G [Pa], mu_2 - mu_s [-], I0 [-], grain diameter [m], grain density [kg/m^3]
    mu_out : (n,) out, effective dynamic viscosity [Pa s]; tau_y_out : (n,) out, yield stress [Pa]; for i < n_dest
    """
    for i in prange(n_dest):
        k = phase[i] if kind[i] < N_MATERIAL_KINDS else wall_phase
        pe = p_eff[i]
        tau_y = yield_stress(pe, tau_c[k], friction[k])
        tau_y_out[i] = tau_y
        g = gdot[i]
        if shear_modulus[k] > 0.0:
            if law[k] == Law.MU_I:
                mu_out[i] = min(mu_max[k], mu_i_excess(g, pe, d_mu[k], i0[k], grain_d[k], rho_s[k]))
            else:
                mu_out[i] = min(mu_max[k], power_law_viscosity(g, mu0[k], flow_index[k]))
        elif law[k] == Law.MU_I:
            mu_out[i] = mu_i_viscosity(g, tau_y, pe, d_mu[k], i0[k], grain_d[k], rho_s[k], mu_max[k])
        else:
            mu_out[i] = effective_viscosity(g, tau_y, law[k], mu0[k], flow_index[k], pap_m[k], mu_max[k])


@njit(cache=True)
def max_kinematic_viscosity(mu, phase, rho0, n_mat, held, skip_held):
    """max_i mu_i / rho0[phase_i] over material particles [m^2/s] (for the viscous dt limit).

    skip_held: leave out the rows with held[i] = 1 (resting bed grains, which do not move; model E4).
    """
    m = 0.0
    for i in range(n_mat):
        if skip_held and held[i]:
            continue
        m = max(m, mu[i] / rho0[phase[i]])
    return m


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def viscous_acceleration_variable(
    v, x, kind, phase, mu, rho0, nbr, nbr_count, n_mat, re, kernel, period, n0, lam, dim, nu_art, free_slip, mean, held,
    skip_held, bed_wall, out
):  # fmt: skip
    """Direct shear-stress divergence with per-particle viscosity (model Eq. 21) [m/s^2].

    a_i = 2d/(lambda n0 rho_i) sum_j mu_ij (u_j - u_i) W_ij
          + 2d/(lambda n0) nu_art[phase_i] sum_{j same phase} (u_j - u_i) W_ij

    mu_ij = :func:`interaction_viscosity` (own / arithmetic / harmonic; ``mean`` = its 4
    coefficients).  Boundary neighbours have no rheology of their own and count with
    mu_j = mu_i (wall friction with the particle's own viscosity, no-slip) or are left
    out (free slip); gate neighbours are always left out.  nu_art : (n_phases,) [m^2/s] is the artificial viscosity of
    :func:`~wcmps_cli.physics.viscosity.viscous_acceleration_uniform`; it acts only between
    particles of the same phase, so that across a water-sediment interface the momentum
    exchange is the rheology's mu_ij alone (in a one-phase scene: every material pair).

    mu : (n,) effective viscosity [Pa s]; rho0 : (n_phases,) [kg/m^3]; out : (n, 2) for i < n_mat.  With
    ``skip_held`` the held bed rows (model E4) get 0: the step overwrites them.  With ``bed_wall`` (the bed-shear
    wall function, E5, is on) the water rows leave the held grains out: the wall function is the bed's shear on
    the water, and the resolved viscous flux into a held bed would count it a second time (docs/numerics.md,
    "The wall function is the bed's whole shear").
    """
    c = 2.0 * dim / (lam * n0)
    a = mean[0]
    b = mean[1]
    cc = mean[2]
    s = mean[3]
    for q in prange(n_mat):
        i = interleaved_row(q, n_mat)
        if skipped_held_row(held, skip_held, i, out):
            continue
        rho_i = rho0[phase[i]]
        k_wall = 0.0 if free_slip else mu[i]  # a boundary neighbour counts with mu_j = mu_i (no-slip) or not at all
        # v and rho0 stand in for the stress and the shear moduli, which a non-elastic sum never reads
        if bed_wall and kind[i] == Kind.FLUID:
            ax, ay, _, _, _, _, _, _ = viscous_pair_sums(
                v, v, x, kind, phase, mu, rho0, nbr, nbr_count, i, re, kernel, period, nu_art, k_wall, rho_i, a, b,
                cc, s, False, held, True,
            )  # fmt: skip
        else:
            ax, ay, _, _, _, _, _, _ = viscous_pair_sums(
                v, v, x, kind, phase, mu, rho0, nbr, nbr_count, i, re, kernel, period, nu_art, k_wall, rho_i, a, b,
                cc, s, False, held, False,
            )  # fmt: skip
        out[i, 0] = c * ax
        out[i, 1] = c * ay


@njit(cache=True, parallel=True)
def viscous_stress(e, mu, n_dest, out):
    """tau_i = 2 mu_i E_i [Pa] (model section 5). e : (n, 3) (E_xx, E_xy, E_yy) [1/s]; out : (n, 3)."""
    for i in prange(n_dest):
        f = 2.0 * mu[i]
        out[i, 0] = f * e[i, 0]
        out[i, 1] = f * e[i, 1]
        out[i, 2] = f * e[i, 2]


@njit(cache=True, parallel=True)
def copy_ghost_rows(a, mirror, first_ghost):
    """a[g] = a[mirror[g - first_ghost]] for every ghost g (rows of any width)."""
    for k in prange(mirror.shape[0]):
        w = mirror[k]
        for c in range(a.shape[1]):
            a[first_ghost + k, c] = a[w, c] if w >= 0 else 0.0


@njit(cache=True, parallel=True)
def stress_divergence_acceleration(
    tau, v, x, kind, phase, rho0, nbr, nbr_count, n_mat, re, kernel, period, n0, lam, dim, nu_art, out
):
    """Indirect shear-stress divergence (model Eq. 22-23) [m/s^2].

    (div tau)_i = d/n0 sum_j [(tau_j - tau_i) . r_ij] / |r_ij|^2 W_ij, i.e. the MPS gradient
    (Eq. 9) applied to tau = 2 mu E, which was itself built with Eq. 9: two approximations.
    a_i = (div tau)_i / rho_i + 2d/(lambda n0) nu_art sum_{j same phase} (u_j - u_i) W_ij, the
    artificial term being the same as in the direct form so the two forms differ only in div tau.
    Boundary rows must hold their stress (wall rows computed, ghosts copied from their wall row);
    gate neighbours are left out.

    tau : (n, 3) (tau_xx, tau_xy, tau_yy) [Pa]; nu_art : (n_phases,) [m^2/s]; out : (n, 2) for i < n_mat.
    """
    cg = dim / n0
    for i in prange(n_mat):
        cl = 2.0 * dim / (lam * n0) * nu_art[phase[i]]
        fx = 0.0
        fy = 0.0
        lx = 0.0
        ly = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            if is_gate(kind[j]):
                continue
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            r2 = dx * dx + dy * dy
            w = weight_r2(r2, re, kernel)  # 0 beyond re: no branch on it
            f = w / r2
            fx += ((tau[j, 0] - tau[i, 0]) * dx + (tau[j, 1] - tau[i, 1]) * dy) * f
            fy += ((tau[j, 1] - tau[i, 1]) * dx + (tau[j, 2] - tau[i, 2]) * dy) * f
            if kind[j] < N_MATERIAL_KINDS and phase[j] == phase[i]:  # as in material_pair_viscosity
                lx += (v[j, 0] - v[i, 0]) * w
                ly += (v[j, 1] - v[i, 1]) * w
        inv_rho = 1.0 / rho0[phase[i]]
        out[i, 0] = cg * fx * inv_rho + cl * lx
        out[i, 1] = cg * fy * inv_rho + cl * ly


def mean_coefficients(mean: ViscosityMean) -> np.ndarray:
    """The (a, b, c, s) array of :func:`interaction_viscosity` for a :class:`~wcmps_cli.codes.ViscosityMean`."""
    return np.array(MEAN_COEFFICIENTS[mean], dtype=np.float64)
