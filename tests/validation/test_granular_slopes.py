"""Steep granular slopes relax to their friction angle at the shipped spacing (dl = 2.5 mm, 15-40 s each): the glass
beads' 35 deg heap (cases/granular_heap_steep.yaml) and the sand's 45 deg wedge (issue 22's second material,
cases/studies/granular_rest_sand.yaml); the integration tier checks the sand at 5 mm."""

from __future__ import annotations

import pytest

from wcmps_cli.config import load_case
from wcmps_cli.runner import Run

from ..helpers import CASES, SAND_WEDGE

pytestmark = [pytest.mark.validation, pytest.mark.slow]


@pytest.mark.parametrize("material", ["beads", "sand"])
def test_a_steep_slope_relaxes_to_within_3_deg_of_its_friction_angle(material):
    """Measured in session 19 (hydrostatic smoothing of Eq. 20, the dry default): beads +1.2 to +1.6 deg, sand +0.7 to
    +0.9 deg over three time steps (cfl 0.19-0.21); with the kernel form the sand stopped 3.7-5.2 deg below.  This is
    the shipped spacing's figure, not the resolved model's: at 0.625 mm both forms stop the sand 2.4-2.6 deg and the
    beads 5.1-5.2 deg below (docs/numerics.md, "The surface grains' pressure")."""
    overrides = ["output.frame_interval=null"] + (SAND_WEDGE if material == "sand" else [])
    run = Run(load_case(CASES / "granular_heap_steep.yaml", overrides))
    run.run()
    m = run.metrics()
    assert m["slope_deg_initial"] > 30.0
    assert abs(m["slope_minus_friction_deg"]) <= 3.0
