"""Erosional dam break on a bed that cannot yield against a wall floor, and the case's cohesionless bed
(small version of cases/studies/bed_stiffness.yaml: three of its runs to t = 0.3 s at dl = 12.5 mm)."""

from __future__ import annotations

import pytest

from wcmps_cli.config import load_case
from wcmps_cli.runner import Run
from wcmps_cli.studies import load_study, study_runs

from ..helpers import EROSIONAL, STUDIES

pytestmark = [pytest.mark.validation, pytest.mark.slow]

BED_STIFFNESS = STUDIES / "bed_stiffness.yaml"
COARSE_SHORT = (
    "numerics.dl=0.0125",
    "numerics.end_time=0.3",
    "analysis.profile_times=[0.3]",
    "output.frame_interval=null",
)


def test_a_bed_that_cannot_yield_lets_the_wave_run_as_on_a_wall_floor():
    """Small version of cases/studies/bed_stiffness.yaml (dl = 12.5 mm, t = 0.3 s).

    A bed made unyielding (cohesion 1e5 Pa, mu_max = 1e4 Pa s, implicit) must carry the
    dam-break wave like a wall floor at its top: the interface adds only the water's
    viscosity.  At the ladder's dl = 1 cm the two fronts differ by 1-7 % up to t = 1 s; 10 %
    allows for the coarser lattice.  The paper's cohesionless bed must be slower: its
    top yields (p' -> 0 at the surface) and takes momentum from the water.
    """
    runs = {r.variant: r.case for r in study_runs(load_study(BED_STIFFNESS), BED_STIFFNESS, COARSE_SHORT)}
    assert not any(m.kind == "sediment" for m in runs["wall_floor"].materials.values())  # the ladder's wall floor
    fronts = {}
    for name, variant in (("wall", "wall_floor"), ("rigid", "rigid_bed"), ("case", "paper")):
        run = Run(runs[variant])
        run.run()
        fronts[name] = run.metrics()["front_m_t0.3"]
    assert fronts["rigid"] == pytest.approx(fronts["wall"], rel=0.10)
    assert fronts["case"] < 0.95 * fronts["rigid"]


def test_a_bed_held_everywhere_carries_the_wave_like_a_wall_floor():
    """The erosion model's held grains (E4) with a critical Shields number no flow reaches: the bed is rigid, and
    the front must run as over the wall floor at its top, within the 10 % of the test above (dl = 12.5 mm, 0.3 s;
    at dl = 1 cm to 1 s measured 0.618 of Ritter against the wall floor's 0.605).

    The wall floor keeps the paper's wall pressure (its rows' own EOS pressure), as the held grains keep theirs
    (they are material rows, M11 does not touch them): with the default M11 wall pressure the floor's front at
    this dl is 0.277 m against 0.300 m (session 12), and the held bed's 0.314 m is 13.5 % past it, a difference
    of the two floors' pressure models, not of the held grains."""
    runs = {
        r.variant: r.case
        for r in study_runs(load_study(BED_STIFFNESS), BED_STIFFNESS, (*COARSE_SHORT, "numerics.wall_pressure=eos"))
    }
    wall = Run(runs["wall_floor"])
    wall.run()
    held = Run(
        load_case(
            EROSIONAL, [*COARSE_SHORT, "materials.pvc_bed.erosion={grain_diameter: 0.0035, critical_shields: 1000.0}"]
        )
    )
    held.run()
    assert held.metrics()["front_m_t0.3"] == pytest.approx(wall.metrics()["front_m_t0.3"], rel=0.10)
    assert held.metrics()["mobile_sediment_m2_t0.3"] == 0.0
