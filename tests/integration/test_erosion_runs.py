"""A rigid bed eroded at its surface (model section 6, E1-E4) in runs: the bed ahead of the water and under still
water rests, masses are exact, a restart is bit-identical."""

from __future__ import annotations

import numpy as np
import pytest

from wcmps_cli.codes import Kind
from wcmps_cli.config import load_case
from wcmps_cli.runner import Run, frame_data

from ..helpers import EROSIONAL, PARTICLE_BED, TWO_LAYER, run_and_resume

pytestmark = [pytest.mark.integration, pytest.mark.slow]

ERODES = "materials.pvc_bed.erosion={grain_diameter: 0.0035}"


def test_the_bed_ahead_of_the_water_rests_and_only_its_surface_is_eroded():
    """Erosional dam break with its grains moving as particles (erosion with the bed shear, E1-E5; the case ships
    with the bed load E7 since session 20) at dl = 1 cm to 0.25 s (the wave has run ~0.23 m past the gate).

    Bound from issue 12: sediment more than 2 dl ahead of the leading water stays within 0.5 dl of its start
    (without erosion this case moves 7 % of it by more than dl/2 by t = 1 s, up to 0.9 dl).  Under the wave only a
    surface layer moves: the bottom two rows, 3-5 dl below the bed top, stay within 0.1 dl of their start (where
    the water leaves the gate fast, theta ~ 1-3, the sheet-flow layer 10 theta d reaches the floor: measured
    0.06 dl there), and at rest ahead of the wave.
    """
    case = load_case(
        EROSIONAL, ["numerics.dl=0.01", "numerics.end_time=0.25", "analysis.profile_times=[0.25]", PARTICLE_BED]
    )
    run = Run(case)
    x0 = run.sim.state.x.copy()
    pid0 = run.sim.state.pid.copy()
    run.run()
    m = run.metrics()
    assert m["mass_change_water"] == 0.0 and m["mass_change_sediment"] == 0.0
    assert m["ahead_sediment_moved_fraction"] == 0.0
    assert m["ahead_sediment_max_displacement_over_dl"] < 0.5
    s = run.sim.state
    start = x0[np.argsort(pid0)][s.pid]  # each particle's initial position, in the current order
    bottom = (s.kind == Kind.SEDIMENT) & (start[:, 1] < 0.02)
    assert np.hypot(*(s.x[bottom] - start[bottom]).T).max() < 0.1 * case.numerics.dl
    ahead = bottom & (start[:, 0] > 1.0 + m["front_m_t0.25"] + 2 * case.numerics.dl)  # the "ahead"
    assert ahead.any() and np.all(s.x[ahead] == start[ahead]) and np.all(s.v[ahead] == 0.0)
    moved = (s.kind == Kind.SEDIMENT) & (np.hypot(*(s.x - start).T) > 0.5 * case.numerics.dl)
    assert moved.any()  # the released water does erode the bed
    held = frame_data(run.sim)["held"]  # the frames show which grains rest
    assert np.all(held[s.kind != Kind.SEDIMENT] == 0) and np.all(s.v[held == 1] == 0.0)
    assert 0.5 < held[s.kind == Kind.SEDIMENT].mean() < 1.0


def test_the_bed_load_lowers_the_bed_at_the_gate_in_whole_columns_and_nothing_ahead_moves():
    """The case as shipped, with the bed load (E7), at dl = 1 cm to 0.25 s: every grain is held (u = 0); each
    column keeps its lattice spacing (the load moves it as a whole); the bed at the gate is lowered, below the
    particle scale, with no one-particle rise behind the front; nothing ahead of the water moves; masses exact.
    Measured (session 20): scour 4.1 mm, no rises, the bed ahead moved 0 dl at 0.25 s."""
    case = load_case(EROSIONAL, ["numerics.dl=0.01", "numerics.end_time=0.25", "analysis.profile_times=[0.25]"])
    run = Run(case)
    assert run.sim.plan.bed_load
    run.run()
    m = run.metrics()
    assert m["mass_change_water"] == 0.0 and m["mass_change_sediment"] == 0.0
    assert m["ahead_sediment_moved_fraction"] == 0.0 and m["ahead_sediment_max_displacement_over_dl"] < 0.5
    assert 0.2 * case.numerics.dl < m["scour_at_gate_m_t0.25"] < case.numerics.dl  # lowered, below a spacing
    assert m["bed_rises_m_t0.25"] == 0.0
    s = run.sim.state
    sed = s.kind == Kind.SEDIMENT
    assert np.all(s.v[sed] == 0.0)
    dl = case.numerics.dl
    column = np.floor(s.x[sed, 0] / dl).astype(int)
    y = s.x[sed, 1]
    for c in np.unique(column):
        rows = np.sort(y[column == c])
        np.testing.assert_allclose(np.diff(rows), dl, rtol=0, atol=1e-9 * dl)  # no grain squeezed or pulled apart
    lowered = run.sim.wk.bed_offset.sum(axis=1)
    assert lowered.min() < -0.2 * dl and lowered.max() > 0.2 * dl  # eroded at the gate, laid down downstream
    assert abs(lowered.sum()) < 1e-12  # the load carries the bed's volume, it does not make it
    summary = run.summary()
    energy = summary["energy"]
    assert abs(energy["closure"]) < 1e-9  # the columns' moves are not a work: they are a budget line of their own
    assert energy["bed_load_lift"] != 0.0 and abs(energy["bed_load_lift"]) < 0.05 * energy["dissipated"]
    for kind in summary["momentum"].values():  # moved without a velocity, the grains take no momentum
        assert max(abs(c) for c in kind["closure"]) < 1e-9


@pytest.mark.parametrize("shear_velocity", ["depth_mean", "first_particle"])
# with the bed load the tank is a step plan of its own, one more compilation on a fresh clone (~30 s): validation tier
@pytest.mark.parametrize("bed_load", ["none", pytest.param("sheet", marks=pytest.mark.validation)])
def test_a_bed_under_still_water_is_held_and_the_tank_stays_hydrostatic(shear_velocity, bed_load):
    """Two-layer tank (dl = 1 cm) with an eroding bed: still water does not shear the bed, so every grain rests and
    the water keeps the tolerances of the two-layer rest test, with or without the bed load (E7): speeds within 1 %
    of sqrt(g H), pressure within the first-order free-surface error dl/h of its own depth h = 0.1 m (measured
    0.051; 0.061 over the bed that is not held).  The held bed is a rigid body: its pressure is the EOS pressure of
    its initial lattice, not the hydrostatic one, so only the water's pressure is compared."""
    case = load_case(
        TWO_LAYER,
        [
            "numerics.dl=0.01",
            "output.frame_interval=null",
            ERODES,
            f"materials.pvc_bed.erosion.shear_velocity={shear_velocity}",
            f"materials.pvc_bed.erosion.bed_load={bed_load}",
        ],
    )
    run = Run(case)
    run.run()
    if bed_load != "none":  # still water carries no load: no column moves (E7)
        assert run.sim.plan.bed_load and np.all(run.sim.wk.bed_offset == 0.0)
    m = run.metrics()
    assert m["pressure_l2_rel_water"] < case.numerics.dl / 0.1
    assert m["max_speed_over_sqrt_gH"] < 0.01
    sed = run.sim.state.kind == Kind.SEDIMENT
    assert np.all(run.sim.state.v[sed] == 0.0)


BED_LOAD = "materials.pvc_bed.erosion.bed_load=sheet"  # the sub-grid bed load (E7), the shipped bed
# Each bed of the restart and reuse tests.  (Until session 29 "particles" added nothing, so it ran the shipped bed
# load too: the case has shipped with E7 since session 20.)
BEDS = {
    "particles": [PARTICLE_BED],
    "bed_load": [BED_LOAD],
    "suspension": [PARTICLE_BED, "materials.pvc_bed.erosion.mobile_rheology=suspension"],  # E8
}


@pytest.mark.parametrize("bed", list(BEDS))
def test_restart_of_an_eroding_run_is_bit_identical(tmp_path, bed):
    """The held state is read from the velocity (u = 0 exactly), and the bed load's column offsets travel with the
    checkpoint, so a run continued from a checkpoint repeats the direct run to the bit."""
    case = load_case(
        EROSIONAL, ["numerics.dl=0.02", "numerics.end_time=0.1", "analysis.profile_times=[0.1]", *BEDS[bed]]
    )
    direct, resumed = run_and_resume(case, 0.05, tmp_path / "ck")
    a, b = direct.sim.state, resumed.sim.state
    assert np.array_equal(a.x, b.x) and np.array_equal(a.v, b.v) and np.array_equal(a.p, b.p)
    np.testing.assert_array_equal(direct.sim.wk.bed_offset, resumed.sim.wk.bed_offset)
    if bed == "bed_load":
        assert np.abs(direct.sim.wk.bed_offset).max() > 0.0  # the load did move the bed
    else:
        assert not direct.sim.plan.bed_load and direct.sim.wk.bed_offset.size == 0  # the bed moves as particles


@pytest.mark.parametrize("bed", list(BEDS))
def test_the_still_rows_reuse_their_sums_without_changing_the_run(bed):
    """An eroding run is bit-identical to one taken a step per call, where no row sum is ever reused (still_rows);
    also with the bed load (E7), whose moved grains must not reuse theirs."""
    from wcmps_cli.codes import Status
    from wcmps_cli.integrator.specialise import step_function

    case = load_case(
        EROSIONAL, ["numerics.dl=0.01", "numerics.end_time=0.15", "output.frame_interval=null", *BEDS[bed]]
    )
    reused, plain = Run(case).sim, Run(case).sim

    def one_step_per_call(clock, t_stop, n_steps):
        s = plain.state
        for _ in range(n_steps):
            status = step_function(plain.plan)(
                s.x, s.v, s.p, s.stress, s.kind, s.phase, plain.wk, plain.prm, plain.plan, clock, t_stop, 1
            )
            if status != Status.STEP_BUDGET:
                return status
        return Status.STEP_BUDGET

    plain._advance = one_step_per_call
    reused.run()
    plain.run()
    assert reused.clock.step == plain.clock.step > 1000
    # the reuse path did run (measured: 0.34 of the rows with the particle bed, 0.30 with the bed load, whose moved
    # columns do not stand still); what the test checks is the bit-identity below, not this share
    assert 0.1 < reused.wk.still[: reused.state.n_material].mean() < 1.0
    if bed == "bed_load":
        assert np.abs(reused.wk.bed_offset).max() > 0.0
    for name in ("x", "v", "p", "stress"):
        np.testing.assert_array_equal(getattr(reused.state, name), getattr(plain.state, name), err_msg=name)


def test_grains_freed_as_a_suspension_move_more_and_nothing_ahead_moves():
    """E8 (sessions 29-30): the free grains' share of the mobile layer loses its Coulomb strength, so the water sets
    more sediment momentum going than with the bed's own law; masses stay exact, the bed ahead of the water rests."""
    base = ["numerics.dl=0.01", "numerics.end_time=0.3", PARTICLE_BED]
    out = {}
    for law in ("bed", "suspension"):
        run = Run(load_case(EROSIONAL, [*base, f"materials.pvc_bed.erosion.mobile_rheology={law}"]))
        run.run()
        summary = run.summary()
        m = summary["metrics"]
        assert m["mass_change_sediment"] == 0.0 and m["mass_change_water"] == 0.0
        assert m["ahead_sediment_moved_fraction"] == 0.0
        out[law] = summary["momentum"]["sediment"]["momentum"][0]
    # measured 1.195 against 0.872 N s/m at 0.3 s (1.253 with whole rows, session 29)
    assert out["suspension"] > 1.2 * out["bed"] > 0.0
