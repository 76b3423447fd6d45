"""A rigid bed eroded at its surface (model section 6, E1-E4; ``Material.erosion``).

The one-velocity mixture of model section 6 has no seepage: a horizontal gradient of the total
pressure (under the released water of a dam break, at the foot of a wave) acts on the saturated
bed as a body force resisted only by the Drucker-Prager strength, which vanishes at the surface
of a cohesionless bed.  The bed then fails where a real one, drained by its pore water, rests.
Following the sediment models of SPHERA (Manenti et al. 2012) and of Zubeldia et al. (2018), a
bed grain here moves only where the water erodes it:

- E1 (bed surface and water speed): per vertical strip of width dl, the lowest water particle
  and the highest sediment particle below it; the bed surface z_b is that particle + dl/2.
- E2 (Shields number): u* = kappa |u_w - u_b| / ln(30 z / k_s) (rough-wall log law, z the height
  of the water particle above z_b, k_s the roughness), or u* = kappa |U_w - u_b| / ln(11 h / k_s) (the same
  law averaged over the water depth h above z_b: Keulegan 1938, U_w the strip's depth-mean water velocity, or
  the lowest water particle's), theta = rho_w u*^2 / ((rho_g - rho_w) g d).
- E3 (mobile layer): where theta > theta_c, the grains less than delta below z_b are free;
  delta = 10 theta d (the sheet-flow layer of Sumer et al. 1996), at least one spacing dl.
- E4 (rest): every other bed grain slower than the rest speed is held: u = 0, fixed in place,
  its pressure still from the EOS (it bears the water and the grains above like a wall), left
  out of the viscous time step.  A grain moving outside the mobile layer (eroded, in suspension
  above z_b, sliding) keeps moving until it is slower than the rest speed (deposition).

- E8 (a suspension, ``mobile_rheology: suspension``, issue 23 option b): the share f of a free grain's row that
  lies in the mobile layer has lost the bed's Coulomb strength, as sheared, dilated grains do, and flows over the
  still rest of the row: its yield stress is 0 (an elastic stress returns to 0) and its viscosity mu_s / f^2, with
  mu_s Krieger & Dougherty's (1959) mu_w (1 - phi_s/phi_m)^(-2.5 phi_m), phi_m = 0.64 (0.044 Pa s for the PVC
  bed's phi_s = 0.58), in place of the bed's law (:func:`suspend_free_grains`).

The held state is read from the velocity (a held grain has u = 0 exactly), so it needs no
history of its own and a restart stays exact.  The per-strip kernels are serial: they do a few operations per
particle or strip (tens of microseconds at 10^4 particles), less than starting the threads would cost, and they
compile in a fifth of the time of a parallel kernel.

A held bed is most of an eroding scene, and most of it lies where nothing moves: a row whose particle and
neighbours all stood still through this step and the last (:func:`still_rows`) has the neighbour sums of
positions and velocities of the last step, bit for bit, so the step reuses them instead of summing again
(:func:`~wcmps_cli.integrator.stepper.advance`; the results do not change).

References
----------
Manenti, S. et al. (2012) SPH simulation of sediment flushing induced by a rapid water flow.
J. Hydraul. Eng. 138(3):272-284.
Zubeldia, E. H. et al. (2018) Multi-phase SPH model for simulation of erosion and scouring by
means of the Shields and Drucker-Prager criteria. Adv. Water Resour. 117:98-114.
van Rijn, L. C. (1984) Sediment transport, part I: bed load transport. J. Hydraul. Eng.
110(10):1431-1456.
Keulegan, G. H. (1938) Laws of turbulent flow in open channels. J. Res. Natl. Bur. Stand. 21:707-741.
Sumer, B. M. et al. (1996) Velocity and concentration profiles in sheet-flow layer of movable
bed. J. Hydraul. Eng. 122(10):549-558.
Krieger, I. M., Dougherty, T. J. (1959) A mechanism for non-Newtonian flow in suspensions of rigid spheres.
Trans. Soc. Rheol. 3:137-152.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ..codes import Kind
from ..neighbours.cell_list import cell_index
from ..neighbours.periodic import wrapped_cell
from ..operators.rows import interleaved_row

KARMAN = 0.41  # von Karman's constant [-]
SHEET_FLOW = 10.0  # sheet-flow layer thickness delta / (theta d) (Sumer et al. 1996) [-]
SPLASH_HEIGHT = 2.0  # water more than this many spacings above the bed surface does not shear it [-]
# E2's forms (Material.erosion.shear_velocity): the log law at the lowest water particle; over the depth with that
# particle's speed; over the depth with the strip's depth-mean water velocity
SHEAR_VELOCITY_LAWS = {"first_particle": 0, "depth_averaged": 1, "depth_mean": 2}
BED_LOAD_QUANTUM = 0.01  # a column of the bed load moves once its change reaches this many spacings (E7) [-]
# Bed-load laws Phi = a (theta - theta_c)^1.5 as (a, theta_c) (model E7, Material.erosion.bed_load; the sheet law
# of the two-layer model is not of this form: carry_bed_load, law 2)
BED_LOAD_LAWS = {
    "meyer_peter_mueller": (8.0, 0.047),  # Meyer-Peter & Mueller (1948)
    "wong_parker": (3.97, 0.0495),  # Wong & Parker (2006), their re-analysis of the same flume data
    "wilson": (12.0, 0.047),  # Wilson (1966, 1987): sheet flow at high bed shear
}


def dimensionless_grain_size(d: float, rho_g: float, rho_w: float, nu_w: float, g: float) -> float:
    """D* = d ((rho_g/rho_w - 1) g / nu_w^2)^(1/3) [-]; d [m], densities [kg/m^3], nu_w [m^2/s], g [m/s^2]."""
    return d * ((rho_g / rho_w - 1.0) * g / (nu_w * nu_w)) ** (1.0 / 3.0)


def van_rijn_critical_shields(d_star: float) -> float:
    """Critical Shields number theta_c(D*) [-], the Shields curve as fitted by van Rijn (1984), Eq. 2."""
    if d_star <= 4.0:
        return 0.24 / d_star
    if d_star <= 10.0:
        return 0.14 * d_star**-0.64
    if d_star <= 20.0:
        return 0.04 * d_star**-0.10
    if d_star <= 150.0:
        return 0.013 * d_star**0.29
    return 0.055


@njit(cache=True)
def bed_shields_number(
    x, v, kind, phase, dl, erodes, submerged_weight, roughness, depth_law, rho_w, strip_start, strip_order, top,
    theta, pair, shear, depth, speed,
):  # fmt: skip
    """Per vertical strip s: the bed surface z_b = top[s] [m] and its Shields number theta[s] [-] (E1-E2).

    top[s]: the highest sediment particle below the strip's lowest water particle, + dl/2 (-inf: none).
    theta[s] = rho_w u*^2 / W, by depth_law[k] (SHEAR_VELOCITY_LAWS):
    - 0: u* = kappa |u_w - u_b| / max(ln(30 z / k_s), 1), u_w and z the lowest water particle's velocity and
      height above z_b;
    - 1: u* = kappa |u_w - u_b| / max(ln(11 h / k_s), 1) with h the water depth above z_b (the strip's highest
      water particle + dl/2 - z_b, at least dl; the log law averaged over the depth, Keulegan 1938: it does not
      depend on dl where the water moves as a plug);
    - 2: the same with the strip's depth-mean water velocity U_w (the mean over its water particles, which
      stand on a lattice) for u_w: Keulegan's U, also where the water column is sheared;
    0 without water on the bed, with the water more than 2 dl above it, or with a surface grain of a phase
    that does not erode (erodes[k] = 0).
    submerged_weight, roughness, depth_law : (n_phases,) (rho_g - rho_w) g d [Pa], k_s [m] and the form, read
    for the phase of the surface grain.  pair[s] = (lowest water particle, surface grain) or (-1, -1); shear[s] =
    the bed shear stress tau_b = rho_w u*^2 along u_w - u_b [Pa] (for :func:`add_bed_shear`, which puts it on
    that pair); depth[s] = the water's depth h above z_b (the strip's highest water particle + dl/2 - z_b) [m] and
    speed[s] = |u_w - u_b| [m/s], the speed the law took (both 0 without a pair; for the bed load, E7).
    Needs :func:`~wcmps_cli.physics.rheology.bin_strips` first.
    """
    for s in range(strip_start.shape[0] - 1):
        y_w = math.inf
        y_top = -math.inf
        jw = -1
        sum_ux = 0.0  # the strip's water velocity, summed
        sum_uy = 0.0
        n_water = 0
        for q in range(strip_start[s], strip_start[s + 1]):
            j = strip_order[q]
            if kind[j] == Kind.FLUID:
                sum_ux += v[j, 0]
                sum_uy += v[j, 1]
                n_water += 1
                y_top = max(y_top, x[j, 1])
                if x[j, 1] < y_w:
                    y_w = x[j, 1]
                    jw = j
        y_b = -math.inf
        jb = -1
        for q in range(strip_start[s], strip_start[s + 1]):
            j = strip_order[q]
            if kind[j] == Kind.SEDIMENT and y_b < x[j, 1] < y_w:
                y_b = x[j, 1]
                jb = j
        surface = y_b + 0.5 * dl
        th = 0.0
        pair[s, 0] = -1
        pair[s, 1] = -1
        shear[s, 0] = 0.0
        shear[s, 1] = 0.0
        speed[s] = 0.0
        if jw >= 0 and jb >= 0 and erodes[phase[jb]] != 0 and y_w - surface < SPLASH_HEIGHT * dl:
            k = phase[jb]
            if depth_law[k] != 0:
                log_term = math.log(11.0 * max(y_top + 0.5 * dl - surface, dl) / roughness[k])
            else:
                log_term = math.log(30.0 * max(y_w - surface, 0.5 * dl) / roughness[k])
            if depth_law[k] == 2:
                dux = sum_ux / n_water - v[jb, 0]
                duy = sum_uy / n_water - v[jb, 1]
            else:
                dux = v[jw, 0] - v[jb, 0]
                duy = v[jw, 1] - v[jb, 1]
            du = math.hypot(dux, duy)
            speed[s] = du
            u_star = KARMAN * du / max(log_term, 1.0)
            tau_b = rho_w * u_star * u_star
            th = tau_b / submerged_weight[k]
            pair[s, 0] = jw
            pair[s, 1] = jb
            if du > 0.0:
                shear[s, 0] = tau_b * dux / du
                shear[s, 1] = tau_b * duy / du
        top[s] = surface
        theta[s] = th
        depth[s] = y_top + 0.5 * dl - surface if jw >= 0 and jb >= 0 else 0.0


@njit(cache=True, inline="always")
def mobile_layer_depth(theta, theta_c, grain_d, mobile_depth, sheet_coefficient):
    """delta [m]: the mobile layer's depth under a bed surface of Shields number theta (E3), 0 at or below
    theta_c; mobile_depth [m] a set depth or sheet_coefficient [-] times theta d (one of the two is 0)."""
    if not theta > theta_c:
        return 0.0
    return mobile_depth + sheet_coefficient * theta * grain_d


@njit(cache=True, parallel=True)
def hold_resting_bed(x, v, kind, phase, n_mat, lo0, dl, erodes, grain_d, theta_c, mobile_depth, sheet_coefficient,
                     rest_speed, top, theta, held, stood):  # fmt: skip
    """Mark and stop the bed grains that rest (E3-E4): held[i] = 1 and u_i = 0, else held[i] = 0.

    A sediment particle of an eroding phase (erodes[k] = 1) at depth b = z_b - y_i > 0 below the bed
    surface of its strip is free in the mobile layer, theta > theta_c and b < max(delta, dl) with
    delta = mobile_depth[k] + sheet_coefficient[k] theta d [m] (one of the two is 0: a set depth, or 10 for sheet
    flow, Sumer et al. 1996, or 1 / (phi_s tan phi) for the Coulomb depth), and otherwise held once
    slower than rest_speed[k] [m/s].  Particles above the surface (b <= 0: in the water) are free.
    top, theta : (n_strips,) from :func:`bed_shields_number`; lo0 [m] strip origin; dl [m] strip width.
    stood : (n,) int8 out for i < n_mat: 1 for a grain held in this step and the last (held on entry), which has
    neither moved nor had a velocity since the last step (:func:`still_rows`).
    """
    ns = top.shape[0]
    for i in prange(n_mat):  # each particle on its own
        was_held = held[i]
        held[i] = 0
        stood[i] = 0
        k = phase[i]
        if kind[i] != Kind.SEDIMENT or erodes[k] == 0:
            continue
        s = cell_index(x[i, 0], lo0, dl, ns)
        depth = top[s] - x[i, 1]
        if not depth > 0.0:
            continue
        layer = mobile_layer_depth(theta[s], theta_c[k], grain_d[k], mobile_depth[k], sheet_coefficient[k])
        if layer > 0.0 and depth < max(layer, dl):
            continue
        if v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1] < rest_speed[k] * rest_speed[k]:
            held[i] = 1
            stood[i] = was_held
            v[i, 0] = 0.0
            v[i, 1] = 0.0


@njit(cache=True)
def bed_surface_normals(x, kind, n_mat, lo0, dl, period, top, half_width, reach, normal):
    """Interface normals of the bed's surface grains from the shape of the bed, not from its particles [-].

    A sediment particle i in strip s whose bed surface z_b = top[s] (E1, :func:`bed_shields_number`) lies above
    it by less than ``reach`` [m], and which is not above the bed (y_i <= z_b - dl/2: a grain in suspension keeps
    its kernel normal), takes the normal of the least-squares line through the strip tops s - w .. s + w
    (w = ``half_width``, strips with no bed left out; at least three needed, else the kernel normal stays):
    n = (z', -1)/sqrt(1 + z'^2), towards the bed.  The kernel normal of :func:`~wcmps_cli.physics.multiphase.
    interface_normals` follows the particles: over grains jittered by dl/4 and water that fills their gaps it
    tilts by 12 deg rms (dl = 1 cm), and across a held bed that tilt is a particle-scale roughness which took the
    dam-break front from 0.62 to 0.37 of Ritter's distance at 1 s; the line over 2 w + 1 strips tilts by about
    1 deg (docs/numerics.md, "Where the front's momentum goes").  The water's rows are left as they are (a
    cross-phase pair takes the normal of its sediment particle).  period : x period [m] (0: none): the strips wrap.
    """
    ns = top.shape[0]
    for i in range(n_mat):
        if kind[i] != Kind.SEDIMENT:
            continue
        s = cell_index(x[i, 0], lo0, dl, ns)
        z_b = top[s]
        if not (math.isfinite(z_b) and x[i, 1] <= z_b - 0.5 * dl + 1e-9 * dl and z_b - x[i, 1] < reach):
            continue
        sum_o = 0.0
        sum_z = 0.0
        sum_oo = 0.0
        sum_oz = 0.0
        count = 0
        for o in range(-half_width, half_width + 1):
            c = wrapped_cell(s + o, ns, period > 0.0)
            if c < 0 or not math.isfinite(top[c]):
                continue
            sum_o += o
            sum_z += top[c]
            sum_oo += o * o
            sum_oz += o * top[c]
            count += 1
        if count < 3:
            continue
        den = count * sum_oo - sum_o * sum_o
        slope = (count * sum_oz - sum_o * sum_z) / (den * dl)
        norm = math.sqrt(1.0 + slope * slope)
        normal[i, 0] = slope / norm
        normal[i, 1] = -1.0 / norm


@njit(cache=True)
def add_bed_shear(pair, shear, rho0, phase, dl, acc):
    """The water's turbulent shear on the bed surface as a wall function (model E5), into ``acc`` [m/s^2].

    Per strip, the bed shear stress tau_b of :func:`bed_shields_number` acts over the strip's width dl:
    +tau_b / (rho_b dl) on the surface grain, -tau_b / (rho_w dl) on the water particle above it (each
    stands for a dl x dl cell, so the pair's momentum is conserved).  The resolved viscous stress of the
    laminar water, mu_w du/dl, is ~100 times smaller than tau_b for the flows of an erosional dam break.
    """
    for s in range(pair.shape[0]):
        jw = pair[s, 0]
        jb = pair[s, 1]
        if jw < 0:
            continue
        cw = 1.0 / (rho0[phase[jw]] * dl)
        cb = 1.0 / (rho0[phase[jb]] * dl)
        acc[jw, 0] -= cw * shear[s, 0]
        acc[jw, 1] -= cw * shear[s, 1]
        acc[jb, 0] += cb * shear[s, 0]
        acc[jb, 1] += cb * shear[s, 1]


@njit(cache=True)
def carry_bed_load(
    x, v, stress, held, kind, phase, rho0, dl, gx, gy, dt, period, law, rate, coulomb, threshold, slope_factor,
    half_width, pair, theta, shear, top, depth, speed, offset, strip_start, strip_order, load,
):  # fmt: skip
    """The sub-grid bed load of model E7: an Exner balance between strips that moves each strip's bed as a whole.

    1. Per strip s with an eroding surface grain (``pair[s]`` of :func:`bed_shields_number`), the bed-load flux
       along x [m^2/s of bed: the grains' volume over phi_s] of the law of the grain's phase, along the bed shear:
       - law 1, a transport law Phi = a (theta - theta_c)^1.5: q = rate (theta - threshold)^1.5 (1 - h_s / h)_+
         with rate = a sqrt((s - 1) g d^3) / phi_s (Meyer-Peter & Mueller 1948, Wong & Parker 2006, Wilson
         1987) and h_s the depth of law 2's sheet at the same excess;
       - law 2, the equilibrium sheet of the two-layer model (Capart & Young 1998, Fraccarollo & Capart 2002):
         a layer at the bed's concentration, h_s = (theta - theta_c) d / (phi_s tan phi) deep (its Coulomb
         resistance (rho_g - rho_w) g phi_s h_s tan phi balances what tau_b exceeds the critical stress by),
         carried at the water's speed U (``speed``, the one E2 took) times the clear water's share (1 - h_s / h)
         of the depth h above the bed, 0 where the sheet would fill the water: q = h_s (1 - h_s / h)_+ U,
         h_s = coulomb (theta - threshold), coulomb = d / (phi_s tan phi) [m], the threshold the bed's critical
         Shields number.  The two-layer model has no such factor (its sheet carries at U to the front, where
         h -> 0); without it the load stops at the front's edge, the bed rises there in a step, and under the
         supercritical wave that step grows into a mound (docs/numerics.md, "A sub-grid bed load that moves
         whole columns").
       The flux is averaged over the 2 half_width + 1 strips around s that have a bed under water (the
       particle-scale noise of the water's speed is not the flux's).
    2. The flux through the face between two strips is the upwind one, max(q_left, 0) + min(q_right, 0), less
       the bed's gravity on its slope, slope_factor |q| dz_b/dx (slope_factor = 1 / tan(phi), Bagnold 1966); a
       face carries none unless water covers the bed on one side at least (so the load reaches the first dry strip
       ahead of the front, and crosses a strip whose water has lifted off the bed for a moment), nor at the
       domain's ends unless ``period`` > 0.
       Each strip's bed level changes by dz_s = -dt (f_out - f_in) / dl (the Exner equation, phi_s dz_b/dt =
       -dq/dx, over the strip's width dl).
    3. The strip's held grains (its whole column) move up by dz_s together, so they keep their spacing, the bed
       surface moves below the particle scale and the water never meets a step.  ``offset[s]`` [m] (run state)
       holds (the column's moves since its lattice, the change not yet moved): a column moves once its change
       reaches BED_LOAD_QUANTUM dl (a hundredth of a spacing), so that between moves its rows stand still and
       reuse their sums (:func:`still_rows`).  While some strip is half a spacing low (offset <= -dl/2) and
       another half a spacing high (>= dl/2), the lowest grain of the first moves to a spacing below the lowest
       grain of the second, and the offsets change by +-dl: the columns then stand where they stood, so the
       bed's level is unchanged by the exchange (each strip once per step).
    A moved grain is marked not held (``held[j] = 0``), so that the next step does not reuse its neighbour sums
    (:func:`still_rows`); it is held again there, its speed being 0.  Its elastic stress is reset at an
    exchange.  Masses are exact (no particle is made or lost); the grains move without a velocity, so the
    potential energy the moves raise, sum rho_g dl^2 (-g . dx), is returned as a budget line of its own.

    law, rate, coulomb, threshold, slope_factor : (n_phases,); pair, theta, shear, top, depth, speed : per strip from
    :func:`bed_shields_number`; strip_start, strip_order : the strips' particles (:func:`~wcmps_cli.physics.
    rheology.bin_strips`).  ``load`` (n_strips, 2), out: per strip, the flux through its face s + 1/2 [m^2/s of
    bed] and the depth h_s of the sheet it carries [m] (0 where none), for the analysis.  Returns (the potential
    energy raised [J/m], the number of exchanges).
    """
    ns = offset.shape[0]
    closed = period <= 0.0
    q_strip = np.zeros(ns)
    load[:, :] = 0.0
    for s in range(ns):
        jb = pair[s, 1]
        if jb < 0:
            continue
        k = phase[jb]
        excess = theta[s] - threshold[k]
        tau = math.hypot(shear[s, 0], shear[s, 1])
        if law[k] == 0 or excess <= 0.0 or tau <= 0.0:
            continue
        sheet = coulomb[k] * excess  # the depth of the moving layer, h_s [m]
        load[s, 1] = sheet
        clear = max(1.0 - sheet / depth[s], 0.0)  # the clear water's share of the depth, which drives the layer
        if law[k] == 2:
            q = sheet * clear * speed[s]
        else:
            q = rate[k] * excess**1.5 * clear
        q_strip[s] = q * shear[s, 0] / tau
    q = np.zeros(ns)
    for s in range(ns):
        if pair[s, 1] < 0:
            continue
        total = 0.0
        count = 0
        for o in range(-half_width, half_width + 1):
            c = wrapped_cell(s + o, ns, not closed)
            if c >= 0 and pair[c, 1] >= 0:
                total += q_strip[c]
                count += 1
        q[s] = total / count
    dz = np.zeros(ns)
    for s in range(ns):  # face s + 1/2 between strips s and s + 1 (wrapped on a periodic axis)
        right = wrapped_cell(s + 1, ns, not closed)
        if right < 0:
            continue
        jl = pair[s, 1] if pair[s, 1] >= 0 else pair[right, 1]
        if jl < 0 or not (math.isfinite(top[s]) and math.isfinite(top[right])):  # no water on either bed
            continue
        f = max(q[s], 0.0) + min(q[right], 0.0)
        slope = (top[right] - top[s]) / dl
        f -= 0.5 * (abs(q[s]) + abs(q[right])) * slope_factor[phase[jl]] * slope
        load[s, 0] = f
        dz[s] -= dt * f / dl
        dz[right] += dt * f / dl
    lift = 0.0
    for s in range(ns):
        offset[s, 1] += dz[s]
        move = offset[s, 1]
        if abs(move) < BED_LOAD_QUANTUM * dl:
            continue
        offset[s, 0] += move
        offset[s, 1] = 0.0
        for qq in range(strip_start[s], strip_start[s + 1]):
            j = strip_order[qq]
            if kind[j] == Kind.SEDIMENT and held[j] != 0:
                x[j, 1] += move
                held[j] = 0
                lift -= rho0[phase[j]] * dl * dl * gy * move
    half = 0.5 * dl
    used = np.zeros(ns, np.int8)
    exchanges = 0
    while True:
        s_out = -1
        s_in = -1
        low = -half
        high = half
        for s in range(ns):
            if used[s] == 0 and offset[s, 0] <= low:
                low = offset[s, 0]
                s_out = s
            if used[s] == 0 and offset[s, 0] >= high:
                high = offset[s, 0]
                s_in = s
        if s_out < 0 or s_in < 0:
            break
        used[s_out] = 1
        used[s_in] = 1
        j_out = lowest_sediment(x, kind, strip_start, strip_order, s_out)
        j_in = lowest_sediment(x, kind, strip_start, strip_order, s_in)
        if j_out < 0 or j_in < 0:
            continue
        dx0 = x[j_in, 0] - x[j_out, 0]
        dx1 = x[j_in, 1] - dl - x[j_out, 1]
        x[j_out, 0] += dx0
        x[j_out, 1] += dx1
        v[j_out, 0] = 0.0
        v[j_out, 1] = 0.0
        held[j_out] = 0
        for c in range(stress.shape[1]):
            stress[j_out, c] = 0.0
        lift -= rho0[phase[j_out]] * dl * dl * (gx * dx0 + gy * dx1)
        offset[s_out, 0] += dl
        offset[s_in, 0] -= dl
        exchanges += 1
    return lift, exchanges


@njit(cache=True)
def lowest_sediment(x, kind, strip_start, strip_order, s):
    """The lowest sediment particle of strip s (-1: none)."""
    y_low = math.inf
    jl = -1
    for qq in range(strip_start[s], strip_start[s + 1]):
        j = strip_order[qq]
        if kind[j] == Kind.SEDIMENT and x[j, 1] < y_low:
            y_low = x[j, 1]
            jl = j
    return jl


@njit(cache=True, inline="always")
def skipped_held_row(held, skip, i, out):
    """True, with out[i] = 0, for a held row whose acceleration the step overwrites (E4): pair loops skip it.
    held may be empty when skip is False."""
    if skip and held[i] != 0:
        out[i, 0] = 0.0
        out[i, 1] = 0.0
        return True
    return False


@njit(cache=True)
def hold_rows(held, acc, ax, ay, n_mat):
    """acc_i <- (ax, ay) for the held rows i < n_mat [m/s^2]: -g before the prediction, 0 for the pressure."""
    for i in range(n_mat):
        if held[i]:
            acc[i, 0] = ax
            acc[i, 1] = ay


@njit(cache=True, parallel=True)
def still_rows(stood, kept, nbr, nbr_count, n_dest, still, calm):
    """Mark the rows whose neighbour sums the step may reuse, in one scan of the rows (i < n_dest).

    still[i] = 1 where particle i and every particle of its neighbour row stood still.  stood : (n,) int8, 1 for a
    particle at the same place and at rest through this step and the last: a wall or ghost row (set once,
    :func:`stood_still_boundary`), or a grain held in both steps (:func:`hold_resting_bed`; a held grain has
    u = 0 and does not move, :func:`hold_rows`).  Gate rows move.  Such a row's sums over its neighbours of
    anything made of positions, velocities and phases (the number density and <rho>, the gradient correction,
    the velocity gradient) are those of the last step, bit for bit, as long as the row itself was not rebuilt in
    between: the caller checks that.

    calm[i] = 1 where, besides, the last pressure pass kept the pressure of i and of every neighbour (kept : (n,)
    int8, written by the pressure kernel and :func:`keep_ghost_flags`): the row's smoothed pressure (model
    Eq. 20), a sum of those pressures at the same places, is that of the last step too.  still, calm : (n,) int8.
    """
    for q in prange(n_dest):
        i = interleaved_row(q, n_dest)  # rows stored by kind: water rows end at once, bed rows scan their row
        st = stood[i] != 0
        ca = st and kept[i] != 0
        if st:
            for k in range(nbr_count[i]):
                j = nbr[i, k]
                if stood[j] == 0:
                    st = False
                    ca = False
                    break
                if kept[j] == 0:
                    ca = False
        still[i] = 1 if st else 0
        calm[i] = 1 if ca else 0


@njit(cache=True)
def keep_ghost_flags(kept, mirror, first_ghost, steady):
    """kept[g] for the ghosts: a ghost's pressure is its wall row's continued hydrostatically
    (:func:`~wcmps_cli.physics.boundaries.extrapolate_ghost_pressure`), so it is unchanged when its wall row's is
    and gravity is (``steady``: not ramping); a ghost without a wall row always has 0."""
    for k in range(mirror.shape[0]):
        w = mirror[k]
        kept[first_ghost + k] = 1 if w < 0 else (kept[w] if steady else 0)


def stood_still_boundary(kind):
    """The boundary part of the ``stood`` flags of :func:`still_rows`: 1 for wall and ghost rows, 0 for the rest."""
    return ((kind == Kind.WALL) | (kind == Kind.GHOST)).astype(np.int8)


@njit(cache=True, inline="always")
def row_fraction_in_layer(depth, layer, dl):
    """f [-]: the share of a grain's row, depth +- dl/2 below the bed surface [m], that lies above the bottom of a
    mobile layer ``layer`` [m] deep (in the layer, or above the surface); layer / dl for the surface grain (depth
    dl/2), up to 1."""
    return min(max((layer - (depth - 0.5 * dl)) / dl, 0.0), 1.0)


@njit(cache=True, parallel=True)
def suspend_free_grains(x, kind, phase, held, suspension_mu, n_mat, lo0, dl, top, theta, theta_c, grain_d,
                        mobile_depth, sheet_coefficient, mu_eff, tau_y):  # fmt: skip
    """E8: a free (not held) sediment row i < n_mat of a phase with suspension_mu > 0 [Pa s] stands for the bed
    material of its row, whose share f (:func:`row_fraction_in_layer`) in the mobile layer of its strip (E3) has lost
    the bed's Coulomb strength and flows as a suspension of viscosity suspension_mu, while the rest lies still on the
    bed below it.  The two in series, with the particle carrying the row's mean velocity: tau_y = 0 [Pa] and
    mu_eff = min(suspension_mu / f^2, the law's mu_eff), in place of its law's (model Eq. 2-5, S1); f = 0 (a grain
    still moving below the layer) keeps the law.  top, theta :
    (n_strips,) the strips' bed surface [m] and Shields number (E1-E2); held : (n,) int8."""
    ns = top.shape[0]
    for i in prange(n_mat):
        k = phase[i]
        mu = suspension_mu[k]
        if kind[i] != Kind.SEDIMENT or not mu > 0.0 or held[i] != 0:
            continue
        s = cell_index(x[i, 0], lo0, dl, ns)
        layer = mobile_layer_depth(theta[s], theta_c[k], grain_d[k], mobile_depth[k], sheet_coefficient[k])
        f = row_fraction_in_layer(top[s] - x[i, 1], layer, dl)
        if f > 0.0:
            mu_eff[i] = min(mu / (f * f), mu_eff[i])
            tau_y[i] = 0.0
