"""The elastic solid below yield (model S1), the corrected gradient (S3) and the mu(I) law (S2), kernel by kernel.

Each kernel is checked against a hand solution: Hooke's law in simple shear, the Jaumann rotation of a
stress under rigid spin, the radial return onto the yield surface, linear fields differentiated exactly on a
full lattice and on the one-sided stencil of a free surface, and the limits of mu(I).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from wcmps_cli.codes import Kernel, Kind, Law
from wcmps_cli.geometry.primitives import lattice_block
from wcmps_cli.operators.weights import lattice_constants
from wcmps_cli.physics import elasticity as el
from wcmps_cli.physics.rheology import material_viscosity, mu_i_excess, mu_i_viscosity

from ..helpers import NO_STILL, neighbour_rows

pytestmark = pytest.mark.unit

DL = 0.01
RHO0 = np.array([1313.2, 1000.0])  # the phases of perturbed_scene: sediment, water [kg/m^3]
NO_SHARE = np.ones(1)  # grain share of update_elastic_stress, unused when use_share is False
NO_HELD = np.zeros(0, np.int8)  # no eroding bed: the kernels skip no held rows (model E4)
RE = 3.1 * DL
CUBIC = int(Kernel.CUBIC)
N0, _ = lattice_constants(DL, RE, CUBIC)


def one_particle(strain=(0.0, 0.0, 0.0), spin=0.0, tau_y=1e30, stress=(0.0, 0.0, 0.0), g=1.0e6):
    """Arrays for update_elastic_stress on a single sediment particle."""
    return (
        np.array([strain], float), np.array([spin]), np.array([tau_y]), np.array([Kind.SEDIMENT], np.int8),
        np.zeros(1, np.int8), np.array([g]), np.array([stress], float),
    )  # fmt: skip


def test_the_grain_share_scales_the_skeleton_modulus_of_material_rows_only():
    """Model S1d: with use_share a material row's stress grows at G share_i; a wall row keeps G."""
    e, g, dt = 0.3, 2.0e6, 1e-4
    strain, spin, tau_y, kind, phase, gm, s = one_particle(strain=(0.0, e, 0.0), g=g)
    el.update_elastic_stress(strain, spin, tau_y, kind, phase, 1, 0, gm, True, np.array([0.25]), dt, s)
    assert s[0, 1] == pytest.approx(0.25 * 2 * g * e * dt, rel=1e-12)
    wall = np.array([Kind.WALL], np.int8)
    s[:] = 0.0
    el.update_elastic_stress(strain, spin, tau_y, wall, phase, 1, 0, gm, True, np.array([0.25]), dt, s)
    assert s[0, 1] == pytest.approx(2 * g * e * dt, rel=1e-12)


def test_grain_load_share_is_the_effective_over_the_total_pressure_of_grain_share_sediment():
    kind = np.array([Kind.SEDIMENT, Kind.SEDIMENT, Kind.SEDIMENT, Kind.FLUID, Kind.WALL], np.int8)
    phase = np.array([0, 0, 1, 2, 0], np.int8)
    total = np.array([1000.0, 0.0, 1000.0, 800.0, 900.0])  # the smoothed total pressure, in the share array
    p_eff = np.array([250.0, 0.0, 250.0, 0.0, 900.0])
    share = total.copy()
    el.grain_load_share(p_eff, kind, phase, np.array([1, 0, 0], np.int64), len(kind), share)
    # a grain-share sediment row: p'/p; no pressure: 1; another phase, water, a wall row: 1
    np.testing.assert_array_equal(share, [0.25, 1.0, 1.0, 1.0, 1.0])


def test_hooke_law_in_simple_shear():
    e, g, dt, steps = 0.3, 2.0e6, 1e-4, 50
    strain, spin, tau_y, kind, phase, gm, s = one_particle(strain=(0.0, e, 0.0), g=g)
    for _ in range(steps):
        el.update_elastic_stress(strain, spin, tau_y, kind, phase, 1, 0, gm, False, NO_SHARE, dt, s)
    np.testing.assert_allclose(s[0], [0.0, 2 * g * e * dt * steps, 0.0], rtol=1e-12, atol=1e-9)


def test_volumetric_strain_builds_no_deviatoric_stress_and_stress_stays_trace_free():
    strain, spin, tau_y, kind, phase, gm, s = one_particle(strain=(0.7, 0.1, 0.3), spin=0.4)
    for _ in range(20):
        el.update_elastic_stress(strain, spin, tau_y, kind, phase, 1, 0, gm, False, NO_SHARE, 1e-4, s)
    assert abs(s[0, 0] + s[0, 2]) < 1e-9 * abs(s[0]).max()
    iso, _, _, kind, phase, gm, s2 = one_particle(strain=(0.5, 0.0, 0.5))
    el.update_elastic_stress(iso, np.zeros(1), np.array([1e30]), kind, phase, 1, 0, gm, False, NO_SHARE, 1e-3, s2)
    assert np.all(s2 == 0.0)


def test_jaumann_rate_rotates_the_stress_with_a_rigid_spin():
    """Rigid rotation at angular speed omega (W_xy = -omega): s rotates with the body, |s| is kept."""
    a, omega, dt, steps = 100.0, 2.0, 1e-5, 20000  # rotate by 0.4 rad
    strain, spin, tau_y, kind, phase, gm, s = one_particle(spin=-omega, stress=(a, 0.0, -a))
    for _ in range(steps):
        el.update_elastic_stress(strain, spin, tau_y, kind, phase, 1, 0, gm, False, NO_SHARE, dt, s)
    th = omega * dt * steps
    # R(th) diag(a, -a) R(th)^T = a (cos 2th, sin 2th, -cos 2th)
    np.testing.assert_allclose(s[0], a * np.array([math.cos(2 * th), math.sin(2 * th), -math.cos(2 * th)]), rtol=2e-3)


def test_radial_return_puts_the_trial_stress_on_the_yield_surface():
    strain, spin, tau_y, kind, phase, gm, s = one_particle(strain=(0.2, 0.5, -0.2), tau_y=40.0, g=1e6)
    el.update_elastic_stress(strain, spin, tau_y, kind, phase, 1, 0, gm, False, NO_SHARE, 1e-3, s)
    radius = math.hypot(0.5 * (s[0, 0] - s[0, 2]), s[0, 1])
    assert radius == pytest.approx(40.0, rel=1e-12)
    assert s[0, 1] / s[0, 0] == pytest.approx(0.5 / 0.2, rel=1e-12)  # direction of the trial stress kept


def test_non_elastic_phases_and_the_gate_carry_no_stress():
    strain, spin, tau_y, _, phase, _, s = one_particle(strain=(0.0, 1.0, 0.0), stress=(5.0, 5.0, -5.0))
    fluid = np.array([Kind.FLUID], np.int8)
    el.update_elastic_stress(strain, spin, tau_y, fluid, phase, 1, 0, np.zeros(1), False, NO_SHARE, 1e-3, s)
    assert np.all(s == 0.0)
    s[:] = 5.0
    gate = np.array([Kind.GATE], np.int8)
    el.update_elastic_stress(strain, spin, tau_y, gate, phase, 1, 0, np.ones(1), False, NO_SHARE, 1e-3, s)
    assert np.all(s == 0.0)


def lattice_with_surface():
    """A 30 x 15 block: the top rows are a free surface (one-sided stencils)."""
    x = lattice_block((0.0, 0.0), (0.0, 0.0), (0.3, 0.15), DL)
    kind = np.full(len(x), Kind.SEDIMENT, np.int8)
    nbr, cnt = neighbour_rows(x, len(x), RE, cap=80)
    return x, kind, nbr, cnt


def test_gradient_correction_is_the_identity_inside_a_lattice():
    x, kind, nbr, cnt = lattice_with_surface()
    corr = np.zeros((len(x), 3))
    el.gradient_correction(x, kind, nbr, cnt, len(x), RE, CUBIC, 0.0, N0, 2, corr)
    inside = np.all((x > RE + DL) & (x < np.array([0.3, 0.15]) - RE - DL), axis=1)
    np.testing.assert_allclose(corr[inside], np.tile([1.0, 0.0, 1.0], (inside.sum(), 1)), atol=1e-10)


def test_corrected_strain_rate_is_exact_for_a_linear_velocity_at_the_free_surface():
    x, kind, nbr, cnt = lattice_with_surface()
    n = len(x)
    grad = np.array([[0.3, 1.7], [-0.9, -0.3]])  # du_a/dx_b
    v = x @ grad.T
    corr, e, gdot, spin = np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(n), np.zeros(n)
    el.gradient_correction(x, kind, nbr, cnt, n, RE, CUBIC, 0.0, N0, 2, corr)
    el.corrected_strain_rate(v, x, kind, nbr, cnt, n, RE, CUBIC, 0.0, N0, 2, False, corr, e, gdot, spin)
    top = x[:, 1] > 0.15 - DL  # the surface row: neighbours below only
    exy = 0.5 * (grad[0, 1] + grad[1, 0])
    np.testing.assert_allclose(e[top], np.tile([grad[0, 0], exy, grad[1, 1]], (top.sum(), 1)), atol=1e-9)
    np.testing.assert_allclose(spin[top], 0.5 * (grad[0, 1] - grad[1, 0]), atol=1e-9)


def test_stress_divergence_holds_the_surface_row_with_the_whole_gradient():
    """s_xy = a (H - y): div s = (-a, 0) on every row, the free surface included (it would be ~half uncorrected)."""
    x, kind, nbr, cnt = lattice_with_surface()
    n = len(x)
    a = 1000.0
    s = np.zeros((n, 3))
    s[:, 1] = a * (0.15 - x[:, 1])
    corr, acc = np.zeros((n, 3)), np.zeros((n, 2))
    el.gradient_correction(x, kind, nbr, cnt, n, RE, CUBIC, 0.0, N0, 2, corr)
    rho0, g = np.array([1500.0]), np.array([1.0e6])
    phase = np.zeros(n, np.int8)
    el.add_elastic_stress_acceleration(s, x, kind, phase, g, rho0, nbr, cnt, n, RE, CUBIC, 0.0, N0, 2, corr, acc)
    top = x[:, 1] > 0.15 - DL
    np.testing.assert_allclose(acc[top] * rho0[0], np.tile([-a, 0.0], (top.sum(), 1)), atol=1e-6 * a)
    plain = np.zeros((n, 2))
    el.add_elastic_stress_acceleration(
        s, x, kind, phase, g, rho0, nbr, cnt, n, RE, CUBIC, 0.0, N0, 2, np.tile([1.0, 0.0, 1.0], (n, 1)), plain
    )
    assert abs(plain[top, 0].mean() * rho0[0]) < 0.7 * a  # what the correction repairs


def test_water_neighbours_exert_no_deviatoric_stress():
    x, kind, nbr, cnt = lattice_with_surface()
    n = len(x)
    kind[x[:, 1] > 0.1] = Kind.FLUID
    phase = np.where(kind == Kind.FLUID, 1, 0).astype(np.int8)
    s = np.zeros((n, 3))
    s[:, 1] = 50.0  # uniform: no force between grains, but the water above counts as s = 0
    corr, acc = np.zeros((n, 3)), np.zeros((n, 2))
    el.gradient_correction(x, kind, nbr, cnt, n, RE, CUBIC, 0.0, N0, 2, corr)
    rho0, g = np.array([1500.0, 1000.0]), np.array([1.0e6, 0.0])
    el.add_elastic_stress_acceleration(s, x, kind, phase, g, rho0, nbr, cnt, n, RE, CUBIC, 0.0, N0, 2, corr, acc)
    deep = (kind == Kind.SEDIMENT) & (x[:, 1] < 0.1 - RE - DL) & (x[:, 1] > RE + DL)
    interface = (kind == Kind.SEDIMENT) & (x[:, 1] > 0.1 - DL)
    assert np.abs(acc[deep]).max() < 1e-6
    assert np.all(acc[interface, 0] < 0)  # -d s_xy/dy > 0 ... the grains under the water lose the shear stress
    assert np.all(acc[kind == Kind.FLUID] == 0.0)


def test_mu_i_limits():
    p, d, rho_s, i0, d_mu = 500.0, 1e-3, 2500.0, 0.279, 0.26
    # I -> 0: the excess tends to d_mu d sqrt(rho_s p)/I0
    assert mu_i_excess(0.0, p, d_mu, i0, d, rho_s) == pytest.approx(d_mu * d * math.sqrt(rho_s * p) / i0)
    # large I: |tau|/p = mu(I) -> mu_s + d_mu
    g = 1e7
    mu = mu_i_viscosity(g, 0.38 * p, p, d_mu, i0, d, rho_s, 1e30)
    assert mu * g / p == pytest.approx(0.38 + d_mu, rel=1e-4)
    # mu(I) at I = I0 is mu_s + d_mu/2
    g0 = i0 / (d * math.sqrt(rho_s / p))
    assert mu_i_viscosity(g0, 0.38 * p, p, d_mu, i0, d, rho_s, 1e30) * g0 / p == pytest.approx(0.38 + d_mu / 2)
    assert mu_i_excess(1.0, 0.0, d_mu, i0, d, rho_s) == 0.0


def test_material_viscosity_of_an_elastic_phase_is_the_rate_part_only():
    n = 3
    gdot = np.array([0.0, 1.0, 10.0])
    p_eff = np.full(n, 400.0)
    kind = np.full(n, Kind.SEDIMENT, np.int8)
    phase = np.zeros(n, np.int8)
    tables = dict(
        law=np.array([Law.MU_I]),
        mu0=np.zeros(1),
        flow_index=np.ones(1),
        tau_c=np.zeros(1),
        friction=np.array([0.38]),
        pap_m=np.ones(1),
        mu_max=np.array([1e3]),
        d_mu=np.array([0.26]),
        i0=np.array([0.279]),
        grain_d=np.array([1e-3]),
        rho_s=np.array([2500.0]),
    )
    mu, tau_y = np.zeros(n), np.zeros(n)
    for g_modulus, want_plastic in ((1e6, False), (0.0, True)):
        material_viscosity(
            gdot,
            p_eff,
            kind,
            phase,
            n,
            0,
            tables["law"],
            tables["mu0"],
            tables["flow_index"],
            tables["tau_c"],
            tables["friction"],
            tables["pap_m"],
            tables["mu_max"],
            np.array([g_modulus]),
            tables["d_mu"],
            tables["i0"],
            tables["grain_d"],
            tables["rho_s"],
            mu,
            tau_y,
        )
        np.testing.assert_allclose(tau_y, 0.38 * 400.0)
        excess = [mu_i_excess(g, 400.0, 0.26, 0.279, 1e-3, 2500.0) for g in gdot]
        if want_plastic:  # regularised: mu_max at rest, plastic + excess above
            assert mu[0] == 1e3 and mu[2] == pytest.approx(0.38 * 400.0 / 10.0 + excess[2])
        else:
            np.testing.assert_allclose(mu, excess)


def test_numerical_shear_modulus():
    g = el.numerical_shear_modulus(1500.0, 10.0, 0.3)
    assert g == pytest.approx(1500.0 * 100.0 * 3 * 0.4 / 2.6)
    assert math.sqrt(g / 1500.0) / 10.0 == pytest.approx(0.679, abs=1e-3)  # shear waves at 0.68 c0


def perturbed_scene():
    """A disordered block of grains over a wall row, with water above part of it: a stencil of every kind."""
    rng = np.random.default_rng(7)
    x = lattice_block((0.0, 0.0), (0.0, -3 * DL), (0.2, 0.12), DL)
    kind = np.full(len(x), Kind.SEDIMENT, np.int8)
    kind[x[:, 1] < -2 * DL] = Kind.GHOST
    kind[(x[:, 1] > -2 * DL) & (x[:, 1] < 0.0)] = Kind.WALL
    kind[(x[:, 1] > 0.08) & (x[:, 0] < 0.1)] = Kind.FLUID
    order = np.argsort(kind, kind="stable")
    x, kind = x[order], kind[order]
    mat = kind < 2
    x[mat] += rng.normal(0.0, 0.08 * DL, (mat.sum(), 2))
    phase = np.where(kind == Kind.FLUID, 1, 0).astype(np.int8)
    n_mat, n_press = int(mat.sum()), int((kind < Kind.GHOST).sum())
    nbr, cnt = neighbour_rows(x, n_press, RE, cap=90)
    v = rng.normal(0.0, 0.1, (len(x), 2))
    v[~mat] = 0.0
    return x, v, kind, phase, n_mat, n_press, nbr, cnt, rng


@pytest.mark.parametrize("free_slip, hydrostatic", [(False, False), (True, False), (False, True)])
def test_the_fused_rheology_pass_matches_the_separate_kernels(free_slip, hydrostatic):
    from wcmps_cli.physics.rheology import smoothed_pressure

    x, v, kind, phase, n_mat, n_press, nbr, cnt, rng = perturbed_scene()
    n = len(x)
    p = rng.uniform(0.0, 500.0, n)
    corr1, e1, g1, w1, p1 = np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(n), np.zeros(n), np.zeros(n)
    el.gradient_correction(x, kind, nbr, cnt, n_press, RE, CUBIC, 0.0, N0, 2, corr1)
    el.corrected_strain_rate(v, x, kind, nbr, cnt, n_press, RE, CUBIC, 0.0, N0, 2, free_slip, corr1, e1, g1, w1)
    none_skipped = np.zeros(2, np.int64)
    smoothing = (RHO0, 0.0, -9.81, hydrostatic)
    smoothed_pressure(p, x, kind, phase, none_skipped, *smoothing, nbr, cnt, n_press, RE, CUBIC, 0.0, p1)
    corr2, e2, g2, w2, p2 = np.zeros((n, 3)), np.zeros((n, 3)), np.zeros(n), np.zeros(n), np.zeros(n)
    el.corrected_strain_rate_and_pressure(
        v, x, kind, phase, none_skipped, *smoothing, p, nbr, cnt, n_press, RE, CUBIC, 0.0, N0, 2, free_slip, NO_STILL,
        NO_STILL, False, corr2, e2, g2, w2, p2, np.zeros(0),
    )  # fmt: skip
    for a, b in ((corr1, corr2), (e1, e2), (g1, g2), (w1, w2), (p1, p2)):
        np.testing.assert_allclose(b, a, rtol=1e-10, atol=1e-12)


def test_the_rheology_pass_skips_only_the_rate_free_phase():
    """Water (phase 1, Newtonian) skipped: its rows get 0 and the identity correction, every other row is unchanged."""
    x, v, kind, phase, n_mat, n_press, nbr, cnt, rng = perturbed_scene()
    n = len(x)
    p = rng.uniform(0.0, 500.0, n)
    out = {}
    for skip in ((0, 0), (0, 1)):
        arrays = np.zeros((n, 3)), np.zeros((n, 3)), np.full(n, 9.0), np.full(n, 9.0), np.full(n, 9.0)
        el.corrected_strain_rate_and_pressure(
            v, x, kind, phase, np.array(skip, np.int64), RHO0, 0.0, -9.81, False, p, nbr, cnt, n_press, RE, CUBIC, 0.0,
            N0, 2, False, NO_STILL, NO_STILL, False, *arrays, np.zeros(0),
        )  # fmt: skip
        out[skip] = arrays
    water = np.zeros(n, bool)
    water[:n_press] = kind[:n_press] == Kind.FLUID
    kept = np.zeros(n, bool)
    kept[:n_press] = ~water[:n_press]
    assert water.sum() > 20 and (kept & (kind == Kind.WALL)).sum() > 20
    for a, b in zip(out[(0, 0)], out[(0, 1)]):
        np.testing.assert_array_equal(b[kept], a[kept])
    corr, e, g, w, ps = out[(0, 1)]
    np.testing.assert_array_equal(corr[water], np.tile([1.0, 0.0, 1.0], (water.sum(), 1)))
    assert not e[water].any() and not g[water].any() and not w[water].any() and not ps[water].any()
    assert g[kept & (kind == Kind.SEDIMENT)].min() > 0.0  # the grains' rates are evaluated


@pytest.mark.parametrize("free_slip", [False, True])
def test_the_fused_viscous_and_elastic_pass_matches_the_separate_kernels(free_slip):
    from wcmps_cli.codes import ViscosityMean
    from wcmps_cli.physics.rheology import mean_coefficients, viscous_acceleration_variable

    x, v, kind, phase, n_mat, n_press, nbr, cnt, rng = perturbed_scene()
    n = len(x)
    stress = rng.normal(0.0, 100.0, (n, 3))
    stress[:, 2] = -stress[:, 0]
    mu = rng.uniform(0.5, 5.0, n)
    corr = np.zeros((n, 3))
    el.gradient_correction(x, kind, nbr, cnt, n_press, RE, CUBIC, 0.0, N0, 2, corr)
    g, rho0 = np.array([1.0e6, 0.0]), np.array([1500.0, 1000.0])
    mean = mean_coefficients(ViscosityMean.HARMONIC)
    _, lam = lattice_constants(DL, RE, CUBIC)
    a1 = np.zeros((n, 2))
    viscous_acceleration_variable(
        v, x, kind, phase, mu, rho0, nbr, cnt, n_mat, RE, CUBIC, 0.0, N0, lam, 2, np.full(2, 1e-4), free_slip, mean,
        NO_HELD, False, False, a1,
    )  # fmt: skip
    el.add_elastic_stress_acceleration(
        stress, x, kind, phase, g, rho0, nbr, cnt, n_mat, RE, CUBIC, 0.0, N0, 2, corr, a1
    )
    a2 = np.zeros((n, 2))
    el.viscous_and_elastic_acceleration(
        v, stress, x, kind, phase, mu, g, rho0, nbr, cnt, n_mat, RE, CUBIC, 0.0, N0, lam, 2, np.full(2, 1e-4),
        free_slip, mean, corr, NO_HELD, False, False, a2,
    )  # fmt: skip
    np.testing.assert_allclose(a2[:n_mat], a1[:n_mat], rtol=1e-9, atol=1e-9 * np.abs(a1).max())
