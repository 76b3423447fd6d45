"""The bed-shear wall function carries the water's weight in the periodic channel (issue 23; model E2, E5): uniform
flow at theta = 0.3 over the held PVC bed with the bed load (cases/sheet_flow_channel.yaml, 4,000 particles, 1 s,
about 2 minutes on one thread).  docs/numerics.md, "The wall function is the bed's whole shear"."""

from __future__ import annotations

import pytest

from wcmps_cli.config import load_case
from wcmps_cli.runner import Run

from ..helpers import CASES

pytestmark = [pytest.mark.validation, pytest.mark.slow]

THETA_03 = ["gravity=[0.027811, -9.809961]", "geometry.blocks.1.velocity=[0.972, 0.0]"]  # the study's theta = 0.3


def test_the_wall_function_carries_the_channels_weight_at_the_balances_shields_number():
    """Measured in session 22 over 2 s (one thread): the wall function took 1.001 of gravity's x-impulse on the
    water and its Shields number was 0.297; with the lowest particle's speed in Keulegan's law and the viscous
    shear into the held bed, 0.834 and 0.238 (the water column is sheared, its lowest row at 0.89 of the mean)."""
    sets = [*THETA_03, "materials.pvc_bed.erosion.bed_load=sheet", "numerics.end_time=1.0", "analysis.average_from=0.5"]
    run = Run(load_case(CASES / "sheet_flow_channel.yaml", sets))
    run.run()
    m = run.metrics()
    water = run.summary()["momentum"]["fluid"]
    wall_share = -water["bed_shear"][0] / water["gravity"][0]
    other_viscous = -(water["viscous"][0] - water["bed_shear"][0]) / water["gravity"][0]
    assert wall_share == pytest.approx(1.0, abs=0.05)
    assert abs(other_viscous) < 0.01  # the held bed takes no viscous shear from the water under the wall function
    assert m["shields_number_bed_shear"] == pytest.approx(0.3, rel=0.05)
