"""A tank under full gravity from t = 0 (no ramp): the undisturbed lattice loads itself in an acoustic transient,
the hydrostatic start (numerics.initial_pressure) begins in equilibrium."""

from __future__ import annotations

import pytest

from wcmps_cli.config import load_case
from wcmps_cli.runner import Run

from ..helpers import CASES

pytestmark = [pytest.mark.integration, pytest.mark.slow]


def _tank_without_ramp(start: str) -> dict[str, float]:
    sets = ["numerics.dl=0.01", "numerics.gravity_ramp=0", "numerics.end_time=0.1", "analysis.settle_time=0.001",
            "output.frame_interval=null", f"numerics.initial_pressure={start}"]  # fmt: skip
    run = Run(load_case(CASES / "hydrostatic_tank.yaml", sets))
    p0 = run.sim.state.p[: run.sim.state.n_material].copy()
    run.run()
    return {**run.metrics(), "p0_max": float(p0.max())}


def test_a_hydrostatic_start_is_quieter_than_the_lattice_falling_into_its_weight():
    """dl = 1 cm (200 particles), 0.1 s (three acoustic periods 4 H / c0): the lattice starts at p = 0 and swings by
    tens of per cent of rho g H (mean L2 0.50 here; 0.37 at 5 mm over 1 s); the hydrostatic start begins at
    rho g depth and stays within a quarter of that (0.089 here; 0.038 at 5 mm).  What is left is the free surface:
    the scheme's equilibrium compresses the top rows more than a full kernel's response says (docs/numerics.md),
    so they still settle, and the speeds are only somewhat lower."""
    lattice = _tank_without_ramp("lattice")
    loaded = _tank_without_ramp("hydrostatic")
    assert lattice["p0_max"] == 0.0 and loaded["p0_max"] == pytest.approx(1000.0 * 9.81 * 0.195, rel=1e-9)
    assert lattice["pressure_l2_rel"] > 0.1
    assert loaded["pressure_l2_rel"] < lattice["pressure_l2_rel"] / 4
    assert loaded["max_speed"] < lattice["max_speed"]
