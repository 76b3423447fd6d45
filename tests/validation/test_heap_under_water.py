"""A heap under still water stays at rest (issue 23): the PVC bed of the erosional dam break as a 15 deg wedge under
0.1 m of water (cases/granular_heap_under_water.yaml, dl = 2.5 mm, 4,816 particles, about 70 s), with the shipped
sub-grid bed load (E7) and with the grains as particles (E3)."""

from __future__ import annotations

import pytest

from wcmps_cli.config import load_case
from wcmps_cli.runner import Run

from ..helpers import CASES

pytestmark = [pytest.mark.validation, pytest.mark.slow]


@pytest.mark.parametrize("bed_load", ["sheet", "none"])
def test_a_heap_under_still_water_holds_its_grains(bed_load):
    """Measured in session 21 (one thread): largest grain displacement from t = 0, 0.010 dl with the bed load and
    0.19 dl with the particle bed, median 0 for both; the bounds are the dry heap's (issue 22: 0.25 and 1 dl).  The
    water around it is not counted (it settles from its lattice, median 1.6-1.9 dl)."""
    run = Run(load_case(CASES / "granular_heap_under_water.yaml", [f"materials.pvc_bed.erosion.bed_load={bed_load}"]))
    run.run()
    m = run.metrics()
    assert m["displacement_median_from_start_over_dl"] <= 0.25
    assert m["displacement_max_from_start_over_dl"] <= 1.0
