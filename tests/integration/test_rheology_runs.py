"""Short rheology runs: the coarse Bingham Poiseuille against the exact profile, and 50 steps of the granular
collapse with each rheology option."""

from __future__ import annotations

import numpy as np
import pytest

from wcmps_cli.analysis import analytic
from wcmps_cli.config import load_case
from wcmps_cli.runner import Run
from wcmps_cli.simulation import Simulation

from ..helpers import COLLAPSE, PAPER_BEADS, POISEUILLE

pytestmark = [pytest.mark.integration, pytest.mark.slow]


def test_coarse_bingham_poiseuille_with_the_default_face_walls():
    """The default walls (no_slip_face) put u = 0 on the wall faces: at h/dl = 5 the profile is within 5 % (L2)
    of the exact one for the geometric channel h, and the plug half-width within half a spacing (with the
    implicit viscous step, the regression entry's plan: one compile less)."""
    case = load_case(POISEUILLE, ["numerics.viscous_integration=implicit"])
    assert case.geometry.walls.slip == "no_slip_face"
    run = Run(case)
    run.run()
    m = run.metrics()
    assert m["u_l2_rel"] < 0.05
    assert m["plug_width_error"] < 0.5 * case.numerics.dl / run.probe.h


def test_coarse_bingham_poiseuille_with_wall_row_no_slip():
    """dl = 2 mm (h/dl = 5, 10 particles across), to t nu/h^2 = 2 (~8,000 steps, a few seconds once compiled),
    with the boundary rows at rest (``no_slip``).

    Tolerances, fixed from the error budget before looking at the result:
    - The wall-particle model puts the discrete no-slip plane on the wall row, dl/2 outside the
      domain face: a first-order error whose size is the L2 distance between the exact profiles
      for h and h + dl/2 (computed below, ~0.3 here). Against h (the geometric channel) the error
      must not exceed that offset by more than 20 %.
    - Against h + dl/2 the remaining budget is the bi-viscosity regularisation (0.5 %), the
      start-up residual (< 1 %) and the MPS discretisation across the yield surface and near the
      wall, O((dl/h)^2) = 4 %: at most 10 % in all; plug half-width within one spacing (dl/h = 0.2).
    """
    case = load_case(POISEUILLE, ["geometry.walls.slip=no_slip"])
    run = Run(case)
    run.run()
    m = run.metrics()
    p = run.probe
    dl = case.numerics.dl
    yy = np.linspace(-p.h, p.h, 2001)
    offset = analytic.bingham_poiseuille(yy, p.G, p.mu_p, p.tau_y, p.h + 0.5 * dl)
    exact = analytic.bingham_poiseuille(yy, p.G, p.mu_p, p.tau_y, p.h)
    wall_offset_l2 = np.sqrt(np.sum((offset - exact) ** 2) / np.sum(exact**2))
    assert m["u_l2_rel"] < 1.2 * wall_offset_l2
    assert m["u_l2_rel_wall_row"] < 0.10
    assert m["plug_width_error_wall_row"] < dl / p.h
    assert run.sim.time_step_stats()["viscous_limited_fraction"] == 1.0  # mu_max/rho sets dt here


@pytest.mark.parametrize(
    "overrides",
    [
        [],
        ["materials.beads.rheology.yield_stress.effective_pressure=static"],
        ["numerics.viscosity_mean=own"],
        ["numerics.stress_divergence=indirect"],
        ["materials.beads.rheology.regularisation=bi_viscosity", "materials.beads.rheology.flow_index=0.25"],
    ],
    ids=["paper", "static", "own_mean", "indirect", "bi_viscosity"],
)
def test_collapse_variants_step(overrides):
    """50 steps of the collapse (the paper's viscoplastic beads) with each option: finite, yield stress active, dt
    viscous-limited by mu_max."""
    case = load_case(COLLAPSE, ["numerics.max_steps=50", "analysis=null", PAPER_BEADS, *overrides])
    sim = Simulation(case)
    sim.run()
    assert sim.clock.step == 50
    n = sim.state.n_material
    assert np.isfinite(sim.state.v).all()
    assert (sim.wk.p_eff[:n] > 0).any()
    assert sim.wk.mu_eff[:n].max() <= 100.0 and sim.wk.mu_eff[:n].min() > 0.0
    assert sim.time_step_stats()["viscous_limited_fraction"] > 0.5
