"""Multiphase runs: two layers at rest, the frames of a water-sediment run, the erosional dam-break probe and
its restart."""

from __future__ import annotations

import itertools

import meshio
import numpy as np
import pytest

from wcmps_cli.codes import Kind
from wcmps_cli.config import load_case
from wcmps_cli.runner import Run

from ..helpers import EROSIONAL, TWO_LAYER, run_and_resume, run_cli

pytestmark = [pytest.mark.integration, pytest.mark.slow]


def test_two_layer_rest_stays_at_rest_with_hydrostatic_pressure():
    """Coarse (dl = 1 cm: 10 rows per layer) two-layer tank.

    Tolerances from the physics, not from the measured values:
    - pressure: the free-surface rule zeroes p in the top row and the kernel is truncated
      there and at the walls, a first-order error of relative size ~ dl/H = 0.05;
    - spurious speed: 1 % of the gravity-wave speed sqrt(g H) (the single-phase tank's bound
      is 5 %; a stable stratification must do at least as well, or the interface would mix);
    - the bed may only compress elastically: under the linearised Tait law the centroid of
      the bed sinks by ~ int p/(rho c0^2) ~ 0.015 dl here, so a drop under 0.1 dl rules out
      sediment sinking into, or rising through, the water.
    """
    case = load_case(TWO_LAYER, ["numerics.dl=0.01", "output.frame_interval=null"])
    run = Run(case)
    run.run()
    m = run.metrics()
    h = 0.2
    assert m["pressure_l2_rel"] < case.numerics.dl / h
    assert m["max_speed_over_sqrt_gH"] < 0.01
    assert abs(m["bed_centroid_drop_over_dl"]) < 0.1
    assert run.sim.state.counts()["sediment"] == run.sim.initial_counts["sediment"]


def test_frames_of_a_multiphase_run_carry_volume_fraction_and_smoothed_density(tmp_path):
    r = run_cli(
        "run",
        str(TWO_LAYER),
        "--out",
        str(tmp_path / "run"),
        "--set",
        "numerics.dl=0.01",
        "--set",
        "numerics.end_time=0.01",
        "--set",
        "output.frame_interval=0.01",
    )
    assert r.returncode == 0, r.stderr
    frames = sorted((tmp_path / "run").rglob("frame_*.vtu"))
    m = meshio.read(frames[-1])
    kind, phi, rho = (m.point_data[k] for k in ("kind", "volume_fraction", "smoothed_density"))
    # frames are float32 (io/vtu.py)
    assert np.allclose(phi[kind == Kind.SEDIMENT], 0.58, rtol=1e-7) and np.all(phi[kind == Kind.FLUID] == 0.0)
    assert np.all((rho[kind < 2] >= 1000.0 - 1e-3) & (rho[kind < 2] <= 1313.2 + 1e-3))


def test_erosional_dambreak_probe_writes_profiles_and_conserves_mass(tmp_path):
    """A short coarse run: profiles CSV/PNG written, both phases' mass kept, front behind Ritter's."""
    case = load_case(EROSIONAL, ["numerics.dl=0.01", "numerics.end_time=0.06", "analysis.profile_times=[0.03,0.06]"])
    run = Run(case)
    run.run()
    m = run.metrics()
    assert m["mass_change_water"] == 0.0 and m["mass_change_sediment"] == 0.0
    # Ritter's frictionless shallow-water front is an upper bound (METRICS.md section 1); the front is
    # measured to the outer edge of the leading particle, so it may lead by at most dl/2
    assert m["front_minus_ritter_max_m"] <= 0.5 * case.numerics.dl
    assert m["front_m_t0.06"] > 0.0
    # the two-layer model's bands (Fraccarollo & Capart 2002), frictionless and resisted by the bed's own log law, at
    # each profile time, and how far the run lies outside each
    for t, (name, unit), which in itertools.product(
        ("t0.03", "t0.06"),
        (("front_over_ritter", ""), ("scour_at_gate", "m_"), ("surface_at_gate", "m_")),
        ("", "log_law_"),
    ):
        lo, hi = m[f"{name}_{which}reference_lo_{unit}{t}"], m[f"{name}_{which}reference_hi_{unit}{t}"]
        sim = m[f"{name}_{unit}{t}"]
        outside = m[f"{name}_outside_{which}reference_{unit}{t}"]
        assert 0.0 < lo <= hi and outside == pytest.approx(sim - np.clip(sim, lo, hi))
    assert run.metrics_skipped == {}
    paths = run.probe.write(tmp_path)
    names = {p.name for p in paths}
    assert {"erosional_dam_break_profiles.csv", "erosional_dam_break.png", "erosional_dam_break_series.csv"} <= names
    lines = (tmp_path / "erosional_dam_break_profiles.csv").read_text().splitlines()
    assert lines[2] == "x,zb_t0.03,eta_t0.03,zb_t0.06,eta_t0.06"
    assert len(lines) == 3 + 62  # 2.5 m in strips of 4 dl = 0.04 m
    assert set(run.probe.convergence_series()) == {
        "front",
        "scour_at_gate",
        "bed_t0.03",
        "surface_t0.03",
        "bed_t0.06",
        "surface_t0.06",
    }
    # the momentum and mobilised-sediment columns are those of the final state (sampled at t = 0.06 s)
    d, s, dl = run.probe.series(), run.sim.state, case.numerics.dl
    water, sed = s.kind == Kind.FLUID, s.kind == Kind.SEDIMENT
    assert d["t"][-1] == pytest.approx(0.06)
    assert d["px_water"][-1] == pytest.approx(1000.0 * dl**2 * s.v[water, 0].sum(), rel=1e-12)
    assert d["px_sediment"][-1] == pytest.approx(1313.2 * dl**2 * s.v[sed, 0].sum(), rel=1e-12)
    u_mobile = 0.05 * np.sqrt(9.81 * 0.1)
    assert d["mobile_sediment"][-1] == pytest.approx(dl**2 * np.sum(np.hypot(*s.v[sed].T) > u_mobile))


def test_restart_keeps_the_profiles_taken_before_the_checkpoint(tmp_path):
    """Given a checkpoint at t = 0.03 s, just after the first profile: the restarted run's profiles equal the
    direct run's."""
    case = load_case(EROSIONAL, ["numerics.dl=0.01", "numerics.end_time=0.05", "analysis.profile_times=[0.03,0.05]"])
    direct, resumed = run_and_resume(case, 0.03, tmp_path / "ck")
    assert sorted(resumed.probe.profiles) == [0.03, 0.05]
    for k, (t, zb, eta) in direct.probe.profiles.items():
        t2, zb2, eta2 = resumed.probe.profiles[k]
        assert t2 == t and np.array_equal(zb2, zb) and np.array_equal(eta2, eta)
    assert resumed.probe.rows == direct.probe.rows
