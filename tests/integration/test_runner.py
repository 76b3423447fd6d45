"""The run layer (runner.Run) over a Simulation that knows no probe or output: the step plan and health in the
summary, the health monitor on the coarse dam break, the clock landing on sample times."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wcmps_cli.config import load_case
from wcmps_cli.geometry.scene import build_scene
from wcmps_cli.integrator.plan import as_codes, build_plan, describe
from wcmps_cli.runner import Run
from wcmps_cli.simulation import Simulation

from ..helpers import COLLAPSE, POISEUILLE, coarse_case

pytestmark = [pytest.mark.integration, pytest.mark.slow]


def test_simulation_knows_no_probe_or_output(coarse_dambreak):
    sim = Simulation(coarse_dambreak)
    for name in ("probe", "metrics", "checkpoint"):
        assert not hasattr(sim, name), name
    assert sim.schedules == [] and sim.wall_schedules == []
    run = Run(coarse_dambreak)
    # the run attaches the probe, the health monitor and the energy budget
    assert [s.name for s in run.sim.schedules] == ["sample", "health", "energy", "momentum"]


def test_run_needs_a_case_or_a_checkpoint():
    with pytest.raises(TypeError):
        Run(None)


@pytest.mark.parametrize(
    "path, overrides",
    [
        (None, []),
        (COLLAPSE, ["numerics.dl=0.01"]),
        (POISEUILLE, ["numerics.viscous_integration=implicit"]),
    ],
    ids=["water", "collapse", "implicit"],
)
def test_summary_carries_the_step_plan(path, overrides):
    case = coarse_case(*overrides) if path is None else load_case(path, overrides)
    plan = build_plan(case, build_scene(case))
    run = Run(case)
    assert run.sim.plan == plan
    s = run.summary()
    assert s["step_plan"] == {"codes": as_codes(plan), "terms": describe(plan)}
    assert set(s) >= {"metrics", "health", "steps", "time_step", "particles"}
    assert s["step_plan"] == run.sim.summary()["step_plan"]


def test_case_without_analysis_has_no_probe_but_health(coarse_dambreak):
    run = Run(coarse_dambreak.model_copy(update={"analysis": None}))
    assert run.probe is None and [s.name for s in run.sim.schedules] == ["health", "energy", "momentum"]
    run.run(until=0.004)
    s = run.summary()
    assert s["metrics"] == {} and s["health"]["escaped"] == 0 and len(run.health.rows) == 3  # t = 0, 2, 4 ms


def test_health_of_the_coarse_dam_break(coarse_dambreak):
    """The water column released to t = 0.4 s (front at the far wall and run-up):

    - energy_growth: the flow only dissipates, so the energy must not rise after any earlier minimum by more
      than the 1 % of the released energy that analysis/health.py names as the sign of injected energy;
    - escaped: no particle passes a wall;
    - max_density_deviation: compressed somewhere (> 0), and below the water-hammer compression U/c0 of an
      impact at the largest speed U (here about 1/6; the guard, numerics.max_density_deviation, is 0.2).  The
      run-up at the far wall is such an impact: its sampled peak scatters from 0.023 to 0.057 when the CFL number
      moves by 1 % (face walls; 0.031-0.037 with no_slip, session 11), so the design value (U/c0)^2 = 1 % of the
      flow's dynamic pressure, times 5, which this bound was before, does not bound it;
    - c0_over_max_speed: above half the design margin of 10 (the Ritter front 2 sqrt(g H) alone gives 7).
    """
    run = Run(coarse_dambreak)
    run.run()
    h = run.health.metrics()
    assert set(h) == {"max_density_deviation", "energy_growth", "escaped", "c0_over_max_speed"}
    assert 0.0 <= h["energy_growth"] < 0.01
    assert h["escaped"] == 0
    assert h["c0_over_max_speed"] > 5.0
    assert 0.0 < h["max_density_deviation"] < 1.0 / h["c0_over_max_speed"]
    assert run.summary()["health"] == h
    n_samples = round(coarse_dambreak.numerics.end_time / coarse_dambreak.output.sample_interval) + 1
    assert len(run.health.rows) == n_samples
    e = np.array([r[1] for r in run.health.rows])
    assert e[-1] < e[0]  # and the energy has gone down overall


def test_health_counts_escaped_particles(coarse_dambreak):
    """A particle moved outside the domain (by more than dl) or removed counts as escaped."""
    run = Run(coarse_dambreak)
    s = run.sim.state
    s.x[0] = [-0.1, 0.05]
    assert run.health.escaped(run.sim) == 1
    run.sim.state = s.select(np.arange(s.n) != 1)
    assert run.health.escaped(run.sim) == 2


def test_clock_lands_on_sample_times(coarse_dambreak):
    run = Run(
        coarse_dambreak.model_copy(update={"numerics": coarse_dambreak.numerics.model_copy(update={"end_time": 0.02})})
    )
    run.run()
    t = [r[0] for r in run.probe.rows]
    dt_s = coarse_dambreak.output.sample_interval
    assert t[0] == 0.0
    assert all(math.isclose(a, k * dt_s, rel_tol=0, abs_tol=1e-12) for k, a in enumerate(t))
    assert run.sim.clock.t == 0.02
    assert [r[0] for r in run.health.rows] == t  # the health monitor samples at the same times
