"""Granular matter that should stand still stands still; a heap too steep relaxes to its angle (model S1-S3).

Coarse versions (dl = 5 mm, a few seconds each) of cases/granular_heap_at_rest.yaml and
cases/granular_heap_steep.yaml with the shipped mu(I) elastic beads.  That the regularised viscous model they
replace fails the same bound (so the test can tell them apart) is checked in the validation tier
(tests/validation/test_bed_at_rest.py).
"""

from __future__ import annotations

import numpy as np
import pytest

from wcmps_cli.config import load_case
from wcmps_cli.io.checkpoint import read_checkpoint, write_checkpoint
from wcmps_cli.runner import Run

from ..helpers import CASES, SAND_WEDGE

pytestmark = [pytest.mark.integration, pytest.mark.slow]

COARSE = ["numerics.dl=0.005", "output.frame_interval=null"]


def heap(name: str, *overrides: str) -> dict[str, float]:
    run = Run(load_case(CASES / f"{name}.yaml", COARSE + list(overrides)))
    run.run()
    return run.metrics()


def test_a_heap_below_its_friction_angle_stays_at_rest():
    m = heap("granular_heap_at_rest")
    assert m["displacement_median_over_dl"] <= 0.25  # the bounds over 1 s after settling
    assert m["displacement_max_over_dl"] <= 1.0
    assert abs(m["slope_deg_final"] - m["slope_deg_initial"]) < 1.0


def test_a_wedge_steeper_than_its_friction_angle_relaxes_to_it():
    """The sand's 45 deg wedge stops within 3 deg of its 32 deg.  With the kernel form of Eq. 20 (the default
    before session 19) it stopped 4.1 deg below at this spacing; the glass beads' 35 deg heap, 14 particles tall
    here, stops 4.0 deg above with the hydrostatic form, and is checked at its shipped spacing in the validation
    tier (tests/validation/test_granular_slopes.py)."""
    m = heap("granular_heap_steep", *SAND_WEDGE)
    assert m["slope_deg_initial"] > 40.0
    assert abs(m["slope_minus_friction_deg"]) <= 3.0


def test_restart_of_an_elastic_run_is_bit_identical(tmp_path):
    """The elastic stress is prognostic: the continuation from a checkpoint must carry it.

    The run that wrote the checkpoint goes on to the end; so does the run restored from it.
    """
    case = load_case(CASES / "granular_heap_steep.yaml", COARSE + ["numerics.end_time=0.04"])
    first = Run(case)
    first.run(until=0.02)
    path = write_checkpoint(tmp_path / "ck.h5", first.checkpoint())
    first.run()
    ck = read_checkpoint(path)
    assert np.abs(ck.state.stress).max() > 0.0
    second = Run(case, checkpoint=ck)
    second.run()
    assert first.sim.clock.step == second.sim.clock.step
    for f in ("x", "v", "p", "stress"):
        assert np.array_equal(getattr(first.sim.state, f), getattr(second.sim.state, f)), f


def test_a_layer_started_loaded_keeps_its_lithostatic_stress():
    """The glass-bead layer at rest at dl = 5 mm from the hydrostatic start (numerics.initial_pressure, model M14)
    against the same layer from the lattice.  At the shipped 2.5 mm p' is within 0.028 of lithostatic from the
    loaded start and 0.204 from the lattice, which loads itself first (docs/numerics.md, 'The material loaded at
    t = 0'); here 0.050 against 0.204, the largest displacement 0.022 dl against 0.039.  Bounds: the loaded layer's
    p' error at most half the lattice's, and its grains no more mobile."""
    lattice = heap("granular_layer_at_rest")
    loaded = heap("granular_layer_at_rest", "numerics.initial_pressure=hydrostatic")
    assert loaded["p_eff_l2_rel"] < 0.5 * lattice["p_eff_l2_rel"]
    assert loaded["displacement_max_over_dl"] <= lattice["displacement_max_over_dl"]
