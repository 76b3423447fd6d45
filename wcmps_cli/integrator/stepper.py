"""The WC-MPS fractional step (model section 7), looped in compiled code.

:func:`advance` runs steps until the clock reaches ``t_stop``, ``max_steps`` steps
have been taken, or a guard trips; Python regains control only at these
boundaries (output, samples, progress).  Its body is the method's list of
terms, in order; each term reads its entry of the
:class:`~wcmps_cli.integrator.plan.StepPlan` to choose its kernel (a branch per
step, never inside a pair loop), and the kernels themselves
(:mod:`~wcmps_cli.physics`) see only arrays and numbers.

The terms that take the parameter and workspace tuples (``prm``, ``wk``: a few hundred machine words
each) are inlined into :func:`advance` (``inline="always"``): compiled as functions of their own, each
cost about a second of compile time in passing those tuples, for nothing at run time.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ..codes import (
    N_MATERIAL_KINDS,
    N_PRESSURE_KINDS,
    ArtificialViscosity,
    DtStat,
    EffectivePressure,
    Energy,
    Info,
    Kind,
    Momentum,
    PorePressure,
    PressureGradient,
    Status,
    ViscousTerm,
    WallVelocity,
)
from ..neighbours.cell_list import bin_particles, build_neighbour_rows
from ..neighbours.periodic import pair_dx, wrap_x
from ..operators.rows import add_points, copy_points, copy_values
from ..physics.acoustic import (
    add_bulk_viscous_acceleration,
    bulk_viscous_dissipation,
    bulk_viscous_pressure,
    corrected_artificial_viscosity,
    velocity_divergence,
)
from ..physics.bed_mobility import (
    add_bed_shear,
    bed_shields_number,
    bed_surface_normals,
    carry_bed_load,
    hold_resting_bed,
    hold_rows,
    keep_ghost_flags,
    still_rows,
    suspend_free_grains,
)
from ..physics.boundaries import (
    build_mirror_rows,
    extrapolate_ghost_pressure,
    face_noslip_velocity,
    move_gate,
    set_gate_velocity,
    wall_pressure_from_material,
)
from ..physics.collision import apply_collision, collision_velocity
from ..physics.continuity import (
    add_correction_compression,
    carried_density,
    continuity_density,
    pressure_of_density,
)
from ..physics.elasticity import (
    add_elastic_stress_acceleration,
    corrected_strain_rate_and_pressure,
    grain_load_share,
    update_elastic_stress,
    viscous_and_elastic_acceleration,
)
from ..physics.eos import density_and_pressure, hydrostatic_surface_pressure
from ..physics.interphase_drag import drag_acceleration, drag_rates
from ..physics.multiphase import (
    bed_surface_water_pressure,
    buoyant_overburden,
    density_and_pressure_multiphase,
    interface_normals,
    pressure_acceleration_multiphase,
    subtract_pore_pressure,
    subtract_water_above,
)
from ..physics.pressure import (
    pressure_acceleration,
    pressure_over_density_squared,
    symmetric_pressure_acceleration,
)
from ..physics.rheology import (
    bin_strips,
    copy_ghost_rows,
    material_viscosity,
    max_kinematic_viscosity,
    smoothed_pressure,
    static_pressure,
    strain_rate,
    stress_divergence_acceleration,
    viscous_acceleration_variable,
    viscous_stress,
)
from ..physics.shifting import apply_shift, shifting_displacement
from ..physics.viscosity import viscous_acceleration_uniform
from .energy import (
    add_impulse,
    increment_work,
    kinetic_energy_and_momentum,
    pair_shear_work,
    prediction_work,
    share_work,
)
from .implicit_viscosity import implicit_viscous_acceleration


@njit(cache=True)
def advance(x, v, p, stress, kind, phase, wk, prm, plan, clock, t_stop, max_steps):
    """Advance the state in place until t_stop, max_steps or a guard; returns a :class:`~wcmps_cli.codes.Status`.

    A step either completes or leaves the particle arrays untouched (GROW_NEIGHBOURS),
    so the caller can enlarge the neighbour rows and call again.

    Parameters
    ----------
    x, v, p, stress, kind, phase : particle arrays (see :class:`~wcmps_cli.state.ParticleState`)
    wk : :class:`~wcmps_cli.workspace.Workspace`; prm : :class:`~wcmps_cli.params.Params`;
    plan : :class:`~wcmps_cli.integrator.plan.StepPlan`
    clock : float64[3] = (t [s], last dt [s], steps taken)
    """
    n_mat = np.searchsorted(kind, N_MATERIAL_KINDS)
    n_press = np.searchsorted(kind, N_PRESSURE_KINDS)
    # The neighbour build each row-sum pass last ran on (-1: not yet in this call).  With erosion, the rows that
    # stood still reuse their sums of the last step if the pass runs on the same rows (E4, still_rows).
    rates_build = -1
    density_build = -1
    g_last = (math.nan, math.nan)  # gravity at the last pressure pass (ramped): ghost pressures follow it
    for _ in range(max_steps):
        t = clock[0]
        if t >= t_stop:
            return Status.REACHED_STOP
        # 1. neighbours, boundary motion
        if not refresh_neighbours(x, n_press, prm, wk):
            return Status.GROW_NEIGHBOURS
        if plan.erosion:  # resting bed grains stop and are held for this step (E1-E4)
            rho0, dl = prm.eos.rho0, prm.lattice.dl
            ke = kinetic_energy_and_momentum(v, kind, phase, rho0, dl, n_mat, wk.momentum_scratch)
            wk.momentum[Momentum.HOLD] -= wk.momentum_scratch
            bed_mobility_term(x, v, kind, phase, n_mat, n_press, prm, wk)
            wk.energy[Energy.HOLD] += (
                kinetic_energy_and_momentum(v, kind, phase, rho0, dl, n_mat, wk.momentum_scratch) - ke
            )
            wk.momentum[Momentum.HOLD] += wk.momentum_scratch
        umax = max_speed(v, n_mat)
        if not math.isfinite(umax):
            wk.info[Info.PARTICLE] = -1
            return Status.NOT_FINITE
        vb = boundary_velocities(plan, x, v, kind, n_mat, t, prm, wk)
        # 2-3. strain rate, effective pressure, yield stress, mu_eff at r^m; they set the viscous dt limit
        reuse = plan.erosion and wk.builds[0] == rates_build
        nu_max = material_viscosity_term(plan, x, vb, p, kind, phase, n_mat, n_press, reuse, prm, wk)
        rates_build = wk.builds[0]
        dt_limit = stable_dt(plan, umax, nu_max, prm)
        if dt_limit < prm.time_step.dt_floor:
            wk.info[Info.VALUE] = dt_limit
            return Status.DT_COLLAPSE
        dt, lands = step_to(t, t_stop, dt_limit)
        ramp = gravity_ramp(t, prm.forces.ramp)
        gx = ramp * prm.forces.gx
        gy = ramp * prm.forces.gy
        # 4. prediction with the viscous, elastic and body forces
        #    (into x_pred: an overflowing rebuild leaves the state intact)
        viscous_term(plan, vb, x, stress, kind, phase, n_mat, n_press, dt, gx, gy, prm, wk)
        if plan.erosion:
            if plan.bed_shear:  # the water's turbulent shear on the bed surface (E5)
                add_bed_shear(wk.strip_pair, wk.strip_shear, prm.eos.rho0, phase, prm.lattice.dl, wk.acc)
            if plan.interphase_drag:  # the water's drag on the grains in suspension (E6)
                drag_term(x, v, kind, phase, n_mat, prm, wk)
            hold_rows(wk.held, wk.acc, -gx, -gy, n_mat)  # held grains: a_visc = -g, so u* = 0
            if plan.bed_shear:
                wk.energy[Energy.BED_SHEAR] += pair_shear_work(
                    wk.strip_pair, wk.strip_shear, v, wk.acc, gx, gy, dt, kind, phase, prm.eos.rho0, prm.lattice.dl,
                    wk.held, wk.momentum,
                )  # fmt: skip
            if plan.interphase_drag:
                wk.energy[Energy.DRAG] += share_work(
                    v, wk.acc, wk.acc_drag, gx, gy, dt, phase, prm.eos.rho0, prm.lattice.dl, n_mat
                )
                add_impulse(
                    wk.momentum, Momentum.DRAG, wk.acc_drag, dt, kind, phase, prm.eos.rho0, prm.lattice.dl, n_mat
                )
        predict_positions(x, v, wk.acc, gx, gy, dt, n_mat, prm.grid.lo0, prm.grid.period, wk.x_pred)
        if plan.gate:
            move_gate(wk.x_pred, kind, t, dt, prm.gate.t0, prm.gate.vg)
        if not refresh_neighbours(wk.x_pred, n_press, prm, wk):
            return Status.GROW_NEIGHBOURS
        record_dt(dt_limit, umax, prm, wk.dt_stats)  # here: a step retried after GROW_NEIGHBOURS counts once
        w_gravity, w_viscous, w_art = prediction_work(
            v, wk.acc, wk.acc_art, gx, gy, dt, kind, phase, prm.eos.rho0, prm.lattice.dl, n_mat, wk.held, plan.erosion,
            wk.momentum,
        )  # fmt: skip
        wk.energy[Energy.GRAVITY] += w_gravity
        wk.energy[Energy.VISCOUS] += w_viscous
        wk.energy[Energy.ARTIFICIAL] += w_art
        commit_prediction(x, v, wk.x_pred, wk.acc, gx, gy, dt, n_mat)
        # 5. density and pressure at r*
        reuse = plan.erosion and wk.builds[0] == density_build
        steady = gx == g_last[0] and gy == g_last[1]
        pressure_term(plan, x, v, kind, phase, n_mat, n_press, gx, gy, dt, reuse, steady, prm, wk, p)
        density_build = wk.builds[0]
        g_last = (gx, gy)
        # 6. pressure correction (with the bulk viscosity, if any)
        pressure_gradient_term(plan, p, x, kind, phase, n_mat, reuse, prm, wk)  # held rows get 0
        if plan.artificial_viscosity == ArtificialViscosity.BULK:
            bulk_viscosity_term(plan, x, v, kind, phase, n_mat, n_press, dt, prm, wk)
        wk.energy[Energy.PRESSURE] += increment_work(
            v, wk.acc, dt, kind, phase, prm.eos.rho0, prm.lattice.dl, n_mat, wk.momentum, Momentum.PRESSURE
        )
        correct(x, v, wk.acc, dt, n_mat, prm.grid.lo0, prm.grid.period)
        if plan.continuity_density:  # the compression of the correction's displacement; p^{m+1} carries n^{m+1}
            density_update_term(x, phase, n_mat, dt, prm, wk, p)
        if plan.collisions:
            collision_term(plan, x, v, kind, phase, n_mat, dt, prm, wk)
        if plan.shifting:  # positions only: momentum and kinetic energy unchanged (model M8)
            shifting_term(x, phase, n_mat, n_press, dt, prm, wk)
        if plan.bed_load:  # the bed load's Exner balance (E7; positions only)
            bed_load_term(x, v, stress, kind, phase, dt, gx, gy, prm, wk)
        # clock, guards, gate
        clock[0] = t_stop if lands else t + dt
        clock[1] = dt
        clock[2] += 1.0
        wk.energy[Energy.STEPS] += 1.0
        status = check_guards(x, v, kind, wk.nd, n_mat, plan.bed_load, prm, wk.info)
        if status != Status.REACHED_STOP:
            return status
        if plan.gate and gate_has_cleared(x, n_mat, clock[0], prm):
            return Status.GATE_CLEAR
    return Status.STEP_BUDGET


# --------------------------------------------------------------------------- 1. neighbours and boundaries
@njit(cache=True, inline="always")
def rebuild_neighbours(x, n_dest, prm, wk):
    """Bin, build the neighbour rows, remember the build positions. Returns the largest row length."""
    g = prm.grid
    bin_particles(x, g.lo0, g.lo1, g.cell, g.nx, g.ny, wk.cell_start, wk.order)
    worst = build_neighbour_rows(
        x, n_dest, prm.lattice.r_list, g.lo0, g.lo1, g.cell, g.nx, g.ny, g.period, wk.cell_start, wk.order, wk.nbr,
        wk.nbr_count,
    )  # fmt: skip
    if wk.bc_rows.shape[0] > 0:  # face no-slip walls: the material near each boundary particle's mirror point
        w, n_mat = prm.walls, x.shape[0] - wk.bc_face.shape[0]
        worst = max(worst, build_mirror_rows(
            x, n_mat, wk.bc_face, w.lo0, w.lo1, w.hi0, w.hi1, prm.lattice.r_list, g.period, g.lo0,
            g.lo1, g.cell, g.nx, g.ny, wk.cell_start, wk.order, wk.bc_rows, wk.bc_count,
        ))  # fmt: skip
    copy_points(x, wk.x_build, x.shape[0])
    wk.builds[0] += 1
    return worst


@njit(cache=True, inline="always")
def refresh_neighbours(x, n_press, prm, wk):
    """Rebuild the rows if asked (``wk.rebuild``) or stale; False when a row overflowed (rebuild asked again)."""
    if wk.rebuild[0] or list_is_stale(x, prm, wk):
        if rebuild_neighbours(x, n_press, prm, wk) > wk.nbr.shape[1]:
            wk.rebuild[0] = True
            return False
        wk.rebuild[0] = False
    return True


@njit(cache=True, parallel=True)
def _displacement2(x, x_build, period, out):
    """out[i] = |x_i - x_build,i|^2 [m^2], the x offset the minimum image on a periodic axis (period [m] > 0)."""
    for i in prange(x.shape[0]):
        dx = pair_dx(x[i, 0], x_build[i, 0], period)
        dy = x[i, 1] - x_build[i, 1]
        out[i] = dx * dx + dy * dy


@njit(cache=True, inline="always")
def list_is_stale(x, prm, wk):
    """True when some particle has moved more than skin/2 since the list was built."""
    _displacement2(x, wk.x_build, prm.grid.period, wk.scratch)
    half = 0.5 * (prm.lattice.r_list - prm.lattice.re)
    return wk.scratch.max() > half * half


@njit(cache=True, inline="always")
def boundary_velocities(plan, x, v, kind, n_mat, t, prm, wk):
    """Move the gate rows; return the velocities the viscous terms see (model section 4, M2).

    With face no-slip the boundary rows of ``wk.v_bc`` continue u through 0 at the wall
    face; otherwise the particles' own velocities (walls at rest).
    """
    if plan.gate:
        set_gate_velocity(v, kind, t, prm.gate.t0, prm.gate.vg)
    if plan.wall_velocity != WallVelocity.NO_SLIP_FACE:
        return v
    w, lat, g = prm.walls, prm.lattice, prm.grid
    face_noslip_velocity(
        x, v, n_mat, wk.bc_face, wk.bc_depth, w.lo0, w.lo1, w.hi0, w.hi1, lat.re, lat.kernel, g.period, lat.dl,
        wk.bc_rows, wk.bc_count, wk.v_bc,
    )  # fmt: skip
    return wk.v_bc


@njit(cache=True, inline="always")
def bed_mobility_term(x, v, kind, phase, n_mat, n_press, prm, wk):
    """Shields number of each strip's bed surface, then hold the resting bed grains (model section 6, E1-E4);
    mark the rows that stood still through this step and the last (:func:`still_rows`), and those of them whose
    neighbours' pressures did not change either."""
    lat, g, er = prm.lattice, prm.grid, prm.erosion
    bin_strips(x, n_mat, g.lo0, lat.dl, wk.strip_start, wk.strip_order)
    bed_shields_number(
        x, v, kind, phase, lat.dl, er.erodes, er.submerged_weight, er.roughness, er.depth_law, er.rho_w, wk.strip_start,
        wk.strip_order, wk.strip_bed_top, wk.strip_theta, wk.strip_pair, wk.strip_shear, wk.strip_depth,
        wk.strip_speed,
    )  # fmt: skip
    hold_resting_bed(
        x, v, kind, phase, n_mat, g.lo0, lat.dl, er.erodes, er.grain_d, er.theta_c, er.mobile_depth,
        er.sheet_coefficient, er.rest_speed, wk.strip_bed_top, wk.strip_theta, wk.held, wk.stood,
    )  # fmt: skip
    still_rows(wk.stood, wk.kept, wk.nbr, wk.nbr_count, n_press, wk.still, wk.calm)


@njit(cache=True, inline="always")
def bed_load_term(x, v, stress, kind, phase, dt, gx, gy, prm, wk):
    """The sub-grid bed load's flux between the strips of this step's bed, which moves each strip's column of held
    grains up or down as a whole (model E7); the rows are rebuilt at the next step when a grain changed strips."""
    er = prm.erosion
    lift, exchanges = carry_bed_load(
        x, v, stress, wk.held, kind, phase, prm.eos.rho0, prm.lattice.dl, gx, gy, dt, prm.grid.period, er.bed_load_law,
        er.bed_load_rate, er.bed_load_sheet, er.bed_load_threshold, er.bed_load_slope,
        int(math.ceil(prm.lattice.re / prm.lattice.dl)), wk.strip_pair, wk.strip_theta, wk.strip_shear,
        wk.strip_bed_top, wk.strip_depth, wk.strip_speed, wk.bed_offset, wk.strip_start, wk.strip_order, wk.bed_load,
    )  # fmt: skip
    wk.energy[Energy.BED_LOAD] += lift
    if exchanges > 0:
        wk.rebuild[0] = True


# --------------------------------------------------------------------------- 2-3. rheology
@njit(cache=True, inline="always")
def material_viscosity_term(plan, x, v, p, kind, phase, n_mat, n_press, reuse_still, prm, wk):
    """Strain rate, effective pressure, yield stress and mu_eff into ``wk`` (model section 7 steps 2-3).

    ``reuse_still``: the rows marked in ``wk.still`` keep the velocity gradients of the last step, and those marked
    in ``wk.calm`` their smoothed pressure too (see :func:`advance`).

    Returns the largest kinematic viscosity, max mu_eff/rho + nu_art, for the viscous dt limit
    [m^2/s] (0 for the implicit step, which has no such limit); without a rheology the constant bound
    of the params.  The indirect form needs the stress on the wall rows too, and so does an elastic
    material: they evaluate them for i < n_press.
    """
    if not plan.rheology:
        return prm.viscosity.nu_max
    n_dest = n_press if plan.viscous == ViscousTerm.INDIRECT or plan.elastic else n_mat
    lat, rh = prm.lattice, prm.rheology
    free_slip = plan.wall_velocity == WallVelocity.FREE_SLIP
    if plan.elastic:  # one pass: gradient correction (S3), corrected velocity gradient, smoothed pressure (Eq. 20)
        corrected_strain_rate_and_pressure(
            v, x, kind, phase, rh.rate_free, prm.eos.rho0, prm.forces.gx, prm.forces.gy, rh.hydrostatic_smoothing, p,
            wk.nbr, wk.nbr_count, n_dest, lat.re, lat.kernel, prm.grid.period, lat.n0, lat.dim, free_slip, wk.still,
            wk.calm, reuse_still, wk.corr, wk.strain, wk.gdot, wk.spin, wk.p_eff, wk.p_last,
        )  # fmt: skip
    else:
        strain_rate(
            v, x, kind, phase, rh.rate_free, wk.nbr, wk.nbr_count, n_dest, lat.re, lat.kernel, prm.grid.period, lat.n0,
            lat.dim, free_slip, wk.still, reuse_still, wk.strain, wk.gdot, wk.spin,
        )  # fmt: skip
        if plan.effective_pressure == EffectivePressure.DYNAMIC:
            smoothed_pressure(
                p, x, kind, phase, rh.rate_free, prm.eos.rho0, prm.forces.gx, prm.forces.gy, rh.hydrostatic_smoothing,
                wk.nbr, wk.nbr_count, n_dest, lat.re, lat.kernel, prm.grid.period, wk.p_eff,
            )  # fmt: skip
    effective_pressure(plan, x, p, kind, phase, n_mat, n_dest, prm, wk)
    material_viscosity(
        wk.gdot, wk.p_eff, kind, phase, n_dest, rh.wall_phase, rh.law, rh.mu0, rh.flow_index, rh.tau_c,
        rh.friction, rh.pap_m, rh.mu_max, rh.shear_modulus, rh.d_mu, rh.i0, rh.grain_d, rh.rho_s,
        wk.mu_eff, wk.tau_y,
    )  # fmt: skip
    if plan.suspension:  # the free grains as a dense suspension (E8)
        er = prm.erosion
        suspend_free_grains(
            x, kind, phase, wk.held, er.suspension_mu, n_mat, prm.grid.lo0, lat.dl, wk.strip_bed_top, wk.strip_theta,
            er.theta_c, er.grain_d, er.mobile_depth, er.sheet_coefficient, wk.mu_eff, wk.tau_y,
        )  # fmt: skip
    if plan.viscous == ViscousTerm.IMPLICIT:
        return 0.0  # no viscous dt limit to find (stable_dt)
    nu_mat = max_kinematic_viscosity(wk.mu_eff, phase, prm.eos.rho0, n_mat, wk.held, plan.erosion)
    return nu_mat + prm.viscosity.nu_art_max


@njit(cache=True, inline="always")
def effective_pressure(plan, x, p, kind, phase, n_mat, n_dest, prm, wk):
    """p' into ``wk.p_eff`` for i < n_dest (model Eq. 19-20; section 6 for submerged grains).

    The dynamic p' arrives in ``wk.p_eff`` as the smoothed pressure (Eq. 20) of the strain-rate pass;
    here the pore water is taken out of it (several phases), or the static p' replaces it.
    """
    lat, g, rh = prm.lattice, prm.grid, prm.rheology
    if plan.effective_pressure == EffectivePressure.DYNAMIC:
        if plan.multiphase:  # grains carry only the pressure in excess of the pore water's
            if plan.grain_share:  # the total, for the grains' share below
                copy_values(wk.p_eff, wk.grain_share, n_dest)
            if not plan.erosion:  # else bed_mobility_term binned these positions at the start of the step
                bin_strips(x, n_mat, g.lo0, lat.dl, wk.strip_start, wk.strip_order)
            if plan.pore_pressure == PorePressure.WATER_ABOVE:
                bed_surface_water_pressure(
                    x, kind, p, lat.dl, rh.rho_pore, prm.forces.g_abs, wk.strip_start, wk.strip_order,
                    wk.strip_surface, wk.strip_p_surface,
                )  # fmt: skip
                subtract_water_above(
                    x, kind, n_dest, g.lo0, lat.dl, rh.rho_pore, prm.forces.g_abs, wk.strip_surface,
                    wk.strip_p_surface, wk.p_eff,
                )  # fmt: skip
            else:
                subtract_pore_pressure(
                    x, kind, n_dest, g.lo0, lat.dl, g.period, rh.rho_pore, prm.forces.g_abs, wk.strip_start,
                    wk.strip_order, wk.p_eff,
                )  # fmt: skip
            if plan.grain_share:
                grain_load_share(wk.p_eff, kind, phase, rh.grain_share, n_dest, wk.grain_share)
    elif plan.effective_pressure == EffectivePressure.STATIC:
        if not plan.erosion:
            bin_strips(x, n_mat, g.lo0, lat.dl, wk.strip_start, wk.strip_order)
        if plan.multiphase:
            buoyant_overburden(
                x, kind, phase, n_dest, g.lo0, lat.dl, g.period, prm.eos.rho0, rh.rho_pore, prm.forces.g_abs,
                wk.strip_start, wk.strip_order, wk.p_eff,
            )  # fmt: skip
        else:
            static_pressure(
                x, phase, n_dest, g.lo0, lat.dl, g.period, prm.eos.rho0, prm.forces.g_abs, wk.strip_start,
                wk.strip_order, wk.p_eff,
            )  # fmt: skip
    else:
        wk.p_eff[:n_dest] = 0.0


# --------------------------------------------------------------------------- time step
@njit(cache=True)
def max_speed(v, n_mat):
    """max_i |u_i| over material particles [m/s]; NaN if any velocity is NaN."""
    m = 0.0
    for i in range(n_mat):
        s = v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1]
        if not s <= m:  # also catches NaN
            m = s
    return math.sqrt(m)


@njit(cache=True, inline="always")
def stable_dt(plan, umax, nu_max, prm):
    """min(C dl/(c + |u|max), C_v dl^2/nu_max) (model Eq. 14, 30) [s]; nu_max [m^2/s].

    c is the fastest wave speed, c0 or the elastic shear waves (``TimeStep.wave_speed``).

    The viscous limit applies to the explicit viscous terms only (not to the implicit step).
    """
    ts, lat = prm.time_step, prm.lattice
    dt = ts.cfl * lat.dl / (ts.wave_speed + umax)
    explicit = plan.viscous != ViscousTerm.NONE and plan.viscous != ViscousTerm.IMPLICIT
    if explicit and nu_max > 0.0:
        dt = min(dt, ts.viscous_cfl * lat.dl * lat.dl / nu_max)
    return dt


@njit(cache=True)
def step_to(t, t_stop, dt):
    """(dt, lands): land exactly on t_stop without leaving a sliver step behind [s]."""
    remaining = t_stop - t
    if remaining <= dt:
        return remaining, True
    if remaining < 2.0 * dt:
        return 0.5 * remaining, False
    return dt, False


@njit(cache=True, inline="always")
def record_dt(dt, umax, prm, stats):
    """dt_stats += (1 if the viscous limit set dt else 0, dt, 1) (:class:`~wcmps_cli.codes.DtStat`)."""
    if dt < prm.time_step.cfl * prm.lattice.dl / (prm.time_step.wave_speed + umax):
        stats[DtStat.VISCOUS_LIMITED] += 1.0
    stats[DtStat.SUM_DT] += dt
    stats[DtStat.STEPS] += 1.0


@njit(cache=True)
def gravity_ramp(t, t_ramp):
    """Smooth 0 -> 1 factor on gravity over t_ramp [s] (1 when t_ramp = 0).

    Loading a lattice at rest gradually avoids the acoustic ringing of a sudden
    start; used to settle hydrostatic states, never for released flows.
    """
    if t >= t_ramp:
        return 1.0
    return 0.5 * (1.0 - math.cos(math.pi * t / t_ramp))


# --------------------------------------------------------------------------- 4. prediction
@njit(cache=True, inline="always")
def viscous_term(plan, v, x, stress, kind, phase, n_mat, n_press, dt, gx, gy, prm, wk):
    """Viscous acceleration a_visc at r^m into ``wk.acc`` (model Eq. 11, 21-23; M5 for the implicit form).

    v : the velocities of :func:`boundary_velocities`.
    """
    lat, visc, rho0 = prm.lattice, prm.viscosity, prm.eos.rho0
    free_slip = plan.wall_velocity == WallVelocity.FREE_SLIP
    if plan.viscous == ViscousTerm.IMPLICIT:
        implicit_viscous_acceleration(v, x, kind, phase, wk, prm, free_slip, n_mat, dt, gx, gy)
    elif plan.viscous == ViscousTerm.UNIFORM:
        viscous_acceleration_uniform(
            v, x, kind, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period, lat.n0, lat.lam, lat.dim,
            visc.nu, visc.nu_art[0], free_slip, wk.acc,
        )  # fmt: skip
    elif plan.viscous == ViscousTerm.DIRECT and plan.elastic:  # one pass: Eq. 21 and the elastic stress (S1)
        elastic_stress_update(plan, stress, kind, phase, n_press, dt, prm, wk)
        rh = prm.rheology
        viscous_and_elastic_acceleration(
            v, stress, x, kind, phase, wk.mu_eff, rh.shear_modulus, rho0, wk.nbr, wk.nbr_count, n_mat, lat.re,
            lat.kernel, prm.grid.period, lat.n0, lat.lam, lat.dim, visc.nu_art, free_slip, visc.mean, wk.corr, wk.held,
            plan.erosion, plan.bed_shear, wk.acc,
        )  # fmt: skip
    elif plan.viscous == ViscousTerm.DIRECT:
        viscous_acceleration_variable(
            v, x, kind, phase, wk.mu_eff, rho0, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period,
            lat.n0, lat.lam, lat.dim, visc.nu_art, free_slip, visc.mean, wk.held, plan.erosion, plan.bed_shear, wk.acc,
        )  # fmt: skip
    elif plan.viscous == ViscousTerm.INDIRECT:
        viscous_stress(wk.strain, wk.mu_eff, n_press, wk.tau)
        copy_ghost_rows(wk.tau, wk.mirror, n_press)
        stress_divergence_acceleration(
            wk.tau, v, x, kind, phase, rho0, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period, lat.n0,
            lat.lam, lat.dim, visc.nu_art, wk.acc,
        )  # fmt: skip
    else:
        wk.acc[:n_mat] = 0.0
    if plan.elastic and plan.viscous != ViscousTerm.DIRECT:  # the direct form fused it above
        elastic_stress_term(plan, x, stress, kind, phase, n_mat, n_press, dt, prm, wk)
    if plan.artificial_viscosity >= ArtificialViscosity.CORRECTED:  # the noise's damping, in wk.acc_art too
        corrected_artificial_viscosity(
            v, x, kind, phase, wk.strain, wk.spin, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period,
            lat.n0, lat.lam, lat.dim, visc.nu_corrected, wk.held, plan.erosion, wk.acc_art,
        )  # fmt: skip
        add_points(wk.acc_art, wk.acc, n_mat)


@njit(cache=True, inline="always")
def drag_term(x, v, kind, phase, n_mat, prm, wk):
    """The water's drag on the grains in suspension (model E6), added into ``wk.acc`` and kept in ``wk.acc_drag``."""
    lat, er = prm.lattice, prm.erosion
    drag_rates(
        x, v, kind, phase, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, lat.n0, prm.grid.period, prm.grid.lo0,
        lat.dl, wk.strip_bed_top, er.drag, er.grain_d, er.phi, er.rho_w, er.nu_w, wk.drag_rate,
    )  # fmt: skip
    drag_acceleration(
        x, v, kind, phase, prm.eos.rho0, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period,
        wk.drag_rate, wk.acc_drag,
    )  # fmt: skip
    add_points(wk.acc_drag, wk.acc, n_mat)


@njit(cache=True, inline="always")
def elastic_stress_update(plan, stress, kind, phase, n_press, dt, prm, wk):
    """Evolve the elastic stress to t + dt (model S1a-b) for material and wall rows; ghosts copy their row.

    Uses the strain rate, spin and yield stress of :func:`material_viscosity_term` (at r^m).
    """
    rh = prm.rheology
    update_elastic_stress(
        wk.strain, wk.spin, wk.tau_y, kind, phase, n_press, rh.wall_phase, rh.shear_modulus, plan.grain_share,
        wk.grain_share, dt, stress,
    )  # fmt: skip
    copy_ghost_rows(stress, wk.mirror, n_press)


@njit(cache=True, inline="always")
def elastic_stress_term(plan, x, stress, kind, phase, n_mat, n_press, dt, prm, wk):
    """Evolve the elastic stress to t + dt and add its divergence to ``wk.acc`` (model S1).

    With the explicit direct viscous term the two are fused (:func:`viscous_term`); this is the
    form for the other viscous terms (implicit, indirect, uniform).
    """
    lat, rh = prm.lattice, prm.rheology
    elastic_stress_update(plan, stress, kind, phase, n_press, dt, prm, wk)
    add_elastic_stress_acceleration(
        stress, x, kind, phase, rh.shear_modulus, prm.eos.rho0, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel,
        prm.grid.period, lat.n0, lat.dim, wk.corr, wk.acc,
    )  # fmt: skip


@njit(cache=True, parallel=True)
def predict_positions(x, v, acc, gx, gy, dt, n_mat, lo0, period, x_pred):
    """r* = r + dt u*, u* = u + dt (a_visc + g) (model section 7 step 4), into ``x_pred``.

    Boundary rows are copied unchanged; the velocity is committed by :func:`commit_prediction`.  On a periodic x
    axis (period [m] > 0) x* is wrapped into [lo0, lo0 + period).
    """
    for i in prange(x.shape[0]):
        if i < n_mat:
            x_pred[i, 0] = wrap_x(x[i, 0] + dt * (v[i, 0] + dt * (acc[i, 0] + gx)), lo0, period)
            x_pred[i, 1] = x[i, 1] + dt * (v[i, 1] + dt * (acc[i, 1] + gy))
        else:
            x_pred[i, 0] = x[i, 0]
            x_pred[i, 1] = x[i, 1]


@njit(cache=True, parallel=True)
def commit_prediction(x, v, x_pred, acc, gx, gy, dt, n_mat):
    """u <- u*, r <- r* for all particles (boundary rows: the moved gate)."""
    for i in prange(x.shape[0]):
        if i < n_mat:
            v[i, 0] += dt * (acc[i, 0] + gx)
            v[i, 1] += dt * (acc[i, 1] + gy)
        x[i, 0] = x_pred[i, 0]
        x[i, 1] = x_pred[i, 1]


# --------------------------------------------------------------------------- 5-6. pressure and correction
@njit(cache=True, inline="always")
def pressure_term(plan, x, v, kind, phase, n_mat, n_press, gx, gy, dt, reuse_still, steady, prm, wk, p):
    """n* and the EOS pressure at r* for material and wall rows, then the ghost pressures (model Eq. 13, M1).

    ``reuse_still``: the rows marked in ``wk.still`` keep n*, <rho> and p of the last step (see :func:`advance`);
    with erosion ``wk.kept`` marks the rows (ghosts too: ``steady`` when gravity is the last pass's) whose pressure
    did not change.

    Several phases: the Tait pressure uses the smoothed reference density <rho> (model section 6), and
    ghosts continue their wall row with that row's <rho>.
    """
    lat, eos = prm.lattice, prm.eos
    if plan.multiphase:
        density_and_pressure_multiphase(
            x, kind, phase, wk.nbr, wk.nbr_count, n_press, lat.re, lat.kernel, prm.grid.period, lat.n0, eos.rho0,
            eos.c0, eos.beta, eos.clip, wk.still, reuse_still, wk.nd, wk.rho_ref, p, wk.kept,
        )  # fmt: skip
    elif plan.continuity_density:  # material rows: n* = n^m + dt Dn/Dt (M9); wall rows: the summation, as below
        density_and_pressure(
            x, phase, wk.nbr, wk.nbr_count, n_press, lat.re, lat.kernel, prm.grid.period, lat.n0, eos.rho0, eos.c0,
            eos.beta, eos.clip, wk.nd, p, n_mat,
        )  # fmt: skip
        carried_density(p, phase, n_mat, lat.n0, eos.rho0, eos.c0, wk.nd)
        continuity_density(
            x, v, wk.nd, wk.nbr, wk.nbr_count, n_mat, n_press, lat.re, lat.kernel, prm.grid.period, lat.n0,
            eos.diffusion, eos.c0, gx, gy, dt, eos.beta, wk.scratch,
        )  # fmt: skip
        copy_values(wk.scratch, wk.nd, n_mat)
        pressure_of_density(wk.nd, phase, n_mat, lat.n0, eos.rho0, eos.c0, eos.beta, eos.clip, False, p)
    else:
        density_and_pressure(
            x, phase, wk.nbr, wk.nbr_count, n_press, lat.re, lat.kernel, prm.grid.period, lat.n0, eos.rho0, eos.c0,
            eos.beta, eos.clip, wk.nd, p,
        )  # fmt: skip
    if plan.surface_pressure:  # the free-surface rows, before the ghosts continue the wall rows
        hydrostatic_surface_pressure(
            x, kind, phase, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period, lat.n0, eos.beta,
            lat.dl, eos.rho0, eos.surface_weight, gx, gy, wk.nd, p,
        )  # fmt: skip
    if plan.wall_pressure_from_material:
        wall_pressure_from_material(
            p, x, kind, phase, wk.nbr, wk.nbr_count, n_mat, n_press, lat.re, lat.kernel, prm.grid.period, eos.rho0,
            gx, gy, wk.kept,
        )  # fmt: skip
    extrapolate_ghost_pressure(p, x, wk.mirror, n_press, wk.rho_ref, plan.multiphase, eos.rho0[0], gx, gy)
    if plan.erosion:
        keep_ghost_flags(wk.kept, wk.mirror, n_press, steady)


@njit(cache=True, inline="always")
def bulk_viscosity_term(plan, x, v, kind, phase, n_mat, n_press, dt, prm, wk):
    """The bulk viscosity's acceleration, from q = -alpha rho c0 dl div u* at r*, added to ``wk.acc``; its
    dissipation into the energy budget (:mod:`~wcmps_cli.physics.acoustic`)."""
    lat, visc, rho0 = prm.lattice, prm.viscosity, prm.eos.rho0
    velocity_divergence(
        v, x, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period, lat.n1, lat.dim, wk.div_u
    )
    bulk_viscous_pressure(wk.div_u, phase, rho0, visc.nu_bulk, n_mat, wk.q_bulk)
    add_bulk_viscous_acceleration(
        wk.q_bulk, x, kind, phase, rho0, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period, lat.n1,
        lat.dim, wk.held, plan.erosion, wk.acc,
    )  # fmt: skip
    wk.energy[Energy.BULK] -= dt * bulk_viscous_dissipation(wk.div_u, phase, rho0, visc.nu_bulk, lat.dl, n_mat)


@njit(cache=True, inline="always")
def pressure_gradient_term(plan, p, x, kind, phase, n_mat, reuse_still, prm, wk):
    """Pressure acceleration a_p into ``wk.acc`` (model Eq. 9; the pair-density form of section 6).

    ``reuse_still``: the rows marked in ``wk.still`` keep the interface normals of the last step (as the density
    pass at the same positions keeps their n*: :func:`pressure_term`)."""
    lat, eos = prm.lattice, prm.eos
    if plan.multiphase:
        if plan.smooth_interface:  # at r*; the collisions after the correction use them too
            interface_normals(
                x, kind, phase, eos.rho0, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period, wk.still,
                reuse_still, wk.normal,
            )  # fmt: skip
            if plan.erosion:  # the bed's surface grains: the normal of the bed's shape (every row, every step)
                bed_surface_normals(
                    x, kind, n_mat, prm.grid.lo0, lat.dl, prm.grid.period, wk.strip_bed_top,
                    int(math.ceil(lat.re / lat.dl)), lat.re, wk.normal,
                )  # fmt: skip
        pressure_acceleration_multiphase(
            p, x, kind, phase, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period, lat.n0, lat.dim,
            eos.rho0, plan.pressure_gradient, wk.held, plan.erosion, wk.normal, plan.smooth_interface,
            plan.gradient_correction, wk.acc,
        )  # fmt: skip
    elif plan.pressure_gradient == PressureGradient.SYMMETRIC:
        pressure_over_density_squared(p, phase, x.shape[0], eos.rho0, eos.c0, wk.scratch)  # free until the next step
        symmetric_pressure_acceleration(
            wk.scratch, x, phase, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period, lat.n1, lat.dim,
            eos.rho0, wk.acc,
        )  # fmt: skip
    else:
        pressure_acceleration(
            p, x, phase, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period, lat.n0, lat.dim, eos.rho0,
            plan.pressure_gradient, plan.gradient_correction, wk.acc,
        )  # fmt: skip


@njit(cache=True, parallel=True)
def correct(x, v, acc, dt, n_mat, lo0, period):
    """u' = dt a_p; u^{m+1} = u* + u'; r^{m+1} = r* + dt u' (model section 7 step 6); x wrapped into
    [lo0, lo0 + period) on a periodic axis (period [m] > 0)."""
    for i in prange(n_mat):
        du = dt * acc[i, 0]
        dv = dt * acc[i, 1]
        v[i, 0] += du
        v[i, 1] += dv
        x[i, 0] = wrap_x(x[i, 0] + dt * du, lo0, period)
        x[i, 1] += dt * dv


@njit(cache=True, inline="always")
def density_update_term(x, phase, n_mat, dt, prm, wk, p):
    """n^{m+1} = n* + the compression of the correction's displacement dt u' (model M9); p^{m+1} = Tait(n^{m+1})."""
    lat, eos = prm.lattice, prm.eos
    add_correction_compression(x, wk.acc, wk.nd, wk.nbr, wk.nbr_count, n_mat, lat.re, lat.kernel, prm.grid.period, dt)
    pressure_of_density(wk.nd, phase, n_mat, lat.n0, eos.rho0, eos.c0, eos.beta, eos.clip, True, p)


@njit(cache=True, inline="always")
def collision_term(plan, x, v, kind, phase, n_mat, dt, prm, wk):
    """Inelastic collisions of particles closer than the collision distance (model M3); held grains stay put."""
    col = prm.collision
    collision_velocity(  # held rows get 0
        v, x, kind, phase, wk.nbr, wk.nbr_count, n_mat, col.distance, col.restitution, prm.grid.period, prm.eos.rho0,
        wk.held, plan.erosion, wk.normal, plan.smooth_interface, wk.acc,
    )  # fmt: skip
    wk.energy[Energy.COLLISION] += increment_work(
        v, wk.acc, 1.0, kind, phase, prm.eos.rho0, prm.lattice.dl, n_mat, wk.momentum, Momentum.COLLISION
    )
    apply_collision(x, v, wk.acc, dt, n_mat, prm.grid.lo0, prm.grid.period)


@njit(cache=True, inline="always")
def shifting_term(x, phase, n_mat, n_press, dt, prm, wk):
    """Fickian particle shifting of the Newtonian fluids' particles, D = A re (c0/10) dt (model M8)."""
    sh, lat = prm.shifting, prm.lattice
    shifting_displacement(
        x, phase, wk.nd, sh.phases, wk.nbr, wk.nbr_count, n_mat, n_press, lat.re, lat.kernel, prm.grid.period, lat.n0,
        sh.rate * dt, sh.max_shift, sh.surface_ratio, sh.isolated_ratio, wk.acc,
    )  # fmt: skip
    apply_shift(x, wk.acc, n_mat, prm.grid.lo0, prm.grid.period)


# --------------------------------------------------------------------------- guards
@njit(cache=True, inline="always")
def check_guards(x, v, kind, nd, n_mat, bed_load, prm, info):
    """First tripped guard (NOT_FINITE, ESCAPED, DENSITY) or REACHED_STOP; details in ``info``.  Under a bed load
    (E7) the sediment is a held bed whose columns the load moves, squeezing its lowest grains against the floor
    until a column of the opposite offset takes them: its density is not a flow's, so it is not guarded."""
    gd = prm.guards
    lim = 1.0 + gd.max_density_dev
    for i in range(n_mat):
        xi = x[i, 0]
        yi = x[i, 1]
        if not (math.isfinite(xi) and math.isfinite(yi) and math.isfinite(v[i, 0]) and math.isfinite(v[i, 1])):
            info[Info.PARTICLE] = i
            info[Info.X] = xi
            info[Info.Y] = yi
            return Status.NOT_FINITE
        if xi < gd.lo0 or xi > gd.hi0 or yi < gd.lo1 or yi > gd.hi1:
            info[Info.PARTICLE] = i
            info[Info.X] = xi
            info[Info.Y] = yi
            return Status.ESCAPED
        r = nd[i] / prm.lattice.n0
        if r > lim and not (bed_load and kind[i] == Kind.SEDIMENT):
            info[Info.PARTICLE] = i
            info[Info.X] = xi
            info[Info.Y] = yi
            info[Info.VALUE] = r - 1.0
            return Status.DENSITY
    return Status.REACHED_STOP


@njit(cache=True, inline="always")
def gate_has_cleared(x, n_mat, t, prm):
    """True once the gate's lower edge is a neighbour radius above the top of the material."""
    gate = prm.gate
    if t <= gate.t0:
        return False
    top = -np.inf
    for i in range(n_mat):
        top = max(top, x[i, 1])
    return gate.bottom0 + gate.vg * (t - gate.t0) > top + prm.lattice.r_list
