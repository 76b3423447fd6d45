"""Small-resolution versions of the water benchmarks, with error bounds from the physics: the hydrostatic tank
converges and stays at rest, the dam-break front and residual height follow Martin & Moyce.

Full-resolution studies: ``wcmps study cases/hydrostatic_tank.yaml`` / ``cases/dambreak_water.yaml`` (--dl ...).
"""

from __future__ import annotations

import pytest

from wcmps_cli.config import load_case
from wcmps_cli.runner import Run

from ..helpers import CASES

pytestmark = [pytest.mark.validation, pytest.mark.slow]


def run(name: str, *overrides: str) -> Run:
    r = Run(load_case(CASES / f"{name}.yaml", ["output.frame_interval=null", *overrides]))
    r.run()
    return r


def test_hydrostatic_pressure_converges_and_stays_at_rest():
    coarse = run("hydrostatic_tank", "numerics.dl=0.01").metrics()
    fine = run("hydrostatic_tank", "numerics.dl=0.005").metrics()
    assert fine["pressure_l2_rel"] < coarse["pressure_l2_rel"] < 0.1
    # Below 1 % at the shipped dl = 5 mm: with the surface rows carrying the layer above them (model M10, the default
    # for a fluid), 0.008; with p = 0 on them, 0.0154 (docs/numerics.md, "The surface layer's weight").
    assert fine["pressure_l2_rel"] < 0.01
    # Spurious motion well below the gravity-wave speed sqrt(gH) = 1.4 m/s.
    assert coarse["max_speed_over_sqrt_gH"] < 0.05
    assert fine["max_speed_over_sqrt_gH"] < 0.05


def test_dambreak_front_and_height_against_martin_moyce(coarse_dambreak):
    r = Run(coarse_dambreak)
    r.run()
    m = r.metrics()
    assert m["front_points_martin_moyce"] == 14  # every Table 2 point before the far wall
    # The experiment lags the instantaneous release (gate removal); with the lag fitted
    # the front must meet METRICS.md's 5 % gate, and the lag must be a plausible 0-30 ms.
    assert m["front_rms_shifted_martin_moyce"] < 0.05
    assert 0.0 < m["front_shift_s_martin_moyce"] < 0.03
    assert m["front_rms_martin_moyce"] < 0.10
    assert m["height_rms_martin_moyce"] < 0.05
    # Mass: no particle is lost or created.
    assert r.sim.state.counts()["fluid"] == r.sim.initial_counts["fluid"]


def test_the_shipped_obstacle_scene_runs_to_its_end():
    """The user scene of cases/dambreak_obstacle.yaml (2,000 water particles, about 30 s on one core) runs to its
    end time with nothing escaping: its jet runs up the far wall above the column's height (session 16: with a
    tank 0.8 m high a particle went over the wall at t ~ 0.8-0.9 s and the run stopped on the escape guard)."""
    r = run("dambreak_obstacle")
    assert r.sim.clock.t == pytest.approx(r.sim.case.numerics.end_time)
    assert r.health.metrics()["escaped"] == 0
