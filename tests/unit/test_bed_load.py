"""The sub-grid bed load (model E7, ``erosion.bed_load``): an Exner balance between strips that moves each strip's
column of held grains as a whole.  Checked on a hand-made row of strips: a uniform flux moves nothing, a flux that
grows along x lowers the bed upstream and raises it downstream by exactly the bed volume carried, a column keeps its
spacing, half-spacing offsets trade a bottom grain without moving the surface, and the sheet law's flux."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wcmps_cli.codes import Kind
from wcmps_cli.config import load_case
from wcmps_cli.config.loader import CaseError
from wcmps_cli.integrator.plan import build_plan
from wcmps_cli.params import bed_load_law
from wcmps_cli.physics import bed_mobility as bm
from wcmps_cli.physics.rheology import bin_strips

from ..helpers import EROSIONAL

pytestmark = pytest.mark.unit

DL, N_STRIPS, N_SED, N_WATER = 0.01, 8, 4, 6
RHO = np.array([1540.0, 1000.0])  # phase 0 sediment, phase 1 water [kg/m^3]
G = -9.81


def bed_row(periodic=False):
    """N_STRIPS strips of N_SED held grains from y = dl/2 under N_WATER water rows; the per-strip data of
    bed_shields_number set by hand: every strip has a pair (lowest water particle, surface grain)."""
    xs, kinds = [], []
    for s in range(N_STRIPS):
        for r in range(N_SED + N_WATER):
            xs.append(((s + 0.5) * DL, (r + 0.5) * DL))
            kinds.append(Kind.SEDIMENT if r < N_SED else Kind.FLUID)
    x = np.array(xs)
    kind = np.array(kinds, np.int8)
    order = np.argsort(kind, kind="stable")  # storage order: fluid first
    x, kind = x[order], kind[order]
    phase = np.where(kind == Kind.SEDIMENT, 0, 1).astype(np.int8)
    v = np.zeros_like(x)
    v[kind == Kind.FLUID, 0] = 1.0
    start, strip_order = np.zeros(N_STRIPS + 1, np.int32), np.zeros(len(x), np.int32)
    bin_strips(x, len(x), 0.0, DL, start, strip_order)
    pair = np.full((N_STRIPS, 2), -1, np.int64)
    top = np.zeros(N_STRIPS)
    for s in range(N_STRIPS):
        members = strip_order[start[s] : start[s + 1]]
        sed = members[kind[members] == Kind.SEDIMENT]
        wat = members[kind[members] == Kind.FLUID]
        pair[s] = (wat[np.argmin(x[wat, 1])], sed[np.argmax(x[sed, 1])])
        top[s] = x[pair[s, 1], 1] + 0.5 * DL
    held = (kind == Kind.SEDIMENT).astype(np.int8)
    depth = np.full(N_STRIPS, N_WATER * DL)  # the water rows from the bed's surface to (N_SED + N_WATER) dl
    speed = np.hypot(v[pair[:, 0], 0] - v[pair[:, 1], 0], v[pair[:, 0], 1] - v[pair[:, 1], 1])  # E2's |u_w - u_b|
    return dict(x=x, v=v, kind=kind, phase=phase, start=start, order=strip_order, pair=pair, top=top, held=held,
                depth=depth, speed=speed, load=np.full((N_STRIPS, 2), np.nan),
                period=N_STRIPS * DL if periodic else 0.0)  # fmt: skip


def carry(row, theta, offset, law=1, rate=1e-3, sheet=0.0, threshold=0.0, slope=0.0, half_width=0, dt=0.01):
    """One call of carry_bed_load on ``row`` with Shields numbers ``theta`` (the bed shear along +x)."""
    stress = np.zeros((len(row["x"]), 3))
    shear = np.column_stack([np.ones(N_STRIPS), np.zeros(N_STRIPS)])
    tab = lambda a: np.array([a, 0.0])  # noqa: E731  (phase 0 carries, water does not)
    return bm.carry_bed_load(
        row["x"], row["v"], stress, row["held"], row["kind"], row["phase"], RHO, DL, 0.0, G, dt, row["period"],
        np.array([law, 0]), tab(rate), tab(sheet), tab(threshold), tab(slope), half_width, row["pair"],
        np.asarray(theta, float), shear, row["top"], row["depth"], row["speed"], offset, row["start"], row["order"],
        row["load"],
    )  # fmt: skip


def strip_of(x):
    return np.floor(x[:, 0] / DL).astype(int)


def test_a_uniform_flux_on_a_periodic_bed_moves_nothing():
    row = bed_row(periodic=True)
    x0 = row["x"].copy()
    offset = np.zeros((N_STRIPS, 2))
    lift, exchanges = carry(row, np.full(N_STRIPS, 0.3), offset)
    assert exchanges == 0 and lift == 0.0
    np.testing.assert_allclose(row["load"][:, 0], 1e-3 * 0.3**1.5, rtol=1e-12)  # every face carries the law's flux
    np.testing.assert_array_equal(row["load"][:, 1], 0.0)  # law 1 with sheet = 0: a sheet of no depth
    np.testing.assert_array_equal(row["x"], x0)
    np.testing.assert_array_equal(offset, 0.0)


def test_a_growing_flux_lowers_the_bed_upstream_raises_it_downstream_and_keeps_its_volume():
    row = bed_row()
    x0 = row["x"].copy()
    offset = np.zeros((N_STRIPS, 2))
    theta = np.linspace(0.1, 0.5, N_STRIPS)  # flux grows along x: the bed erodes, the last strip takes the load
    dt, rate = 0.01, 1e-3
    lift, _ = carry(row, theta, offset, rate=rate, dt=dt)
    q = rate * theta**1.5
    expected = np.zeros(N_STRIPS)
    expected[:-1] -= dt * q[:-1] / DL  # upwind faces, none at the closed right end
    expected[1:] += dt * q[:-1] / DL
    np.testing.assert_allclose(offset.sum(axis=1), expected, rtol=1e-12, atol=1e-15)  # moved + not yet moved
    assert abs(offset.sum()) < 1e-15  # the bed's volume is carried, not made
    quantum = bm.BED_LOAD_QUANTUM * DL
    moved = np.abs(expected) >= quantum
    assert moved.any() and not moved.all()  # both cases occur on this row
    np.testing.assert_array_equal(offset[moved, 1], 0.0)
    np.testing.assert_array_equal(offset[~moved, 0], 0.0)  # a change below the quantum waits
    sed = row["kind"] == Kind.SEDIMENT
    dy = row["x"][:, 1] - x0[:, 1]
    np.testing.assert_array_equal(row["x"][:, 0], x0[:, 0])  # grains move only up or down
    np.testing.assert_allclose(dy[sed], offset[strip_of(x0)[sed], 0], rtol=1e-12, atol=1e-15)  # whole columns
    np.testing.assert_array_equal(dy[~sed], 0.0)  # the water is left to the flow
    assert lift == pytest.approx(-(RHO[0] * DL * DL * G * dy[sed]).sum())
    assert np.all(row["held"][sed][dy[sed] != 0.0] == 0)  # moved grains do not reuse their sums next step


def test_the_slope_term_carries_load_down_a_slope():
    row = bed_row()
    row["top"] += 0.02 * np.arange(N_STRIPS) * DL  # a bed rising along x at 2 %
    offset = np.zeros((N_STRIPS, 2))
    carry(row, np.full(N_STRIPS, 0.3), offset, slope=1.0 / math.tan(math.radians(30.0)))
    plain = np.zeros((N_STRIPS, 2))
    carry(bed_row(), np.full(N_STRIPS, 0.3), plain)
    level, plain_level = offset.sum(axis=1), plain.sum(axis=1)
    assert level[0] > plain_level[0] and level[-1] < plain_level[-1]  # less carried up the slope


def test_half_spacing_offsets_trade_a_bottom_grain_and_leave_the_surface():
    row = bed_row()
    offset = np.zeros((N_STRIPS, 2))
    offset[2, 0], offset[5, 0] = -0.6 * DL, 0.6 * DL
    sed = row["kind"] == Kind.SEDIMENT
    surface0 = [row["x"][sed & (strip_of(row["x"]) == s), 1].max() for s in range(N_STRIPS)]
    lowest5 = row["x"][sed & (strip_of(row["x"]) == 5), 1].min()
    lift, exchanges = carry(row, np.zeros(N_STRIPS), offset)  # no flux: only the trade
    assert exchanges == 1
    np.testing.assert_allclose(offset[[2, 5], 0], [0.4 * DL, -0.4 * DL])
    counts = np.bincount(strip_of(row["x"])[sed], minlength=N_STRIPS)
    assert counts[2] == N_SED - 1 and counts[5] == N_SED + 1
    surface = [row["x"][sed & (strip_of(row["x"]) == s), 1].max() for s in range(N_STRIPS)]
    np.testing.assert_array_equal(surface, surface0)
    assert row["x"][sed & (strip_of(row["x"]) == 5), 1].min() == pytest.approx(lowest5 - DL)
    assert lift == pytest.approx(-RHO[0] * DL * DL * G * (lowest5 - DL - 0.5 * DL))


def test_the_sheet_law_carries_the_coulomb_sheet_at_the_water_speed_by_the_clear_water_share():
    row = bed_row(periodic=True)
    offset = np.zeros((N_STRIPS, 2))
    rate = 0.0035 / (0.58 * math.tan(math.radians(30.0)))  # d / (phi_s tan phi) [m]
    theta = np.zeros(N_STRIPS)
    theta[3] = 0.3  # one strip carries: h_s = 6.3 mm under 6 cm of water at 1 m/s
    dt = 1e-3
    carry(row, theta, offset, law=2, sheet=rate, threshold=0.043, dt=dt)
    h_s, h = rate * (0.3 - 0.043), N_WATER * DL  # the sheet's depth under the water's, above the bed's surface
    assert offset[3].sum() == pytest.approx(-dt * h_s * (1.0 - h_s / h) * 1.0 / DL)
    assert offset[4].sum() == pytest.approx(-offset[3].sum())
    assert row["load"][3, 1] == pytest.approx(h_s)  # the sheet's depth, for the analysis
    assert row["load"][3, 0] == pytest.approx(h_s * (1.0 - h_s / h))  # the face downstream of it carries q
    deep = np.zeros((N_STRIPS, 2))
    theta[3] = 1.5 * N_WATER * DL / rate  # a sheet deeper than the water: no clear water drives it, no load
    carry(bed_row(periodic=True), theta, deep, law=2, sheet=rate, dt=dt)
    np.testing.assert_array_equal(deep, 0.0)
    slow = np.zeros((N_STRIPS, 2))
    carry(bed_row(periodic=True), np.full(N_STRIPS, 0.04), slow, law=2, sheet=rate, threshold=0.043, dt=dt)
    np.testing.assert_array_equal(slow, 0.0)  # below the critical Shields number the bed rests


def test_the_case_option_sets_the_law_and_holds_the_bed():
    case = load_case(EROSIONAL, ["materials.pvc_bed.erosion.bed_load=sheet", "numerics.dl=0.01"])
    assert build_plan(case).bed_load
    bed = case.materials["pvc_bed"]
    coulomb = 0.0035 / (bed.solid_fraction * math.tan(math.radians(bed.friction_angle)))
    law, rate, sheet, threshold = bed_load_law(bed, 9.81, 1000.0, 0.043)
    assert law == 2 and threshold == 0.043  # the bed's critical Shields number
    assert rate == 0.0 and sheet == pytest.approx(coulomb)
    law, rate, sheet, threshold = bed_load_law(
        load_case(EROSIONAL, ["materials.pvc_bed.erosion.bed_load=meyer_peter_mueller"]).materials["pvc_bed"],
        9.81,
        1000.0,
        0.043,
    )
    assert (law, threshold) == (1, 0.047) and sheet == pytest.approx(coulomb)  # the law's own threshold
    assert rate == pytest.approx(8.0 * math.sqrt(0.54 * 9.81 * 0.0035**3) / bed.solid_fraction)
    assert build_plan(load_case(EROSIONAL)).bed_load  # the case ships with it (session 20)
    assert not build_plan(load_case(EROSIONAL, ["materials.pvc_bed.erosion.bed_load=none"])).bed_load
    with pytest.raises(CaseError, match="bed_load"):
        load_case(EROSIONAL, ["materials.pvc_bed.erosion.bed_load=dunes"])
