"""The interphase drag of model E6 (physics/interphase_drag.py): Di Felice's beta against its formula, the drag only on
grains in suspension, a grain's acceleration against the water's share of its neighbourhood, the two phases' momentum
to round-off and a dissipative power; the option in the plan and the energy budget."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wcmps_cli.codes import Kernel, Kind
from wcmps_cli.config import load_case
from wcmps_cli.geometry.primitives import lattice_block
from wcmps_cli.integrator.plan import build_plan, describe
from wcmps_cli.operators.weights import lattice_constants, weight_of_distances
from wcmps_cli.params import from_case
from wcmps_cli.physics import interphase_drag as drag

from ..helpers import EROSIONAL, neighbour_rows

pytestmark = pytest.mark.unit

CUBIC = int(Kernel.CUBIC)
DL, RE = 0.01, 0.031
D, PHI, RHO_W, NU_W = 0.0035, 0.58, 1000.0, 1.0e-6
RHO0 = np.array([RHO_W, 1313.2])


def di_felice(slip: float) -> float:
    """beta of Di Felice (1994) with Dallavalle's C_D, written out [kg/(m^3 s)]."""
    eps = 1.0 - PHI
    re_p = eps * slip * D / NU_W
    chi = 3.7 - 0.65 * math.exp(-((1.5 - math.log10(re_p)) ** 2) / 2.0)
    c_d = (0.63 + 4.8 / math.sqrt(re_p)) ** 2
    return 0.75 * c_d * RHO_W * PHI * eps ** (2.0 - chi) * slip / D


def test_di_felices_beta_is_its_formula_and_finite_without_slip():
    for slip in (0.01, 0.3, 2.0):
        assert drag.di_felice_drag(slip, D, PHI, RHO_W, NU_W) == pytest.approx(di_felice(slip), rel=1e-12)
    eps = 1.0 - PHI
    stokes = 0.75 * RHO_W * PHI * eps ** (2.0 - 3.7) * 4.8**2 * NU_W / (eps * D * D)  # C_D Re_p -> 4.8^2
    assert drag.di_felice_drag(0.0, D, PHI, RHO_W, NU_W) == pytest.approx(stokes, rel=1e-12)
    # at a slip of 0.5 m/s a parcel of these grains relaxes to the water in a few hundredths of a second
    assert 0.005 < RHO0[1] / drag.di_felice_drag(0.5, D, PHI, RHO_W, NU_W) < 0.05


def scene():
    """Water at u = (0.5, 0) m/s over a bed (y < 0.05 m) with a 3 x 3 parcel of grains at rest at y ~ 0.12 m."""
    x = lattice_block((0.0, 0.0), (0.0, 0.0), (0.3, 0.25), DL)
    parcel = (np.abs(x[:, 0] - 0.15) < 0.016) & (np.abs(x[:, 1] - 0.125) < 0.016)
    grain = (x[:, 1] < 0.05) | parcel
    kind = np.where(grain, Kind.SEDIMENT, Kind.FLUID).astype(np.int8)
    phase = grain.astype(np.int8)
    v = np.where(grain[:, None], 0.0, np.array([0.5, 0.0]))
    top = np.full(30, 0.05)  # the bed's surface in every strip (E1)
    nbr, cnt = neighbour_rows(x, len(x), RE)
    return x, v, kind, phase, parcel, top, nbr, cnt


def drag_of(x, v, kind, phase, top, nbr, cnt):
    n0 = lattice_constants(DL, RE, CUBIC)[0]
    rate = np.zeros(len(x))
    drag.drag_rates(
        x, v, kind, phase, nbr, cnt, len(x), RE, CUBIC, n0, 0.0, 0.0, DL, top, np.array([0, 1]),
        np.array([1.0, D]), np.array([0.0, PHI]), RHO_W, NU_W, rate,
    )  # fmt: skip
    acc = np.zeros((len(x), 2))
    drag.drag_acceleration(x, v, kind, phase, RHO0, nbr, cnt, len(x), RE, CUBIC, 0.0, rate, acc)
    return n0, rate, acc


def test_only_grains_in_suspension_feel_the_water_and_the_water_their_reaction():
    x, v, kind, phase, parcel, top, nbr, cnt = scene()
    n0, rate, acc = drag_of(x, v, kind, phase, top, nbr, cnt)
    assert np.all(rate[parcel] > 0.0) and np.all(rate[~parcel] == 0.0)  # the bed's grains are sheared by E5 instead
    np.testing.assert_allclose(rate[parcel], di_felice(0.5) / n0, rtol=1e-12)  # the slip: 0.5 m/s on every grain
    water = kind == Kind.FLUID
    for j in np.flatnonzero(parcel):  # a_j = beta a_w (u_w - u_j) / rho_b, a_w = sum_water W_ij / n0
        r = np.hypot(*(x[water] - x[j]).T)
        share = weight_of_distances(r[r < RE], RE, CUBIC).sum() / n0
        assert 0.0 < share < 1.0
        assert acc[j, 0] == pytest.approx(di_felice(0.5) * share * 0.5 / RHO0[1], rel=1e-12)
        assert acc[j, 1] == 0.0
    far = np.hypot(x[:, 0] - 0.15, x[:, 1] - 0.125) > 0.016 * math.sqrt(2) + RE
    assert np.all(acc[far] == 0.0) and np.all(acc[water & ~far, 0] <= 0.0)
    momentum = (RHO0[phase] * acc[:, 0]).sum()  # per dl^2
    assert abs(momentum) < 1e-12 * (RHO0[1] * np.abs(acc[parcel, 0])).sum()
    power = (RHO0[phase] * (acc * v).sum(axis=1)).sum()
    assert power < 0.0  # the water loses more than the grains gain: a drag only dissipates


def test_a_pair_only_dissipates_in_any_motion():
    x, v, kind, phase, parcel, top, nbr, cnt = scene()
    rng = np.random.default_rng(3)
    v = rng.normal(0.0, 0.3, v.shape)
    _, rate, acc = drag_of(x, v, kind, phase, top, nbr, cnt)
    assert np.count_nonzero(rate) == parcel.sum()
    assert np.abs((RHO0[phase, None] * acc).sum(axis=0)).max() < 1e-12 * (RHO0[phase, None] * np.abs(acc)).sum()
    assert (RHO0[phase] * (acc * v).sum(axis=1)).sum() < 0.0


def test_the_option_runs_the_term_and_reports_its_work():
    case = load_case(EROSIONAL, ["materials.pvc_bed.erosion.drag=di_felice"])
    plan = build_plan(case)
    assert plan.interphase_drag and not build_plan(load_case(EROSIONAL)).interphase_drag
    assert "interphase drag" in [t["term"] for t in describe(plan)]
    er = from_case(case).erosion
    assert er.drag.tolist() == [0, 1] and er.phi.tolist() == [0.0, 0.58] and er.nu_w == pytest.approx(1e-6)


def test_a_drag_the_explicit_step_cannot_hold_is_refused_naming_the_field():
    fine = ["materials.pvc_bed.erosion.drag=di_felice", "materials.pvc_bed.erosion.grain_diameter=2.0e-5"]
    with pytest.raises(ValueError, match=r"materials\.pvc_bed\.erosion\.drag: .* unstable"):
        from_case(load_case(EROSIONAL, fine))  # silt: Stokes' drag relaxes it in ~1e-5 s, under two steps
    from_case(load_case(EROSIONAL, fine[:1]))  # the pellets: relaxed in ~0.01 s against dt ~ 5e-5 s
