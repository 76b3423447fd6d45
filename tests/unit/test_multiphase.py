"""Multiphase water-sediment model (SPEC section 6) without a time loop: config, the terms and buffers a scene
selects, the multiphase kernels on a two-layer lattice, pore pressure, layer depths."""

from __future__ import annotations

import numpy as np
import pytest
from pydantic import ValidationError

from wcmps_cli import workspace
from wcmps_cli.analysis.metrics import layer_depths
from wcmps_cli.codes import Kernel, Kind, PressureGradient, ViscosityMean
from wcmps_cli.config import load_case
from wcmps_cli.config.models import Material
from wcmps_cli.geometry.primitives import lattice_block
from wcmps_cli.geometry.scene import build_scene
from wcmps_cli.integrator.plan import build_plan
from wcmps_cli.operators.weights import lattice_constants, weight_of_distances
from wcmps_cli.params import from_case
from wcmps_cli.physics import multiphase as mp
from wcmps_cli.physics.eos import density_and_pressure
from wcmps_cli.physics.pressure import pressure_acceleration

from ..helpers import CASES, NO_STILL, neighbour_rows

NO_HELD = np.zeros(0, np.int8)  # no eroding bed: the kernels skip no held rows (model E4)
NO_NORMAL = np.zeros((0, 2))  # the particle form of the interface: no normals read

pytestmark = pytest.mark.unit

CUBIC = int(Kernel.CUBIC)  # the kernels take the int codes, as Params and the plan hold them
FORMS = (int(PressureGradient.MIN), int(PressureGradient.PLAIN))

NEWTONIAN = {"model": "newtonian", "viscosity": 1e-3}
DL = 0.01


# --------------------------------------------------------------------------- config
def test_saturated_bulk_density_from_grains():
    m = Material(kind="sediment", grain_density=1540.0, volume_fraction=0.58, rheology=NEWTONIAN)
    assert m.density == pytest.approx(0.58 * 1540.0 + 0.42 * 1000.0)
    assert m.solid_fraction == 0.58
    dry = Material(kind="sediment", grain_density=2500.0, volume_fraction=0.6, saturated=False, rheology=NEWTONIAN)
    assert dry.density == pytest.approx(1500.0)
    # a round trip through the serialised case keeps it valid
    assert Material.model_validate(m.model_dump()).density == m.density


def test_inconsistent_or_incomplete_grain_data_is_an_error():
    with pytest.raises(ValidationError, match="disagrees"):
        Material(density=1600.0, grain_density=1540.0, volume_fraction=0.58, rheology=NEWTONIAN)
    with pytest.raises(ValidationError, match="together"):
        Material(grain_density=1540.0, rheology=NEWTONIAN)
    with pytest.raises(ValidationError, match="density is required"):
        Material(rheology=NEWTONIAN)


# --------------------------------------------------------------------------- kernel selection
@pytest.mark.parametrize("name", ["dambreak_water", "hydrostatic_tank", "granular_collapse_lajeunesse2005"])
def test_single_density_scenes_do_not_run_multiphase_kernels(name):
    case = load_case(CASES / f"{name}.yaml")
    state = build_scene(case)
    plan = build_plan(case, state)
    assert plan.multiphase is False
    assert workspace.allocate(state, from_case(case), plan).rho_ref.size == 0


@pytest.mark.parametrize("name", ["two_layer_rest", "erosional_dambreak_fraccarollo2002"])
def test_water_sediment_scenes_run_multiphase_kernels(name):
    case = load_case(CASES / f"{name}.yaml")
    state = build_scene(case)
    prm = from_case(case)
    plan = build_plan(case, state)
    assert plan.multiphase is True
    assert prm.rheology.rho_pore == 1000.0
    assert prm.rheology.phi_s.tolist() == [0.0, 0.58]
    assert workspace.allocate(state, prm, plan).rho_ref.size == state.n


# --------------------------------------------------------------------------- kernels on a lattice
def two_layer_lattice(rho_w=1000.0, rho_b=1313.2, g=9.81):
    """A 0.4 m x 0.4 m lattice, sediment (phase 1) below y = 0.2 m, water above; exact hydrostatic p."""
    re = 3.1 * DL
    x = lattice_block((0.0, 0.0), (0.0, 0.0), (0.4, 0.4), DL)
    phase = (x[:, 1] < 0.2).astype(np.int8)
    kind = np.where(phase == 1, Kind.SEDIMENT, Kind.FLUID).astype(np.int8)
    top, yb = 0.6, 0.2  # the water surface is above the lattice: every particle is in the bulk
    p = np.where(x[:, 1] >= yb, rho_w * g * (top - x[:, 1]), rho_w * g * (top - yb) + rho_b * g * (yb - x[:, 1]))
    nbr, cnt = neighbour_rows(x, len(x), re)
    n0, lam = lattice_constants(DL, re, CUBIC)
    return x, kind, phase, p, nbr, cnt, re, n0, np.array([rho_w, rho_b])


def test_pair_density_form_reduces_to_single_phase_form():
    x, kind, phase, p, nbr, cnt, re, n0, rho0 = two_layer_lattice()
    same = np.zeros_like(phase)
    for form in FORMS:
        a = np.zeros((len(x), 2))
        b = np.zeros((len(x), 2))
        pressure_acceleration(p, x, same, nbr, cnt, len(x), re, CUBIC, 0.0, n0, 2, rho0, form, False, a)
        mp.pressure_acceleration_multiphase(
            p,
            x,
            kind,
            same,
            nbr,
            cnt,
            len(x),
            re,
            CUBIC,
            0.0,
            n0,
            2,
            rho0,
            form,
            NO_HELD,
            False,
            NO_NORMAL,
            False,
            False,
            b,
        )
        np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-9)


def _interface_forms(x, kind, phase, p, nbr, cnt, re, n0, rho0):
    """a_p of the particle and the smooth interface forms (MIN gradient), and the interface normals."""
    normal = np.zeros((len(x), 2))
    mp.interface_normals(x, kind, phase, rho0, nbr, cnt, len(x), re, CUBIC, 0.0, NO_STILL, False, normal)
    out = []
    for smooth in (False, True):
        a = np.zeros((len(x), 2))
        mp.pressure_acceleration_multiphase(
            p, x, kind, phase, nbr, cnt, len(x), re, CUBIC, 0.0, n0, 2, rho0, int(PressureGradient.MIN), NO_HELD, False,
            normal, smooth, False, a,
        )  # fmt: skip
        out.append(a)
    return out[0], out[1], normal


def test_smooth_interface_is_the_particle_form_on_a_flat_lattice_interface():
    """On the flat interface of a lattice the pair offsets' tangential parts cancel: projecting the cross-phase
    pairs on the normal changes nothing, and the normal is the vertical, pointing into the denser phase."""
    x, kind, phase, p, nbr, cnt, re, n0, rho0 = two_layer_lattice()
    particle, smooth, normal = _interface_forms(x, kind, phase, p, nbr, cnt, re, n0, rho0)
    inner = np.all(np.abs(x - 0.2) < 0.2 - re - DL, axis=1)
    near = inner & (np.abs(x[:, 1] - 0.2) < re)
    np.testing.assert_allclose(normal[near], np.tile([0.0, -1.0], (near.sum(), 1)), atol=1e-12)
    assert np.all(normal[inner & (np.abs(x[:, 1] - 0.2) > re + DL)] == 0.0)  # no other phase in the kernel
    np.testing.assert_allclose(smooth[inner], particle[inner], rtol=1e-10, atol=1e-9)


def test_smooth_interface_takes_the_tangential_push_of_a_rough_grain_surface():
    """Jitter the grain rows at the interface by 0.25 dl: in the particle form the hydrostatic pressure pushes the
    water above them sideways (the surface's particle-scale roughness); along the interface normal it does not
    (every pair force is the particle form's normal component), while the vertical balance is kept."""
    x, kind, phase, p, nbr, cnt, re, n0, rho0 = two_layer_lattice()
    rng = np.random.default_rng(7)
    surface = (phase == 1) & (x[:, 1] > 0.2 - 2 * DL)
    x = x.copy()
    x[surface] += 0.25 * DL * rng.uniform(-1.0, 1.0, (surface.sum(), 2))
    rho = rho0[phase]
    p = np.where(phase == 0, rho0[0] * 9.81 * (0.6 - x[:, 1]), rho0[0] * 9.81 * 0.4 + rho * 9.81 * (0.2 - x[:, 1]))
    nbr, cnt = neighbour_rows(x, len(x), re)
    particle, smooth, normal = _interface_forms(x, kind, phase, p, nbr, cnt, re, n0, rho0)
    inner = np.all(np.abs(x - 0.2) < 0.2 - re - DL, axis=1)
    water = inner & (phase == 0) & (x[:, 1] < 0.2 + re)  # water whose kernel reaches the rough grains
    rms = lambda a: float(np.sqrt(np.mean(a**2)))  # noqa: E731
    assert rms(particle[water, 0]) > 0.3  # m/s^2: a sideways push of a few per cent of g
    assert rms(smooth[water, 0]) < 0.2 * rms(particle[water, 0])
    assert rms(smooth[water, 1] - 9.81) < 1.5 * rms(particle[water, 1] - 9.81)


def test_smooth_interface_sees_the_gradient_along_a_sheared_interface():
    """Shear the lattice (x += 0.3 (y - 0.2)): a rigid strain keeps every row flat, but skews each kernel.  With a
    pressure hydrostatic in y plus 200 Pa/m along x, the interface rows' same-phase pairs put a part of the steep
    vertical gradient into their sum along the interface; the least-squares tangential part takes it out, so every
    interface row feels the horizontal gradient as it is (PLAIN form: no p_min shift)."""
    x, kind, phase, p, nbr, cnt, re, n0, rho0 = two_layer_lattice()
    x = x.copy()
    x[:, 0] += 0.3 * (x[:, 1] - 0.2)
    p = p + 200.0 * x[:, 0]
    nbr, cnt = neighbour_rows(x, len(x), re)
    normal = np.zeros((len(x), 2))
    mp.interface_normals(x, kind, phase, rho0, nbr, cnt, len(x), re, CUBIC, 0.0, NO_STILL, False, normal)
    at = np.any(normal != 0.0, axis=1)
    normal[at] = (0.0, -1.0)  # the bed's shape gives a flat bed its normal (bed_surface_normals); the kernel's skews
    a = np.zeros((len(x), 2))
    mp.pressure_acceleration_multiphase(
        p, x, kind, phase, nbr, cnt, len(x), re, CUBIC, 0.0, n0, 2, rho0, int(PressureGradient.PLAIN), NO_HELD, False,
        normal, True, False, a,
    )  # fmt: skip
    inner = (np.abs(x[:, 1] - 0.2) < 0.2 - re - DL) & (np.abs(x[:, 0] - 0.23) < 0.1)  # away from the lattice's edges
    near = inner & (np.abs(x[:, 1] - 0.2) < re)
    assert near.sum() > 40 and np.all(at[near])
    expected = -200.0 / rho0[phase[near]]  # m/s^2
    np.testing.assert_allclose(a[near, 0], expected, rtol=1e-10)  # exact but for round-off (5e-15 measured)
    # the premise: the sum along the interface alone, divided by its own moment (session 11), leaks rho g into it
    i = np.flatnonzero(near & (phase == 1))[0]
    j = nbr[i, : cnt[i]]
    j = j[phase[j] == phase[i]]
    r = x[j] - x[i]
    w = weight_of_distances(np.hypot(r[:, 0], r[:, 1]), re, CUBIC) / (r * r).sum(axis=1)
    # t = x on this horizontal interface; the factor d/n0 of the sum and of the moment cancels
    leaky = -((p[j] - p[i]) / rho0[1] * r[:, 0] * w).sum() / (r[:, 0] ** 2 * w).sum()
    assert abs(leaky - expected[0]) > 0.5 * abs(expected[0])  # 0.13 against the gradient's 0.15 m/s^2


def test_pair_density_form_balances_gravity_at_the_interface_better_than_own_density():
    x, kind, phase, p, nbr, cnt, re, n0, rho0 = two_layer_lattice()
    inner = np.all(np.abs(x - 0.2) < 0.2 - re - DL, axis=1)
    near = inner & (np.abs(x[:, 1] - 0.2) < re)  # particles whose kernel crosses the interface
    far = inner & (np.abs(x[:, 1] - 0.2) > re + DL)
    g = 9.81
    for form in FORMS:
        pair = np.zeros((len(x), 2))
        own = np.zeros((len(x), 2))
        mp.pressure_acceleration_multiphase(
            p, x, kind, phase, nbr, cnt, len(x), re, CUBIC, 0.0, n0, 2, rho0, form, NO_HELD, False, NO_NORMAL, False,
            False, pair,
        )  # fmt: skip
        pressure_acceleration(p, x, phase, nbr, cnt, len(x), re, CUBIC, 0.0, n0, 2, rho0, form, False, own)
        # away from the interface both are the exact MPS gradient of a linear field: a_y = g
        np.testing.assert_allclose(pair[far, 1], g, rtol=1e-10)
        np.testing.assert_allclose(own[far, 1], g, rtol=1e-10)
        # across it the own-density form is off by ~ (rho_b - rho_w)/rho x the kernel's share of the other
        # layer (8 % here); the pair form must remove most of that
        err_pair = np.abs(pair[near, 1] - g).max() / g
        err_own = np.abs(own[near, 1] - g).max() / g
        assert err_pair < 0.1 * err_own


def test_smoothed_density_is_continuous_and_pressure_matches_single_phase_in_the_bulk():
    x, kind, phase, p, nbr, cnt, re, n0, rho0 = two_layer_lattice()
    n = len(x)
    nd, rho_ref, pm = np.zeros(n), np.zeros(n), np.zeros(n)
    mp.density_and_pressure_multiphase(
        x, kind, phase, nbr, cnt, n, re, CUBIC, 0.0, n0, rho0, 20.0, 0.5, False, NO_STILL, False, nd, rho_ref, pm,
        NO_STILL,
    )  # fmt: skip
    nd1, p1 = np.zeros(n), np.zeros(n)
    density_and_pressure(x, phase, nbr, cnt, n, re, CUBIC, 0.0, n0, rho0, 20.0, 0.5, False, nd1, p1)
    np.testing.assert_allclose(nd, nd1, rtol=1e-14)  # same sum, fast-math may reorder it
    inner = np.all(np.abs(x - 0.2) < 0.2 - re - DL, axis=1)
    far = inner & (np.abs(x[:, 1] - 0.2) > re)
    np.testing.assert_allclose(rho_ref[far], rho0[phase[far]], rtol=1e-12)
    np.testing.assert_allclose(pm[far], p1[far], rtol=1e-12, atol=1e-9)
    # across the interface <rho> steps by at most a fraction of the jump from one row to the next
    col = inner & (np.abs(x[:, 0] - x[inner, 0].min()) < 1e-9)
    r = rho_ref[col][np.argsort(x[col, 1])]
    assert np.abs(np.diff(r)).max() < 0.5 * (rho0[1] - rho0[0])
    assert np.all(np.diff(r) <= 1e-9)  # monotone from the bed to the water


@pytest.mark.parametrize("theta", [1.0, 0.5])
def test_implicit_viscous_system_is_the_explicit_operator_across_phases(theta):
    """Given a two-phase lattice with a shear field, the theta-method rows imply the explicit acceleration.

    With g = 0, (b - A u)_i / (dt rho_i) = -(L u)_i / rho_i + boundary terms is the acceleration the
    explicit kernel computes from the same u, mu and neighbours, whatever theta (the part theta of the
    force taken at the new velocity and the part 1 - theta at the old one add up at u* = u); in particular
    the artificial viscosity must act only within a phase in both (across the interface it is an interphase
    drag of nu_art rho ~ 0.2 Pa s here, 200 times the water's viscosity).
    """
    from wcmps_cli.integrator.implicit_viscosity import assemble_viscous_system, viscous_matvec
    from wcmps_cli.physics.rheology import mean_coefficients, viscous_acceleration_variable

    x, kind, phase, _, nbr, cnt, re, n0, rho0 = two_layer_lattice()
    n = len(x)
    lam = 2.0 * DL**2  # any positive value: both operators share the prefactor 2d/(lambda n0)
    rng = np.random.default_rng(3)
    v = np.column_stack([np.sin(20.0 * x[:, 1]), 0.1 * np.cos(15.0 * x[:, 0])]) + 0.01 * rng.standard_normal((n, 2))
    mu = np.where(phase == 1, 5.0, 1e-3) * (1.0 + 0.1 * rng.random(n))
    nu_art, dt = np.full(2, 2e-4), 1e-5  # per phase
    mean = mean_coefficients(ViscosityMean.HARMONIC)
    expl = np.zeros((n, 2))
    viscous_acceleration_variable(
        v, x, kind, phase, mu, rho0, nbr, cnt, n, re, CUBIC, 0.0, n0, lam, 2, nu_art, False, mean, NO_HELD, False,
        False, expl,
    )  # fmt: skip
    coef, diag, rhs, av = np.zeros(nbr.shape), np.zeros(n), np.zeros((n, 2)), np.zeros((n, 2))
    assemble_viscous_system(
        v, x, kind, phase, mu, rho0, nbr, cnt, n, re, CUBIC, 0.0, n0, lam, 2, nu_art, False, mean, dt, theta, 0.0, 0.0,
        coef, diag, rhs,
    )  # fmt: skip
    viscous_matvec(v, diag, coef, nbr, cnt, n, av)
    implied = (rhs - av) / (dt * rho0[phase][:, None])
    np.testing.assert_allclose(implied, expl, rtol=1e-6, atol=1e-6 * np.abs(expl).max())


def test_pore_pressure_is_removed_from_the_effective_pressure():
    # one column: 4 sediment particles under 3 water particles; p' starts as the exact total pressure
    dl, g, rho_w, rho_b = 0.01, 9.81, 1000.0, 1313.2
    y = (np.arange(7) + 0.5) * dl
    x = np.column_stack([np.full(7, 0.005), y])
    kind = np.array([Kind.SEDIMENT] * 4 + [Kind.FLUID] * 3, np.int8)
    phase = np.array([1] * 4 + [0] * 3, np.int8)
    depth = 7 * dl - y
    total = np.where(kind == Kind.FLUID, rho_w * g * depth, rho_w * g * 3 * dl + rho_b * g * (4 * dl - y))
    from wcmps_cli.physics.rheology import bin_strips

    start, order = np.zeros(4, np.int32), np.zeros(7, np.int32)
    bin_strips(x, 7, 0.0, dl, start, order)
    p_eff = total.copy()
    mp.subtract_pore_pressure(x, kind, 7, 0.0, dl, 0.0, rho_w, g, start, order, p_eff)
    sed = kind == Kind.SEDIMENT
    np.testing.assert_allclose(p_eff[sed], (rho_b - rho_w) * g * (4 * dl - y[sed]), rtol=1e-12)
    np.testing.assert_array_equal(p_eff[~sed], total[~sed])  # water rows untouched
    static = np.zeros(7)
    mp.buoyant_overburden(x, kind, phase, 7, 0.0, dl, 0.0, np.array([rho_w, rho_b]), rho_w, g, start, order, static)
    np.testing.assert_allclose(static[sed], p_eff[sed], rtol=1e-12)


def test_layer_depths_count_particle_volume():
    case = load_case(CASES / "erosional_dambreak_fraccarollo2002.yaml", ["numerics.dl=0.01"])
    s = build_scene(case)
    bed, water = layer_depths(s.x, s.kind, 0.0, 62, 0.04, 0.01)
    np.testing.assert_allclose(bed, 0.05)
    np.testing.assert_allclose(water[:25], 0.10)  # the reservoir, x < 1.0 m
    np.testing.assert_allclose(water[25:], 0.0)
