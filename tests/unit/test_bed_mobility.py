"""A rigid bed eroded at its surface (model section 6, E1-E4): the Shields curve, the strip's Shields number,
which grains rest, the case checks and the plan."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wcmps_cli.codes import Kind
from wcmps_cli.config import load_case
from wcmps_cli.config.loader import CaseError
from wcmps_cli.integrator.plan import build_plan, describe, viscous_integration
from wcmps_cli.params import from_case
from wcmps_cli.physics import bed_mobility as bm
from wcmps_cli.physics.rheology import bin_strips

from ..helpers import EROSIONAL

NO_NORMAL = np.zeros((0, 2))  # the particle form of the phase interface: no normals read

pytestmark = pytest.mark.unit

ERODES = "materials.pvc_bed.erosion={grain_diameter: 0.0035}"
DL, RHO_W, W = 0.01, 1000.0, 18.5409  # spacing [m], water [kg/m^3], (rho_g - rho_w) g d of the PVC pellets [Pa]


def test_van_rijn_curve_is_continuous_and_gives_the_pellets_threshold():
    for d_star in (4.0, 10.0, 20.0, 150.0):  # the published fit is piecewise: its pieces meet within 5 %
        lo, hi = bm.van_rijn_critical_shields(d_star * (1 - 1e-9)), bm.van_rijn_critical_shields(d_star * (1 + 1e-9))
        assert abs(hi - lo) < 0.05 * lo
    d_star = bm.dimensionless_grain_size(0.0035, 1540.0, 1000.0, 1e-6, 9.81)
    assert d_star == pytest.approx(0.0035 * (0.54 * 9.81 / 1e-12) ** (1 / 3))
    assert bm.van_rijn_critical_shields(d_star) == pytest.approx(0.013 * d_star**0.29)
    assert 0.04 < bm.van_rijn_critical_shields(d_star) < 0.045  # PVC pellets, D* = 61
    assert bm.van_rijn_critical_shields(500.0) == 0.055


def column(n_sed, water_heights, u_water, dl=DL):
    """One strip: n_sed sediment rows at rest from y = dl/2, water particles at the given heights above the bed
    surface (n_sed dl) moving at u_water [m/s]."""
    y = np.concatenate([(np.arange(n_sed) + 0.5) * dl, n_sed * dl + np.asarray(water_heights, float)])
    n = y.size
    x = np.column_stack([np.full(n, 0.5 * dl), y])
    v = np.zeros((n, 2))
    v[n_sed:, 0] = u_water
    kind = np.array([Kind.SEDIMENT] * n_sed + [Kind.FLUID] * (n - n_sed), np.int8)
    phase = np.array([0] * n_sed + [1] * (n - n_sed), np.int8)
    return x, v, kind, phase


ERODE = np.array([1, 0])  # phase 0 (the sediment of column()) erodes, phase 1 (water) does not


def shields(x, v, kind, phase, ks=0.0105, depth_law=0, dl=DL):
    start, order = np.zeros(2, np.int32), np.zeros(len(x), np.int32)
    bin_strips(x, len(x), 0.0, dl, start, order)
    top, theta, pair, shear = np.zeros(1), np.zeros(1), np.zeros((1, 2), np.int64), np.zeros((1, 2))
    depth, speed = np.zeros(1), np.zeros(1)
    bm.bed_shields_number(
        x, v, kind, phase, dl, ERODE, np.array([W, 1.0]), np.array([ks, 1.0]), np.array([depth_law, 0]), RHO_W,
        start, order, top, theta, pair, shear, depth, speed,
    )  # fmt: skip
    shields.pair, shields.shear, shields.depth, shields.speed = pair[0], shear[0], depth[0], speed[0]
    return top[0], theta[0]


def test_shields_number_follows_the_log_law_of_the_lowest_water_particle():
    x, v, kind, phase = column(5, [0.5 * DL, 1.5 * DL], 0.8)
    top, theta = shields(x, v, kind, phase)
    assert top == pytest.approx(5 * DL)
    u_star = bm.KARMAN * 0.8 / math.log(30 * 0.5 * DL / 0.0105)
    assert theta == pytest.approx(RHO_W * u_star**2 / W, rel=1e-12)
    # the pair and the shear stress along u_w - u_b that the wall function (E5) applies
    assert list(shields.pair) == [5, 4]
    np.testing.assert_allclose(shields.shear, [RHO_W * u_star**2, 0.0], rtol=1e-12)
    # the relative speed counts: a surface grain moving with the water feels no shear
    v[4, 0] = 0.8
    assert shields(x, v, kind, phase)[1] == pytest.approx(0.0, abs=1e-15)


def test_depth_averaged_log_law_takes_the_water_depth_and_not_the_spacing():
    # Keulegan's law: u* = kappa U / ln(11 h / k_s), h the water depth above the bed surface
    depth = 0.04
    for dl in (DL, DL / 2, DL / 4):  # the same 4 cm of water moving as a plug at 0.8 m/s over 5 cm of bed
        n = round(depth / dl)
        x, v, kind, phase = column(round(0.05 / dl), (np.arange(n) + 0.5) * dl, 0.8, dl=dl)
        theta = shields(x, v, kind, phase, depth_law=1, dl=dl)[1]
        u_star = bm.KARMAN * 0.8 / math.log(11 * depth / 0.0105)
        assert theta == pytest.approx(RHO_W * u_star**2 / W, rel=1e-9)
        assert shields.depth == pytest.approx(depth, rel=1e-12)  # the h it used, kept for the bed load (E7)
        # the first-particle law's height z = dl/2 falls with dl, and its Shields number rises
        first = shields(x, v, kind, phase, dl=dl)[1]
        assert first == pytest.approx(RHO_W * (bm.KARMAN * 0.8 / max(math.log(15 * dl / 0.0105), 1)) ** 2 / W)


def test_the_depth_mean_law_takes_the_strips_mean_water_velocity():
    """shear_velocity: depth_mean is Keulegan's law with his U, the depth-mean velocity: over a sheared column
    (u rising linearly from the bed) it is the column's mean, not the lowest particle's speed, that sets u*."""
    dl, depth = DL, 0.04
    n = round(depth / dl)
    heights = (np.arange(n) + 0.5) * dl
    x, v, kind, phase = column(5, heights, 0.0, dl=dl)
    water = kind == Kind.FLUID
    v[water, 0] = 0.5 + 10.0 * heights  # 0.55 m/s at the lowest particle, 0.7 m/s on the mean (dl = 1 cm)
    v[4, 0] = 0.05  # the surface grain creeps: the law takes the relative speed
    mean_du = v[water, 0].mean() - 0.05
    theta = shields(x, v, kind, phase, depth_law=bm.SHEAR_VELOCITY_LAWS["depth_mean"], dl=dl)[1]
    u_star = bm.KARMAN * mean_du / math.log(11 * depth / 0.0105)
    assert theta == pytest.approx(RHO_W * u_star**2 / W, rel=1e-12)
    assert shields.speed == pytest.approx(mean_du, rel=1e-12) and list(shields.pair) == [5, 4]
    # the plug form takes the lowest particle's speed: 0.63 of the shear here
    low_du = v[water, 0].min() - 0.05
    plug = shields(x, v, kind, phase, depth_law=bm.SHEAR_VELOCITY_LAWS["depth_averaged"], dl=dl)[1]
    assert plug == pytest.approx(theta * (low_du / mean_du) ** 2, rel=1e-12) and plug < 0.7 * theta
    assert shields.speed == pytest.approx(low_du, rel=1e-12)


def test_no_shear_without_water_on_the_bed_or_under_a_splash():
    x, v, kind, phase = column(5, [], 0.0)
    top, theta = shields(x, v, kind, phase)
    assert top == pytest.approx(5 * DL) and theta == 0.0
    x, v, kind, phase = column(5, [3.0 * DL], 2.0)  # a drop 3 dl up
    assert shields(x, v, kind, phase)[1] == 0.0
    x, v, kind, phase = column(5, [0.5 * DL], 2.0)
    phase[:5] = 1  # a sediment of a phase that does not erode
    assert shields(x, v, kind, phase)[1] == 0.0 and list(shields.pair) == [-1, -1]


def test_a_grain_in_the_water_is_not_the_bed_surface():
    x, v, kind, phase = column(5, [0.5 * DL, 1.5 * DL], 0.8)
    x = np.vstack([x, [0.5 * DL, 5 * DL + 2.5 * DL]])  # a suspended grain above the lowest water particle
    v = np.vstack([v, [0.5, 0.0]])
    kind = np.append(kind, np.int8(Kind.SEDIMENT))
    phase = np.append(phase, np.int8(0))
    top, _ = shields(x, v, kind, phase)
    assert top == pytest.approx(5 * DL)


def held_rows(
    x, v, kind, phase, theta, top, depth=0.0, rest=0.03, theta_c=0.043, dl=DL, held=None, stood=None, sheet=10.0
):
    held = np.zeros(len(x), np.int8) if held is None else held
    stood = np.zeros(len(x), np.int8) if stood is None else stood
    bm.hold_resting_bed(
        x, v, kind, phase, len(x), 0.0, dl, np.array([1, 0]), np.array([0.0035, 1.0]), np.array([theta_c, np.inf]),
        np.array([depth, 0.0]), np.array([sheet, 0.0]), np.array([rest, 0.0]), np.array([top]), np.array([theta]),
        held, stood,
    )  # fmt: skip
    return held


def test_only_the_mobile_layer_of_a_sheared_bed_is_free():
    x, v, kind, phase = column(8, [0.5 * DL], 0.8)
    # theta = 1.2: sheet-flow layer 10 theta d = 4.2 cm: the rows at depths 0.5-3.5 dl are free, deeper ones held
    held = held_rows(x, v, kind, phase, theta=1.2, top=8 * DL)
    np.testing.assert_array_equal(held[:8], [1] * 4 + [0] * 4)
    assert held[8] == 0  # the water is never held
    # a weak flow: the layer is at least one spacing (the surface row)
    held = held_rows(x, v, kind, phase, theta=0.05, top=8 * DL)
    np.testing.assert_array_equal(held[:8], [1] * 7 + [0])
    # a fixed mobile depth (its phase's sheet coefficient is 0, as params.sheet_coefficient gives it)
    held = held_rows(x, v, kind, phase, theta=1.0, top=8 * DL, depth=0.02, sheet=0.0)
    np.testing.assert_array_equal(held[:8], [1] * 6 + [0] * 2)


def test_the_coulomb_mobile_layer_is_as_deep_as_the_bed_shear_can_shear():
    """mobile_depth: coulomb, delta = theta d / (phi_s tan phi): the depth at which the Coulomb strength of the bed,
    tan phi (rho_g - rho_w) g phi_s b, equals the bed shear theta (rho_g - rho_w) g d.  The shipped PVC bed (phi_s
    0.58, 27 deg) gets delta / (theta d) = 3.38; at theta = 1.5 that is 1.77 cm, so the rows at depths 0.5 and 1.5
    dl are free and the rest held (Sumer's 10 theta d, 5.25 cm, frees five); sheet_flow keeps 10."""
    sheet = from_case(load_case(EROSIONAL)).erosion.sheet_coefficient
    coulomb = from_case(load_case(EROSIONAL, ["materials.pvc_bed.erosion.mobile_depth=coulomb"]))
    k = coulomb.erosion.erodes.tolist().index(1)
    assert sheet[k] == 10.0
    fixed = from_case(load_case(EROSIONAL, ["materials.pvc_bed.erosion.mobile_depth=0.02"])).erosion
    assert (fixed.mobile_depth[k], fixed.sheet_coefficient[k]) == (0.02, 0.0)  # one of the two is 0
    assert coulomb.erosion.sheet_coefficient[k] == pytest.approx(1.0 / (0.58 * math.tan(math.radians(27.0))))
    x, v, kind, phase = column(8, [0.5 * DL], 0.8)
    held = held_rows(x, v, kind, phase, theta=1.5, top=8 * DL, sheet=coulomb.erosion.sheet_coefficient[k])
    np.testing.assert_array_equal(held[:8], [1] * 6 + [0] * 2)
    np.testing.assert_array_equal(held_rows(x, v, kind, phase, theta=1.5, top=8 * DL)[:8], [1] * 3 + [0] * 5)


def test_a_coulomb_mobile_layer_needs_a_friction():
    with pytest.raises(CaseError, match="mobile_depth: coulomb needs the bed's friction"):
        load_case(
            EROSIONAL,
            [
                "materials.pvc_bed.erosion.mobile_depth=coulomb",
                "materials.pvc_bed.rheology.yield_stress.friction_angle=0.0",
                "materials.pvc_bed.rheology.yield_stress.cohesion=10.0",
            ],
        )


def test_below_the_threshold_the_bed_rests_and_moving_grains_keep_moving_until_slow():
    x, v, kind, phase = column(6, [0.5 * DL], 0.1)
    v[:6, 0] = [0.0, 0.0, 0.0, 0.01, 0.2, 0.0]  # grain 3 slower than the rest speed, grain 4 sliding
    held = held_rows(x, v, kind, phase, theta=0.01, top=6 * DL)
    np.testing.assert_array_equal(held[:6], [1, 1, 1, 1, 0, 1])
    assert v[3, 0] == 0.0 and v[4, 0] == 0.2  # held grains are stopped, the sliding one keeps its speed
    # grains above the surface (in the water) are free whatever their speed
    held = held_rows(x, v, kind, phase, theta=0.0, top=2 * DL)
    np.testing.assert_array_equal(held[:6], [1, 1, 0, 0, 0, 0])


def test_a_grain_stood_still_when_it_was_held_in_this_step_and_the_last():
    x, v, kind, phase = column(6, [0.5 * DL], 0.1)
    held, stood = np.zeros(len(x), np.int8), np.full(len(x), 7, np.int8)
    held_rows(x, v, kind, phase, theta=0.01, top=6 * DL, held=held, stood=stood)  # the first step: all held now
    assert held[:6].all() and not stood.any()
    v[4, 0] = 0.2  # grain 4 starts sliding: free from now on
    held_rows(x, v, kind, phase, theta=0.01, top=6 * DL, held=held, stood=stood)
    np.testing.assert_array_equal(stood[:6], [1, 1, 1, 1, 0, 1])
    assert stood[6:].sum() == 0  # the water never stands still in this sense


def test_the_bed_shear_conserves_the_momentum_of_the_pair():
    x, v, kind, phase = column(3, [0.5 * DL], 1.0)
    shields(x, v, kind, phase)
    acc = np.zeros((4, 2))
    rho0 = np.array([1313.2, RHO_W])
    bm.add_bed_shear(shields.pair[None, :], shields.shear[None, :], rho0, phase, DL, acc)
    tau = shields.shear[0]
    assert acc[3, 0] == pytest.approx(-tau / (RHO_W * DL)) and acc[2, 0] == pytest.approx(tau / (1313.2 * DL))
    assert rho0[phase] @ acc[:, 0] == pytest.approx(0.0, abs=1e-12 * tau / DL)
    np.testing.assert_array_equal(acc[:2], 0.0)


def test_hold_rows_sets_the_acceleration_of_held_rows_only():
    acc = np.ones((3, 2))
    bm.hold_rows(np.array([0, 1, 0], np.int8), acc, 0.0, 9.81, 3)
    np.testing.assert_array_equal(acc, [[1, 1], [0, 9.81], [1, 1]])


def test_erosion_constants_plan_and_step_description():
    case = load_case(EROSIONAL, ["numerics.dl=0.02", ERODES])
    prm = from_case(case)
    k = list(case.materials).index("pvc_bed")
    er = prm.erosion
    assert er.erodes[k] == 1 and er.erodes[1 - k] == 0
    assert er.theta_c[k] == pytest.approx(0.0428, abs=5e-4)
    assert er.roughness[k] == pytest.approx(3 * 0.0035)
    assert er.submerged_weight[k] == pytest.approx((1540.0 - 1000.0) * 9.81 * 0.0035)
    assert er.rest_speed[k] == pytest.approx(math.sqrt(er.theta_c[k] * 0.54 * 9.81 * 0.0035))
    plan = build_plan(case)
    assert plan.erosion and not plan.bed_shear
    assert build_plan(load_case(EROSIONAL, ["numerics.dl=0.02"])).bed_shear  # the case as shipped
    assert "bed mobility" in [s["term"] for s in describe(plan)]
    assert not build_plan(load_case(EROSIONAL, ["numerics.dl=0.02", "materials.pvc_bed.erosion=null"])).erosion
    auto = load_case(EROSIONAL, ["numerics.dl=0.02", ERODES, "numerics.viscous_integration=auto"])
    assert viscous_integration(auto)[0] == "explicit"


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        (["materials.water.erosion={grain_diameter: 0.001}"], "only for a sediment given by its grains"),
        ([ERODES, "numerics.viscous_integration=implicit"], "viscous_integration: explicit"),
        ([ERODES, "numerics.viscosity_mean=arithmetic"], "harmonic or own"),
        (["materials.pvc_bed.erosion={grain_diameter: 0.0035, mobile_depth: -1.0}"], "must be > 0"),
        (
            [
                "materials.pvc_bed.saturated=false",
                "materials.pvc_bed.volume_fraction=0.5",
                "materials.pvc_bed.grain_density=2000.0",
            ],
            "bulk density must differ",
        ),
        (["materials.pvc_bed.erosion={grain_diameter: 0.0}"], "grain_diameter"),
    ],
)
def test_bad_erosion_input_names_the_field(overrides, message):
    with pytest.raises(CaseError, match=message):
        load_case(EROSIONAL, ["numerics.dl=0.02", *overrides])


def grains_under_water(seed):
    """A perturbed 12 x 12 lattice, grains (phase 0) below 0.06 m and water (phase 1) above, random u and p, a
    random 60 % of the grains marked, and its neighbour rows (re = 3.1 dl, cubic kernel)."""
    from wcmps_cli.codes import Kernel
    from wcmps_cli.operators.weights import lattice_constants

    from ..helpers import neighbour_rows

    rng = np.random.default_rng(seed)
    g = (np.arange(12) + 0.5) * DL
    x = np.array([(a, b) for a in g for b in g]) + 0.05 * DL * rng.standard_normal((144, 2))
    n = len(x)
    kind = np.where(x[:, 1] < 0.06, Kind.SEDIMENT, Kind.FLUID).astype(np.int8)
    phase = (kind == Kind.FLUID).astype(np.int8)
    v, p = rng.standard_normal((n, 2)), 1e3 * rng.random(n)
    marked = ((kind == Kind.SEDIMENT) & (rng.random(n) < 0.6)).astype(np.int8)
    re, cubic = 3.1 * DL, int(Kernel.CUBIC)
    n0, lam = lattice_constants(DL, re, cubic)
    nbr, cnt = neighbour_rows(x, n, re)
    return x, kind, phase, v, p, marked, re, cubic, n0, lam, nbr, cnt


def test_pair_loops_skip_held_rows_and_leave_the_others_bit_identical():
    """The held rows' accelerations are overwritten by the step, so the viscous and pressure loops skip them (E4)."""
    from wcmps_cli.codes import PressureGradient, ViscosityMean
    from wcmps_cli.physics.multiphase import pressure_acceleration_multiphase
    from wcmps_cli.physics.rheology import mean_coefficients, viscous_acceleration_variable

    x, kind, phase, v, p, held, re, cubic, n0, lam, nbr, cnt = grains_under_water(5)
    n = len(x)
    mu = np.where(phase == 0, 2.0, 1e-3)
    rho0, mean = np.array([1313.2, 1000.0]), mean_coefficients(ViscosityMean.HARMONIC)
    for skip in (False, True):
        visc, grad = np.full((n, 2), np.nan), np.full((n, 2), np.nan)
        viscous_acceleration_variable(
            v, x, kind, phase, mu, rho0, nbr, cnt, n, re, cubic, 0.0, n0, lam, 2, np.full(2, 1e-4), False, mean, held,
            skip, False, visc,
        )  # fmt: skip
        pressure_acceleration_multiphase(  # the plain form: the MIN form's shift leaves held grains out (below)
            p, x, kind, phase, nbr, cnt, n, re, cubic, 0.0, n0, 2, rho0, int(PressureGradient.PLAIN), held, skip,
            NO_NORMAL, False, False, grad,
        )  # fmt: skip
        if not skip:
            full_visc, full_grad = visc, grad
    free = held == 0
    np.testing.assert_array_equal(visc[free], full_visc[free])
    np.testing.assert_array_equal(grad[free], full_grad[free])
    assert np.all(visc[~free] == 0.0) and np.all(grad[~free] == 0.0)
    assert np.abs(full_visc[~free]).max() > 0.0  # the skipped rows had work to skip


def test_under_the_wall_function_the_water_rows_leave_the_held_grains_out_of_the_viscous_sum():
    """With ``bed_wall`` (E5 on) a water row's viscous sum is the one in which the held grains pass no shear, the
    sediment rows are unchanged, and a water row with no held neighbour is unchanged to round-off."""
    from wcmps_cli.codes import ViscosityMean
    from wcmps_cli.physics.elasticity import viscous_and_elastic_acceleration
    from wcmps_cli.physics.rheology import mean_coefficients, viscous_acceleration_variable

    x, kind, phase, v, _, held, re, cubic, n0, lam, nbr, cnt = grains_under_water(6)
    n = len(x)
    v[held == 1] = 0.0  # a held grain stands still
    mu = np.where(phase == 0, 2.0, 1e-3)
    rho0, mean, nu_art = np.array([1313.2, 1000.0]), mean_coefficients(ViscosityMean.HARMONIC), np.full(2, 1e-4)

    def variable(mu_, bed_wall):
        out = np.zeros((n, 2))
        viscous_acceleration_variable(
            v, x, kind, phase, mu_, rho0, nbr, cnt, n, re, cubic, 0.0, n0, lam, 2, nu_art, False, mean, held, True,
            bed_wall, out,
        )  # fmt: skip
        return out

    def fused(bed_wall):  # the same sum in the elastic pass, with no elastic phase
        out = np.zeros((n, 2))
        viscous_and_elastic_acceleration(
            v, np.zeros((n, 3)), x, kind, phase, mu, np.zeros(2), rho0, nbr, cnt, n, re, cubic, 0.0, n0, lam, 2,
            nu_art, False, mean, np.zeros((n, 3)), held, True, bed_wall, out,
        )  # fmt: skip
        return out

    coupled, walled = variable(mu, False), variable(mu, True)
    water = kind == Kind.FLUID
    held_neighbour = np.array([any(held[nbr[i, k]] for k in range(cnt[i])) for i in range(n)])
    # the harmonic mean with mu_j = 0 is a pair that passes no shear: the cut, computed another way
    cut = variable(np.where(held == 1, 0.0, mu), False)
    np.testing.assert_allclose(walled[water], cut[water], rtol=1e-12, atol=1e-12 * np.abs(cut).max())
    np.testing.assert_array_equal(walled[~water], coupled[~water])
    far = water & ~held_neighbour  # the same sum, by another copy of the loop (fastmath may reorder it)
    np.testing.assert_allclose(walled[far], coupled[far], rtol=1e-13, atol=1e-13 * np.abs(coupled).max())
    touched = water & held_neighbour
    assert touched.sum() >= 12 and np.abs(walled[touched] - coupled[touched]).min() > 0.0
    np.testing.assert_allclose(fused(True), walled, rtol=1e-9, atol=1e-9 * np.abs(walled).max())
    np.testing.assert_allclose(fused(False), coupled, rtol=1e-9, atol=1e-9 * np.abs(coupled).max())


def test_still_rows_need_the_particle_and_every_neighbour_at_rest_for_two_steps():
    """A row is still when its particle and each neighbour stood still: wall rows always, grains as they say."""
    from ..helpers import neighbour_rows

    g = (np.arange(10) + 0.5) * DL
    x = np.array([(a, b) for a in g for b in g])
    n = len(x)
    kind = np.full(n, Kind.SEDIMENT, np.int8)
    kind[x[:, 1] < DL] = Kind.WALL  # the bottom row is a wall
    gate = int(np.argmin(np.hypot(x[:, 0] - 9.5 * DL, x[:, 1] - 0.5 * DL)))  # a gate row in one corner
    kind[gate] = Kind.GATE
    stood = bm.stood_still_boundary(kind)
    assert stood[kind == Kind.WALL].all() and stood[gate] == 0 and not stood[kind == Kind.SEDIMENT].any()
    moving = int(np.argmin(np.hypot(x[:, 0] - 0.5 * DL, x[:, 1] - 9.5 * DL)))  # a grain that did not stand still
    stood[(kind == Kind.SEDIMENT) & (np.arange(n) != moving)] = 1
    re = 3.1 * DL
    nbr, cnt = neighbour_rows(x, n, re)
    out, calm = np.full(n, 7, np.int8), np.full(n, 7, np.int8)
    bm.still_rows(stood, np.ones(n, np.int8), nbr, cnt, n, out, calm)
    np.testing.assert_array_equal(calm, out)  # every pressure kept: the still rows are calm
    near = lambda i: np.hypot(*(x - x[i]).T) < re  # noqa: E731 - the row of i and i itself
    expect = ~(near(moving) | near(gate))
    np.testing.assert_array_equal(out, expect.astype(np.int8))
    assert 0 < expect.sum() < n and out[kind == Kind.WALL].any()


def test_still_rows_keep_their_sums_and_the_others_are_unchanged_bit_for_bit():
    """The rate and density passes skip the still rows' sums (kept from before); every other output is the same.
    The density pass marks the rows whose pressure it kept; a calm row takes its last p' (and the others leave the
    p' they summed for the next step)."""
    from wcmps_cli.physics.elasticity import corrected_strain_rate_and_pressure
    from wcmps_cli.physics.multiphase import density_and_pressure_multiphase

    x, kind, phase, v, p, still, re, cubic, n0, _, nbr, cnt = grains_under_water(3)
    n = len(x)
    rho0, none_skipped = np.array([1313.2, 1000.0]), np.zeros(2, np.int64)
    calm = still.copy()
    calm[np.flatnonzero(still)[::2]] = 0  # half of the still rows are calm
    p_last = np.full(n, 5.0)  # a calm row's p' of the last step, whatever it was
    out, flags, last = {}, {}, {}
    for skip in (False, True):
        rates = [np.full((n, 3), 7.0), np.full((n, 3), 7.0), np.full(n, 7.0), np.full(n, 7.0), np.full(n, 7.0)]
        dens = [np.full(n, 7.0), np.full(n, 7.0), np.full(n, 7.0)]
        flags[skip], last[skip] = np.full(n, 3, np.int8), p_last.copy()
        corrected_strain_rate_and_pressure(
            v, x, kind, phase, none_skipped, rho0, 0.0, -9.81, True, p, nbr, cnt, n, re, cubic, 0.0, n0, 2, False,
            still, calm, skip, *rates, last[skip],
        )  # fmt: skip
        density_and_pressure_multiphase(
            x, kind, phase, nbr, cnt, n, re, cubic, 0.0, n0, rho0, 20.0, 0.5, False, still, skip, *dens, flags[skip]
        )  # fmt: skip
        out[skip] = rates, dens
    np.testing.assert_array_equal(flags[True], still)  # the rows whose pressure the pass kept
    assert not flags[False].any()
    c = calm == 1
    assert np.all(out[True][0][4][c] == 5.0) and np.all(last[True][c] == 5.0)  # p' of the last step
    np.testing.assert_array_equal(out[True][0][4][~c], out[False][0][4][~c])  # the others sum p' again ...
    np.testing.assert_array_equal(last[True][~c], out[False][0][4][~c])  # ... and leave it for the next step
    out[True][0][4][c] = out[False][0][4][c]
    kept = still == 1
    for full, reused in zip(out[False][0][:4] + out[False][1], out[True][0][:4] + out[True][1], strict=True):
        np.testing.assert_array_equal(reused[~kept], full[~kept])
        assert np.all(reused[kept] == 7.0)  # left as they were
    np.testing.assert_array_equal(out[True][0][4], out[False][0][4])  # p' is summed again on every other row


def test_calm_rows_are_still_rows_whose_pressures_were_all_kept_and_ghosts_follow_their_wall_row():
    x, kind, phase, v, p, _, re, cubic, n0, _, nbr, cnt = grains_under_water(4)
    n = len(x)
    rng = np.random.default_rng(1)
    stood = (rng.random(n) < 0.97).astype(np.int8)
    kept = (rng.random(n) < 0.9).astype(np.int8)
    still, calm = np.full(n, 7, np.int8), np.full(n, 7, np.int8)
    bm.still_rows(stood, kept, nbr, cnt, n, still, calm)
    rows = [nbr[i, : cnt[i]] for i in range(n)]
    np.testing.assert_array_equal(still, [stood[i] and all(stood[r]) for i, r in enumerate(rows)])
    np.testing.assert_array_equal(calm, [still[i] and kept[i] and all(kept[r]) for i, r in enumerate(rows)])
    assert 0 < calm.sum() < still.sum()  # some still rows are calm, not all
    # ghosts: their wall row's flag while gravity is steady, 0 while it ramps; 1 without a wall row (p = 0)
    flags = np.array([1, 0, 9, 9, 9], np.int8)
    mirror = np.array([0, 1, -1])
    bm.keep_ghost_flags(flags, mirror, 2, True)
    np.testing.assert_array_equal(flags, [1, 0, 1, 0, 1])
    bm.keep_ghost_flags(flags, mirror, 2, False)
    np.testing.assert_array_equal(flags, [1, 0, 0, 0, 1])


def _bed(dl, slope, jitter, ncol=30, nrow=6, seed=0):
    """Sediment rows of a bed whose surface rises at ``slope``, jittered by ``jitter`` dl, one water row above."""
    rng = np.random.default_rng(seed)
    xs, kinds = [], []
    for c in range(ncol):
        x0 = (c + 0.5) * dl
        base = slope * x0
        for r in range(nrow):
            xs.append((x0, base + (r + 0.5) * dl))
            kinds.append(Kind.SEDIMENT)
        xs.append((x0, base + (nrow + 0.5) * dl))
        kinds.append(Kind.FLUID)
    x = np.array(xs)
    sed = np.array(kinds) == Kind.SEDIMENT
    x[sed] += rng.uniform(-jitter, jitter, (int(sed.sum()), 2)) * dl
    order = np.argsort(np.array(kinds), kind="stable")  # material rows: water first, as the state stores them
    return x[order], np.array(kinds, np.int8)[order]


@pytest.mark.parametrize("slope", [0.0, 0.2])
def test_bed_surface_normals_follow_the_bed_and_not_its_particles(slope):
    dl = 0.01
    x, kind = _bed(dl, slope, 0.25)
    n = len(x)
    ns = 30
    start, order = np.zeros(ns + 1, np.int32), np.zeros(n, np.int32)
    bin_strips(x, n, 0.0, dl, start, order)
    top = np.full(ns, -math.inf)
    for s in range(ns):
        rows = order[start[s] : start[s + 1]]
        sed = rows[kind[rows] == Kind.SEDIMENT]
        top[s] = x[sed, 1].max() + 0.5 * dl
    normal = np.zeros((n, 2))
    normal[:, 1] = 0.5  # a marker: rows the kernel leaves alone
    bm.bed_surface_normals(x, kind, n, 0.0, dl, 0.0, top, 4, 0.031, normal)
    strip = np.minimum((x[:, 0] / dl).astype(int), ns - 1)
    depth = top[strip] - x[:, 1]
    surface = (kind == Kind.SEDIMENT) & (depth < 0.031) & (depth >= 0.5 * dl - 1e-9 * dl)
    inner = surface & (strip >= 4) & (strip < ns - 4)
    tilt = np.degrees(np.arctan2(normal[inner, 0], -normal[inner, 1]))
    assert np.all(np.abs(np.hypot(*normal[surface].T) - 1.0) < 1e-12)
    assert abs(np.mean(tilt) - np.degrees(np.arctan(slope))) < 1.0  # the slope of the bed, towards it
    assert np.sqrt(np.mean((tilt - np.mean(tilt)) ** 2)) < 2.5  # the particle jitter of dl/4: kernel normals 12 deg
    assert np.all(normal[kind == Kind.FLUID, 1] == 0.5)  # water rows left alone
    assert np.all(normal[(kind == Kind.SEDIMENT) & (depth >= 0.031), 1] == 0.5)  # deep grains too


def test_the_stable_gradients_minimum_leaves_the_held_grains_out():
    """Koshizuka's p_hat_i, the minimum pressure in the kernel, is taken over the neighbours that move: a held
    grain's frozen pressure (0 deep in a bed under water) made the whole pressure of the water row above the bed
    a repulsion, which pushed the water along the bed (docs/numerics.md, "A push on the water next to a held bed")."""
    from wcmps_cli.physics.pressure import kernel_min_pressure

    x, kind, phase, v, p, held, re, cubic, n0, lam, nbr, cnt = grains_under_water(5)
    i = int(np.argmin(np.where(kind == Kind.FLUID, x[:, 1], np.inf)))  # the lowest water particle
    p = p.copy()
    p[i] = 900.0
    close = [j for j in nbr[i, : cnt[i]] if np.sum((x[j] - x[i]) ** 2) < re * re]
    grains = [j for j in close if held[j]]
    assert grains and any(not held[j] for j in close)
    p[grains] = 0.0  # the held grains in its kernel: a frozen pressure of 0
    moving = min([p[i]] + [p[j] for j in close if not held[j]])
    assert kernel_min_pressure(p, x, nbr, cnt, i, re * re, 0.0, held, True) == moving > 0.0
    assert kernel_min_pressure(p, x, nbr, cnt, i, re * re, 0.0, held, False) == 0.0  # without a held bed: all


SUSPENSION = ["materials.pvc_bed.erosion.bed_load=none", "materials.pvc_bed.erosion.mobile_rheology=suspension"]


def test_the_suspension_viscosity_is_krieger_doughertys_and_the_plan_runs_it():
    """E8: mu_w (1 - phi/0.64)^(-1.6): 0.0441 Pa s for the PVC bed (phi_s = 0.58) under water of 1e-3 Pa s."""
    prm = from_case(load_case(EROSIONAL, SUSPENSION))
    water, bed = 0, 1
    assert prm.erosion.suspension_mu[water] == 0.0
    assert prm.erosion.suspension_mu[bed] == pytest.approx(0.04414, rel=1e-3)  # (1 - 0.90625)^-1.6 = 44.14
    plan = build_plan(load_case(EROSIONAL, SUSPENSION))
    assert plan.suspension and "suspension" in [step["term"] for step in describe(plan)]
    assert not build_plan(load_case(EROSIONAL, ["materials.pvc_bed.erosion.bed_load=none"])).suspension


def test_the_suspension_needs_free_grains_and_a_packing_below_phi_m():
    with pytest.raises(CaseError, match=r"mobile_rheology: suspension needs bed_load: none"):
        load_case(EROSIONAL, ["materials.pvc_bed.erosion.mobile_rheology=suspension"])  # the shipped bed load
    with pytest.raises(CaseError, match=r"volume_fraction below the Krieger-Dougherty packing 0.64"):
        load_case(EROSIONAL, [*SUSPENSION, "materials.pvc_bed.volume_fraction=0.65"])


def test_only_the_free_grains_of_a_suspending_phase_lose_their_strength():
    """Rows: water, a held grain, a free grain, a free grain of a phase that keeps its law; one strip whose mobile
    layer holds the free grain's whole row (E8)."""
    kind = np.array([Kind.FLUID, Kind.SEDIMENT, Kind.SEDIMENT, Kind.SEDIMENT], np.int8)
    phase = np.array([0, 1, 1, 2], np.int64)
    held = np.array([0, 1, 0, 0], np.int8)
    x = np.array([[0.005, 0.3], [0.005, 0.1], [0.005, 0.195], [0.005, 0.195]])  # the surface row, dl = 1 cm
    mu = np.full(4, 7.0)
    tau = np.full(4, 50.0)
    d, sheet = np.full(3, 0.0035), np.full(3, 10.0)
    top, theta, theta_c = np.array([0.2]), np.array([0.5]), np.full(3, 0.043)  # delta = 10 theta d = 17.5 mm
    bm.suspend_free_grains(
        x, kind, phase, held, np.array([0.0, 0.044, 0.0]), 4, 0.0, 0.01, top, theta, theta_c, d, np.zeros(3), sheet,
        mu, tau,
    )  # fmt: skip
    np.testing.assert_array_equal(mu, [7.0, 7.0, 0.044, 7.0])
    np.testing.assert_array_equal(tau, [50.0, 50.0, 0.0, 50.0])


@pytest.mark.parametrize(
    ("depth", "theta", "share"),
    [
        (0.0025, 0.1, 0.7),  # the surface grain: delta = 10 theta d = 3.5 mm of its 5 mm row
        (0.0025, 0.2, 1.0),  # delta = 7 mm covers the row
        (0.0075, 0.2, 0.4),  # the second row: 2 of its 5 mm under the surface row are in the layer
        (0.0125, 0.2, 0.0),  # the third row: below the layer, keeps the law
        (0.0025, 0.04, 0.0),  # theta < theta_c: no layer; a grain still moving keeps the law (and comes to rest)
        (-0.01, 0.04, 1.0),  # a grain in the water, above the bed surface
    ],
)
def test_a_row_partly_in_the_mobile_layer_flows_as_the_layer_and_the_still_bed_in_series(depth, theta, share):
    """E8 with a layer thinner than the spacing: the row's share f in the layer shears, the rest lies still (in
    series), so the row has no yield stress, and the particle, which carries the row's mean velocity f u_top / 2,
    passes the layer's stress mu_s u_top / (f dl) with the viscosity mu_s / f^2; never above its law's."""
    dl, top, mu_s, law = 0.005, 0.05, 0.044, 1.5
    kind = np.array([Kind.SEDIMENT], np.int8)
    x = np.array([[0.0025, top - depth]])
    mu, tau = np.array([law]), np.array([30.0])
    bm.suspend_free_grains(
        x, kind, np.zeros(1, np.int64), np.zeros(1, np.int8), np.array([mu_s]), 1, 0.0, dl, np.array([top]),
        np.array([theta]), np.array([0.043]), np.array([0.0035]), np.zeros(1), np.array([10.0]), mu, tau,
    )  # fmt: skip
    if share == 0.0:
        assert (mu[0], tau[0]) == (law, 30.0)
    else:
        assert tau[0] == 0.0
        assert mu[0] == pytest.approx(min(mu_s / share**2, law), rel=1e-12)
