"""The momentum budget of a run (analysis/momentum.py): per material kind it closes to round-off, it is written to
the run folder and survives a restart, and it says which term carried the momentum."""

from __future__ import annotations

import json

import numpy as np
import pytest

from wcmps_cli.config import load_case
from wcmps_cli.io.checkpoint import list_checkpoints, read_checkpoint
from wcmps_cli.io.run_folder import RunFolder
from wcmps_cli.runner import Run, execute

from ..helpers import EROSIONAL, HYDROSTATIC, PARTICLE_BED

pytestmark = [pytest.mark.integration, pytest.mark.slow]


def test_water_over_a_mobile_bed_closes_per_kind_and_names_the_exchange():
    """Dam break over an eroding bed: each kind's impulses add up to its momentum change; the wall function's pair is
    equal and opposite; the water is driven by its pressure and braked by the viscous terms (bed shear among them).
    The bed's grains move as particles (E3), so the wall function's pair has a free grain on its bed side."""
    run = Run(load_case(EROSIONAL, ["numerics.dl=0.01", "numerics.end_time=0.2", PARTICLE_BED]))
    run.run()
    m = run.summary()["momentum"]
    assert set(m) == {"fluid", "sediment"}
    for kind in m.values():
        assert max(abs(c) for c in kind["closure"]) < 1e-9
    water, bed = m["fluid"], m["sediment"]
    assert water["pressure"][0] > 0 and water["momentum"][0] > 0  # the reservoir's pressure drives the wave
    assert water["bed_shear"][0] < 0 < bed["bed_shear"][0]
    assert water["viscous"][0] < 0  # the bed's friction among them
    assert bed["bed_hold"][1] > 0  # the held grains' weight, carried by the hold
    assert water["gravity"][0] == 0.0 and water["gravity"][1] < 0


def test_a_tank_at_rest_balances_its_weight_with_its_pressure():
    run = Run(load_case(HYDROSTATIC, ["numerics.end_time=0.3"]))  # past the gravity ramp and the settling
    run.run()
    water = run.summary()["momentum"]["fluid"]
    assert set(run.summary()["momentum"]) == {"fluid"}
    weight = -water["gravity"][1]
    assert weight > 0
    assert water["pressure"][1] == pytest.approx(weight, rel=1e-3)  # the floor holds the column up
    assert abs(water["pressure"][0]) < 1e-6 * weight and abs(water["momentum"][1]) < 1e-3 * weight


def test_the_budget_is_written_and_a_restart_continues_it(tmp_path):
    case = load_case(EROSIONAL, ["numerics.dl=0.0125", "numerics.end_time=0.04", "output.checkpoint_interval=0.02"])
    whole = Run(case)
    whole.run()
    folder = RunFolder(tmp_path / "run")
    half = load_case(EROSIONAL, ["numerics.dl=0.0125", "numerics.end_time=0.02"])
    assert execute(Run(half), folder) == 0
    table = np.loadtxt(tmp_path / "run" / "momentum.csv", delimiter=",", skiprows=1)
    assert table.shape[1] == 1 + 2 * 8 * 2 and table[-1, 0] == pytest.approx(0.02)
    assert (tmp_path / "run" / "momentum.png").stat().st_size > 1000
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["momentum"]["fluid"]["pressure"][0] > 0
    ck = read_checkpoint(list_checkpoints(tmp_path / "run" / "checkpoints")[-1])
    cont = Run(case, checkpoint=ck)
    cont.run()
    assert cont.summary()["momentum"] == whole.summary()["momentum"]  # bit for bit, the stored rows included
    assert np.array_equal(cont.momentum.series(), whole.momentum.series())
