"""Multi-density water-sediment kernels (model section 6, Eq. 24-26).

Called only when a scene holds more than one reference density
(``StepPlan.multiphase``); a single-phase scene runs the
kernels of :mod:`~wcmps_cli.physics.eos` and :mod:`~wcmps_cli.physics.pressure`
and never calls these.

Discrete forms chosen here (see each kernel):

- EOS reference density: the smoothed density <rho>_i = sum_j rho_j W_ij / sum_j W_ij over
  material neighbours j, for material and wall rows alike (a wall row under the bed takes
  the bed's density, so its ghost rows are extrapolated with the right weight).
- Pressure gradient: the pair-density form
  a_i = -d/n0 sum_j [(p_j - p_i)/rho_ij + (p_i - p_hat_i)/rho_i] r_ij/|r_ij|^2 W_ij,
  rho_ij = (rho_i + rho_j)/2, i.e. -(1/rho_i) grad p with each pressure difference weighted by
  2/(1 + rho_j/rho_i) (1 for a same-phase pair) and Koshizuka's p_min shift unweighted.  For a pair
  straddling the interface, (p_j - p_i) = g int rho dy over the segment,
  so dividing by the mean density of the pair, instead of the particle's own, makes each
  pair term close to g . r_ij on both sides: water next to the bed is not pushed up by the
  steeper pressure gradient of the sediment, nor the sediment pulled down by the water's.
- Artificial viscosity alpha c0 dl only between particles of the same phase: across the
  interface the shear stress is the physical mu_ij of the rheology; the acoustic damping
  term there acts as an unphysical interphase drag (it slowed the dam-break front over a
  rigid bed 2.3 times at dl = 1 cm), just as it is left out against walls.
- Effective pressure for the yield stress: the total pressure minus the hydrostatic
  pore-water pressure of the material column above the particle (dynamic), or the buoyant
  overburden (static).
"""

from __future__ import annotations

import math

from numba import njit, prange

from ..codes import N_MATERIAL_KINDS, Kind, PressureGradient
from ..neighbours.cell_list import cell_index
from ..neighbours.periodic import pair_dx, wrapped_cell
from ..operators.rows import interleaved_row
from ..operators.weights import PAIR_MATH, weight_r2
from .bed_mobility import skipped_held_row
from .eos import GAMMA, tait_pressure
from .pressure import corrected_gradient, kernel_min_pressure
from .rheology import count_above


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def density_and_pressure_multiphase(
    x, kind, phase, nbr, nbr_count, n_dest, re, kernel, period, n0, rho0, c0, beta, clip, still, skip_still, nd,
    rho_ref, p, kept,
):  # fmt: skip
    """n*, the smoothed reference density <rho>_i and the Tait pressure with it (model Eq. 13, section 6).

    n*_i = sum_j W_ij;  <rho>_i = sum_{j material} rho0_j W_ij / sum_{j material} W_ij
    (rho0[phase_i] when no material particle is in the kernel);
    p_i = <rho>_i c0^2/gamma ((n*_i/n0)^gamma - 1), p_i = 0 where n*_i < beta n0.

    Because <rho> varies smoothly across the interface, the pressure has no jump where the
    density does: the same compression gives the same pressure on both sides.

    Parameters
    ----------
    kind, phase : (n,) particle kind and phase
    rho0 : (n_phases,) reference (bulk) density of each phase [kg/m^3]
    c0 : sound speed [m/s]; beta : free-surface threshold [-]; clip : negative pressures set to 0
    still, skip_still : with ``skip_still``, rows with still[i] = 1 keep their outputs (their particle and
    neighbours have not moved since they were computed: :func:`~wcmps_cli.physics.bed_mobility.still_rows`)
    nd : (n,) out, number density [-]; rho_ref : (n,) out, <rho> [kg/m^3]; p : (n,) out [Pa]; all for i < n_dest
    kept : (n,) int8 out, 1 where the row kept its pressure (:func:`~wcmps_cli.physics.bed_mobility.still_rows`);
    may be empty (not written)
    """
    track = kept.shape[0] > 0
    for q in prange(n_dest):
        i = interleaved_row(q, n_dest)  # the still rows are stored together: spread them over the threads
        keep = skip_still and still[i] != 0
        if track:
            kept[i] = 1 if keep else 0
        if keep:
            continue
        s = 0.0
        sw = 0.0
        sr = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            w = weight_r2(dx * dx + dy * dy, re, kernel)
            s += w
            wm = w if kind[j] < N_MATERIAL_KINDS else 0.0  # a select, not a branch
            sw += wm
            sr += rho0[phase[j]] * wm
        nd[i] = s
        r = sr / sw if sw > 0.0 else rho0[phase[i]]
        rho_ref[i] = r
        if s < beta * n0:
            p[i] = 0.0
        else:
            pi = tait_pressure(s / n0, r, c0, GAMMA)
            p[i] = max(pi, 0.0) if clip else pi


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def interface_normals(x, kind, phase, rho0, nbr, nbr_count, n_mat, re, kernel, period, still, skip_still, out):
    """Unit normal of a phase interface, n_i = grad rho / |grad rho| towards the denser phase [-], into ``out``.

    grad rho_i = sum_j (rho0_j - rho0_i) r_ij W_ij / |r_ij|^2 over the material neighbours (the MPS gradient,
    model Eq. 9, of the reference density as a colour function): it is 0 away from an interface, and it follows
    the interface's shape on the kernel's scale r_e, not the particle-scale bumps of a disordered grain surface.
    out : (n, 2), rows i < n_mat written ((0, 0) where no neighbour is of another density); others left 0.
    period : the x period [m] (0: none).  still, skip_still : with ``skip_still``, rows with still[i] = 1 keep their
    normal (their particle and neighbours have not moved since it was computed:
    :func:`~wcmps_cli.physics.bed_mobility.still_rows`).
    """
    for q in prange(n_mat):
        i = interleaved_row(q, n_mat)
        if skip_still and still[i] != 0:
            continue
        rho_i = rho0[phase[i]]
        gx = 0.0
        gy = 0.0
        for k in range(nbr_count[i]):
            j = nbr[i, k]
            d = rho0[phase[j]] - rho_i
            d = d if kind[j] < N_MATERIAL_KINDS else 0.0  # a select, not a branch: the loop vectorises
            dx = pair_dx(x[j, 0], x[i, 0], period)
            dy = x[j, 1] - x[i, 1]
            r2 = dx * dx + dy * dy
            w = d * weight_r2(r2, re, kernel) / r2
            gx += w * dx
            gy += w * dy
        g = math.sqrt(gx * gx + gy * gy)
        out[i, 0] = gx / g if g > 0.0 else 0.0
        out[i, 1] = gy / g if g > 0.0 else 0.0


@njit(cache=True, inline="always")
def interface_offset(normal, rho0, phase, i, j, dx, dy):
    """The pair offset r_ij = (dx, dy) [m] projected on the interface normal of the pair [m], and that normal [-]:
    (px, py, mx, my).  The normal is that of the pair's particle of the denser phase, so that i and j see the same
    one (the pair force stays antisymmetric): the grain's normal of the bed's shape where it is a bed surface grain
    (:func:`~wcmps_cli.physics.bed_mobility.bed_surface_normals`), else its kernel normal
    (:func:`interface_normals`).  r_ij itself, and a zero normal, where the normal vanishes."""
    k = j if rho0[phase[j]] > rho0[phase[i]] else i
    mx = normal[k, 0]
    my = normal[k, 1]
    has = mx != 0.0 or my != 0.0
    s = dx * mx + dy * my
    return (s * mx if has else dx), (s * my if has else dy), mx, my


@njit(cache=True, inline="always")
def pressure_pair_sums(
    p, x, kind, phase, nbr, nbr_count, i, re, kernel, period, rho0, own, normal, project, moments, c
):
    """The pair sums of :func:`pressure_acceleration_multiphase` over the row of i: (sum_j (p_j - p_i) f_ij r_ij w_ij,
    sum_j r_ij w_ij) with w_ij = W_ij / |r_ij|^2, f_ij = 2 / (rho_i + rho_j) across phases and ``own`` otherwise
    [Pa m/kg / m, 1/m].  Branch-free, so that the loop vectorises: a pair outside re has w = 0, and the cross-phase
    factor is computed for every pair and selected.

    With ``project`` (a literal at each call; the smooth phase interface) a pair across phases enters both sums
    with its :func:`interface_offset` (r_ij . n) n: it pushes along the interface normal n only, so a rough grain
    surface is not a roughness to the water.  Its tangential part is then missing from the gradient along the
    interface, which the same-phase pairs alone carry: that component becomes the tangential part of their
    least-squares gradient (:func:`gradient_along_interface`; c = d/n0; their moment t . (c sum_same r r^T w) . t is
    1 on a full stencil, about 1/2 at a flat interface), t the tangent of the cross pairs' mean normal, so that a
    pressure varying along the interface is still seen in full.  Without this renormalisation the projection
    slowed the dam-break wave over a rigid grain bed by 7 % (0.617 -> 0.575 of Ritter at 1 s, dl = 1 cm); with it,
    0.650, and 0.610 over a bed whose surface grains are jittered by dl/4, against 0.325 with the particle form
    (docs/numerics.md; session 11, before the least-squares part).

    With ``moments`` (a literal; not with ``project``) the same loop also returns the kernel's second moment
    M = c sum_j r_ij r_ij w_ij over every neighbour (model M12) and whether a material neighbour of another phase is
    in the row; else zeros and False.  Returned: (gx, gy, ex, ey, m_xx, m_xy, m_yy, mixed)."""
    pi = p[i]
    rho_i = rho0[phase[i]]
    ph_i = phase[i]
    gx = 0.0
    gy = 0.0
    ex = 0.0
    ey = 0.0
    sxx = 0.0  # same-phase pairs: second moment, and their part of the gradient sum
    sxy = 0.0
    syy = 0.0
    sgx = 0.0
    sgy = 0.0
    nbx = 0.0  # cross pairs: the sum of their normals
    nby = 0.0
    mxx = 0.0  # with ``moments``: the second moment over every neighbour, and whether another phase is among them
    mxy = 0.0
    myy = 0.0
    mixed = False
    for k in range(nbr_count[i]):
        j = nbr[i, k]
        dx = pair_dx(x[j, 0], x[i, 0], period)
        dy = x[j, 1] - x[i, 1]
        r2 = dx * dx + dy * dy
        w = weight_r2(r2, re, kernel) / r2
        pj_phase = phase[j]
        cross = 2.0 / (rho_i + rho0[pj_phase])
        across = (kind[j] < N_MATERIAL_KINDS) & (pj_phase != ph_i)
        inv = cross if across else own
        f = (p[j] - pi) * inv * w
        if project:
            px, py, mx, my = interface_offset(normal, rho0, phase, i, j, dx, dy)
            sxx += 0.0 if across else w * dx * dx
            sxy += 0.0 if across else w * dx * dy
            syy += 0.0 if across else w * dy * dy
            sgx += 0.0 if across else f * dx
            sgy += 0.0 if across else f * dy
            nbx += w * mx if across else 0.0
            nby += w * my if across else 0.0
            dx = px if across else dx
            dy = py if across else dy
        elif moments:
            mxx += w * dx * dx
            mxy += w * dx * dy
            myy += w * dy * dy
            mixed = mixed | across
        gx += f * dx
        gy += f * dy
        ex += w * dx
        ey += w * dy
    if project:
        gx, gy = gradient_along_interface(gx, gy, sgx, sgy, c * sxx, c * sxy, c * syy, nbx, nby)
    return gx, gy, ex, ey, c * mxx, c * mxy, c * myy, mixed


MAX_TANGENTIAL_GAIN = 2.5  # the most the same-phase pairs' sum along an interface is scaled up [-]
MIN_NORMAL_MOMENT = 0.2  # the same-phase pairs' normal moment below which no normal gradient is taken out [-]


@njit(cache=True, inline="always")
def gradient_along_interface(gx, gy, sgx, sgy, sxx, sxy, syy, nbx, nby):
    """The pair sum (gx, gy) of an interface row with its component along the interface replaced by the
    same-phase pairs' estimate of the gradient along it [Pa m/kg / m^2, as the sums].

    (sgx, sgy) is the same-phase pairs' part of the sum and (sxx, sxy, syy) their second moment M (c sum r r^T w);
    (nbx, nby) the sum of the cross pairs' normals, whose normal n and tangent t set the frame.  For a linear
    pressure the same-phase sum is M grad p, so with a = t.M.t, b = t.M.n, m = n.M.n and G = (t.s, n.s) of that sum
    the gradient along t is (G_t - (b/m) G_n) / (a - b^2/m): the least-squares gradient's tangential part (model
    section 6, the phase interface).  The term (b/m) G_n takes out what the steep normal gradient (rho g under a
    bed's water) puts into G_t where the row's neighbours are skewed (b != 0, a sheared layer); with b = 0 it is
    G_t / a, the renormalisation of session 11.  The gain is capped at MAX_TANGENTIAL_GAIN, and the normal part is
    taken out only where m >= MIN_NORMAL_MOMENT (a row with its own phase on the normal side too)."""
    nb = math.sqrt(nbx * nbx + nby * nby)
    if nb == 0.0:
        return gx, gy
    tx = -nby / nb
    ty = nbx / nb
    a = tx * tx * sxx + 2.0 * tx * ty * sxy + ty * ty * syy
    b = -ty * tx * sxx + (tx * tx - ty * ty) * sxy + tx * ty * syy  # t.M.n, n = (-ty, tx): the sign of n cancels
    m = ty * ty * sxx - 2.0 * tx * ty * sxy + tx * tx * syy
    g_old = sgx * tx + sgy * ty
    g_n = -sgx * ty + sgy * tx
    g_t = g_old
    if m >= MIN_NORMAL_MOMENT:
        g_t -= b / m * g_n
        a -= b * b / m
    if a <= 0.0:
        return gx, gy
    along = g_t * min(1.0 / a, MAX_TANGENTIAL_GAIN) - g_old  # the new tangential part less the old
    return gx + along * tx, gy + along * ty


@njit(cache=True, parallel=True, fastmath=PAIR_MATH)
def pressure_acceleration_multiphase(
    p, x, kind, phase, nbr, nbr_count, n_mat, re, kernel, period, n0, dim, rho0, form, held, skip_held, normal, smooth,
    correct, out,
):  # fmt: skip
    """a_i = -d/n0 sum_j [(p_j - p_i)/rho_ij + (p_i - p_hat_i)/rho_i] r_ij/|r_ij|^2 W_ij  [m/s^2] (model Eq. 9, 26).

    rho_ij = (rho_i + rho_j)/2 with rho = rho0[phase] of material particles; a boundary
    neighbour counts with rho_j = rho_i (walls are neither phase).  The pressure difference
    carries the pair density ratio of model section 6, (1/rho_ij) = (1/rho_i) 2/(1 + rho_j/rho_i),
    1 for a same-phase pair.  p_hat_i is min(p_i, p_j in the kernel) for ``form`` PressureGradient.MIN
    and p_i for PressureGradient.PLAIN, as in :func:`~wcmps_cli.physics.pressure.pressure_acceleration`;
    Koshizuka's stabilising part (p_i - p_hat_i) keeps the particle's own 1/rho_i, so that it
    still cancels on a symmetric stencil: weighting it by 1/rho_ij too leaves a net force
    (p_i - p_min)/rho_ij-asymmetry at the interface, measured as an 18 % error of a_y = g on a
    two-layer hydrostatic lattice against 0.5 % with this split.  For one phase this is
    exactly the single-phase kernel.  With ``skip_held`` the held bed rows (model E4, ``held``) get 0: the step
    overwrites them.  With ``smooth`` (``numerics.phase_interface: smooth``) a pair across phases pushes along the
    interface normal only: its r_ij is :func:`interface_offset` of ``normal`` (n, 2), so the interface is smooth
    at the particle scale and a grain surface's roughness acts only through the bed-shear law (model E5).
    With ``correct`` a row whose kernel holds one phase (walls aside) and that has no interface normal (a bed
    surface grain has one from the bed's shape) has its pair sum (the (p_j - p_i) part) corrected as in model M12
    (:func:`~wcmps_cli.physics.pressure.corrected_gradient`), the p_min shift added as it is; rows at an interface
    keep the pair forms above.
    """
    c = dim / n0
    re2 = re * re
    use_min = form == PressureGradient.MIN
    for q in prange(n_mat):
        i = interleaved_row(q, n_mat)  # held (skipped) grain rows are stored together: spread them over the threads
        if skipped_held_row(held, skip_held, i, out):
            continue
        # the p_min shift factors out of the sum, (p_i - p_hat)/rho_i sum_j e_j with e_j = r_ij W_ij / |r_ij|^2
        pi = p[i]
        phat = kernel_min_pressure(p, x, nbr, nbr_count, i, re2, period, held, skip_held) if use_min else pi
        rho_i = rho0[phase[i]]
        own = 1.0 / rho_i  # 2 / (rho_i + rho_j) of a boundary neighbour, or of one of i's phase
        # a row with no other phase in its kernel has a zero normal: it takes the loop without the projection
        at_interface = smooth and (normal[i, 0] != 0.0 or normal[i, 1] != 0.0)
        if at_interface:
            gx, gy, ex, ey, mxx, mxy, myy, mixed = pressure_pair_sums(
                p, x, kind, phase, nbr, nbr_count, i, re, kernel, period, rho0, own, normal, True, False, c
            )
        elif correct:  # an interface row keeps its pair forms (its normal says so when smooth)
            gx, gy, ex, ey, mxx, mxy, myy, mixed = pressure_pair_sums(
                p, x, kind, phase, nbr, nbr_count, i, re, kernel, period, rho0, own, normal, False, True, c
            )
            if not mixed:
                gx, gy = corrected_gradient(gx, gy, mxx, mxy, myy)
        else:
            gx, gy, ex, ey, mxx, mxy, myy, mixed = pressure_pair_sums(
                p, x, kind, phase, nbr, nbr_count, i, re, kernel, period, rho0, own, normal, False, False, c
            )
        shift = (pi - phat) / rho_i
        out[i, 0] = -c * (gx + shift * ex)
        out[i, 1] = -c * (gy + shift * ey)


@njit(cache=True, parallel=True)
def subtract_pore_pressure(x, kind, n_dest, lo0, dl, period, rho_pore, g, strip_start, strip_order, p_eff):
    """p'_i <- max(0, p'_i - p_w,i) for sediment particles: the dynamic effective pressure without the pore water.

    p_w,i = rho_pore g (dl #{j material : |x_j - x_i| < dl/2, y_j > y_i} + dl/2) [Pa] is the
    hydrostatic pore-water pressure under the material column above i (water and sediment
    particles alike, each standing for a dl x dl cell, as in
    :func:`~wcmps_cli.physics.rheology.static_pressure`).  In a bed at rest under water,
    p - p_w = (rho_b - rho_pore) g depth-in-bed: the buoyant weight carried by the grain
    contacts.  Hydrostatic pore pressure is an assumption (no excess pore pressure).
    Needs :func:`~wcmps_cli.physics.rheology.bin_strips` first.

    p_eff : (n,) in: smoothed total pressure (Eq. 20) [Pa]; out: effective pressure [Pa], for i < n_dest.
    rho_pore [kg/m^3]; g = |g| [m/s^2]; dl [m]; lo0 [m] strip origin; period : x period [m] (0: none).
    """
    for i in prange(n_dest):
        if kind[i] != Kind.SEDIMENT:
            continue
        count = count_above(x, i, lo0, dl, period, strip_start, strip_order)
        p_eff[i] = max(p_eff[i] - rho_pore * g * dl * (count + 0.5), 0.0)


@njit(cache=True, parallel=True)
def bed_surface_water_pressure(x, kind, p, dl, rho_pore, g, strip_start, strip_order, surface, p_surface):
    """Per vertical strip of width dl: the bed surface and the water's pressure on it (model section 6).

    surface[s] = the highest sediment particle of strip s + dl/2 [m] (-inf without sediment);
    p_surface[s] = the pressure of the lowest water particle above the bed, continued hydrostatically
    down to the surface, p_w + rho_pore g (y_w - surface) [Pa]; 0 for a bed with no water on it (its
    water table is the surface) or whose lowest water particle is more than 2 dl above it (a splash).
    Needs :func:`~wcmps_cli.physics.rheology.bin_strips` first.  p : (n,) EOS pressure [Pa].
    """
    for s in prange(strip_start.shape[0] - 1):
        top = -math.inf
        for q in range(strip_start[s], strip_start[s + 1]):
            j = strip_order[q]
            if kind[j] == Kind.SEDIMENT and x[j, 1] > top:
                top = x[j, 1]
        surf = top + 0.5 * dl
        y_w = math.inf
        p_w = 0.0
        for q in range(strip_start[s], strip_start[s + 1]):
            j = strip_order[q]
            if kind[j] == Kind.FLUID and top < x[j, 1] < y_w:
                y_w = x[j, 1]
                p_w = p[j]
        surface[s] = surf
        p_surface[s] = max(p_w + rho_pore * g * (y_w - surf), 0.0) if y_w < surf + 2.0 * dl else 0.0


@njit(cache=True, parallel=True)
def subtract_water_above(x, kind, n_dest, lo0, dl, rho_pore, g, surface, p_surface, p_eff):
    """p'_i <- max(0, p'_i - p_f,i) with the pore pressure of the water actually above the bed (model section 6).

    p_f,i = p_s + rho_pore g (z_s - y_i) with the bed surface z_s and the water's pressure on it p_s of
    the strip of i (:func:`bed_surface_water_pressure`).  Unlike :func:`subtract_pore_pressure`,
    which counts the material above as if it were all water, this follows the water's own pressure:
    a wave arriving over the bed raises the pore pressure with the total pressure and leaves the
    grain contacts as they were (a drained bed, after SPHERA's mixture model, Amicarelli et al. 2017).

    p_eff : (n,) in: smoothed total pressure, out: effective pressure [Pa] for sediment particles
    i < n_dest.  rho_pore [kg/m^3], g = |g| [m/s^2], lo0 [m] strip origin, dl [m] strip width.
    """
    ns = surface.shape[0]
    for i in prange(n_dest):
        if kind[i] != Kind.SEDIMENT:
            continue
        s = cell_index(x[i, 0], lo0, dl, ns)
        p_eff[i] = max(p_eff[i] - p_surface[s] - rho_pore * g * (surface[s] - x[i, 1]), 0.0)


@njit(cache=True, parallel=True)
def buoyant_overburden(x, kind, phase, n_dest, lo0, dl, period, rho0, rho_pore, g, strip_start, strip_order, out):
    """Static effective pressure of a submerged bed [Pa]:

    p'_i = g dl [sum_{j sediment above} (rho_j - rho_pore) + (rho_i - rho_pore)/2].

    The multiphase form of model Eq. 19: the overburden of the grains above i in its strip
    (|x_j - x_i| < dl/2, y_j > y_i) with their buoyant (submerged) density; water above adds
    nothing to the inter-granular pressure.  Needs :func:`~wcmps_cli.physics.rheology.bin_strips`.

    rho0 : (n_phases,) [kg/m^3]; rho_pore [kg/m^3]; g = |g| [m/s^2]; period : x period [m] (0: none; the strips
    wrap); out : (n,) [Pa] for i < n_dest.
    """
    ns = strip_start.shape[0] - 1
    for i in prange(n_dest):
        xi = x[i, 0]
        yi = x[i, 1]
        s0 = cell_index(xi, lo0, dl, ns)
        acc = 0.5 * (rho0[phase[i]] - rho_pore)
        for ds in range(-1, 2):
            s = wrapped_cell(s0 + ds, ns, period > 0.0)
            if s < 0:
                continue
            for q in range(strip_start[s], strip_start[s + 1]):
                j = strip_order[q]
                if kind[j] == Kind.SEDIMENT and abs(pair_dx(x[j, 0], xi, period)) < 0.5 * dl and x[j, 1] > yi:
                    acc += rho0[phase[j]] - rho_pore
        out[i] = max(g * dl * acc, 0.0)
