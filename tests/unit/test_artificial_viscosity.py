"""The artificial viscosities that spare a resolved shear (physics/acoustic.py) and the step's energy split
(integrator/energy.py), on a regular lattice: exactness on the fields they must leave alone, damping and
dissipation on the noise, momentum kept."""

from __future__ import annotations

import numpy as np
import pytest

from wcmps_cli.codes import Kernel
from wcmps_cli.integrator.energy import increment_work, kinetic_energy_and_momentum, prediction_work
from wcmps_cli.operators.weights import divergence_constant, weight_of_distances
from wcmps_cli.physics.acoustic import (
    add_bulk_viscous_acceleration,
    bulk_viscous_dissipation,
    bulk_viscous_pressure,
    corrected_artificial_viscosity,
    velocity_divergence,
)

from ..helpers import square_lattice

pytestmark = pytest.mark.unit

DL = 0.01
CUBIC, KOSHIZUKA = int(Kernel.CUBIC), int(Kernel.KOSHIZUKA)
NO_HELD = np.zeros(0, np.int8)


@pytest.fixture(params=[(3.1, CUBIC), (2.1, KOSHIZUKA)], ids=["cubic-3.1", "koshizuka-2.1"])
def lattice(request):
    x, interior, nbr, cnt, re, kernel, n0, lam = square_lattice(*request.param, dl=DL)
    return x, interior, nbr, cnt, re, kernel, n0, divergence_constant(DL, re, kernel), lam


def test_weight_slope_is_the_derivative_of_the_weight():
    from wcmps_cli.operators.weights import weight_slope_over_r

    for re, kernel in ((0.031, CUBIC), (0.021, KOSHIZUKA)):
        r = np.linspace(0.2, 0.99, 9) * re
        h = 1e-7
        numeric = (weight_of_distances(r + h, re, kernel) - weight_of_distances(r - h, re, kernel)) / (2 * h)
        compiled = np.array([weight_slope_over_r(q * q, re, kernel) * q for q in r])
        assert np.allclose(compiled, numeric, rtol=1e-6)
        assert weight_slope_over_r((1.01 * re) ** 2, re, kernel) == 0.0


def test_divergence_is_exact_for_a_linear_field(lattice):
    x, interior, nbr, cnt, re, kernel, n0, n1, lam = lattice
    a = np.array([[0.7, -0.3], [0.4, 1.9]])  # du_i/dx_j
    v = x @ a.T
    div = np.zeros(len(x))
    velocity_divergence(v, x, nbr, cnt, len(x), re, kernel, 0.0, n1, 2, div)
    assert np.allclose(div[interior], np.trace(a), rtol=1e-12)


def test_bulk_viscosity_is_blind_to_shear_and_dissipates_compression(lattice):
    x, interior, nbr, cnt, re, kernel, n0, n1, lam = lattice
    n = len(x)
    kind, phase, rho0 = np.zeros(n, np.int8), np.zeros(n, np.int8), np.array([1500.0])
    shear = np.column_stack([3.0 * x[:, 1], np.zeros(n)])  # u = (3 y, 0): div u = 0
    div, q, acc = np.zeros(n), np.zeros(n), np.zeros((n, 2))
    velocity_divergence(shear, x, nbr, cnt, n, re, kernel, 0.0, n1, 2, div)
    assert np.abs(div[interior]).max() < 1e-12
    bulk_viscous_pressure(div, phase, rho0, 0.5, n, q)
    add_bulk_viscous_acceleration(q, x, kind, phase, rho0, nbr, cnt, n, re, kernel, 0.0, n1, 2, NO_HELD, False, acc)
    deep = np.all(np.abs(x - 0.15) < 0.15 - 2 * re - DL, axis=1)  # its neighbours' q are all 0 too
    assert np.abs(acc[deep]).max() < 1e-9
    # random velocities: the force's power is exactly minus the dissipation sum V zeta (div u)^2, and momentum is kept
    rng = np.random.default_rng(3)
    u = rng.normal(size=(n, 2))
    acc[:] = 0.0
    velocity_divergence(u, x, nbr, cnt, n, re, kernel, 0.0, n1, 2, div)
    bulk_viscous_pressure(div, phase, rho0, 0.5, n, q)
    add_bulk_viscous_acceleration(q, x, kind, phase, rho0, nbr, cnt, n, re, kernel, 0.0, n1, 2, NO_HELD, False, acc)
    mass = rho0[0] * DL * DL
    power = mass * (u * acc).sum()
    dissipation = bulk_viscous_dissipation(div, phase, rho0, 0.5, DL, n)
    assert dissipation > 0 and power == pytest.approx(-dissipation, rel=1e-10)
    assert np.abs(acc.sum(axis=0)).max() < 1e-9 * np.abs(acc).sum()


def _gradient(a, b, x):
    """(strain, spin) arrays of the field u = a x + x^T b x / 2 at x: L = a + b x."""
    n = len(x)
    strain, spin = np.zeros((n, 3)), np.zeros(n)
    for i, p in enumerate(x):
        g = a + np.einsum("kij,j->ki", b, p)  # g[k, j] = du_k/dx_j
        strain[i] = (g[0, 0], 0.5 * (g[0, 1] + g[1, 0]), g[1, 1])
        spin[i] = 0.5 * (g[0, 1] - g[1, 0])
    return strain, spin


def test_corrected_viscosity_leaves_a_quadratic_field_alone_and_damps_noise(lattice):
    x, interior, nbr, cnt, re, kernel, n0, n1, lam = lattice
    n = len(x)
    kind, phase = np.zeros(n, np.int8), np.zeros(n, np.int8)
    a = np.array([[0.3, 2.0], [-0.5, 0.1]])
    b = np.array([[[4.0, 1.0], [1.0, -2.0]], [[0.5, 3.0], [3.0, 1.0]]])  # symmetric Hessians of u_x, u_y
    u = x @ a.T + 0.5 * np.einsum("kij,ni,nj->nk", b, x, x)
    strain, spin = _gradient(a, b, x)
    out = np.zeros((n, 2))
    args = (nbr, cnt, n, re, kernel, 0.0, n0, lam, 2, np.array([0.4]), NO_HELD, False, out)
    corrected_artificial_viscosity(u, x, kind, phase, strain, spin, *args)
    assert np.abs(out).max() < 1e-10  # everywhere, surface rows included: L is exact here
    # the plain Laplacian of the same field is not zero (it would damp this resolved flow)
    lap = np.zeros((n, 2))
    for i in np.flatnonzero(interior):
        j = nbr[i, : cnt[i]]
        r = np.linalg.norm(x[j] - x[i], axis=1)
        lap[i] = (weight_of_distances(r, re, kernel)[:, None] * (u[j] - u[i])).sum(axis=0)
    assert np.abs(lap[interior]).max() > 1e-4
    # a checkerboard on the lattice (no gradient reconstructs it) is damped, momentum kept, energy only taken
    k = np.floor(x / DL).astype(int).sum(axis=1) % 2
    noise = np.column_stack([np.where(k == 0, 1.0, -1.0), np.zeros(n)])
    corrected_artificial_viscosity(noise, x, kind, phase, np.zeros((n, 3)), np.zeros(n), *args)
    assert (out[interior, 0] * noise[interior, 0] < 0).all()
    assert np.abs(out.sum(axis=0)).max() < 1e-9 * np.abs(out).sum()
    rng = np.random.default_rng(5)
    u = rng.normal(size=(n, 2))
    strain, spin = rng.normal(size=(n, 3)), rng.normal(size=n)
    corrected_artificial_viscosity(u, x, kind, phase, strain, spin, *args)
    assert (u * out).sum() < 0  # the limiter: every pair loses energy


def test_sub_step_works_add_up_to_the_kinetic_energy_change():
    """The works add up to the kinetic energy's change, and the impulses of the same passes to the momentum's."""
    from wcmps_cli.codes import Momentum

    rng = np.random.default_rng(7)
    n = 50
    v, acc, art = rng.normal(size=(n, 2)), rng.normal(size=(n, 2)), rng.normal(size=(n, 2))
    phase = rng.integers(0, 2, n).astype(np.int8)
    kind = phase.astype(np.int64)
    held = np.zeros(n, np.int8)
    rho0 = np.array([1000.0, 2650.0])
    dt, dl, gx, gy = 1e-3, 0.01, 0.0, -9.81
    mom = np.zeros((7, 2, 2))
    p0, p1, p2 = np.zeros((2, 2)), np.zeros((2, 2)), np.zeros((2, 2))

    def energy(u, out):
        return kinetic_energy_and_momentum(u, kind, phase, rho0, dl, n, out)

    e0 = energy(v, p0)
    wg, wv, wa = prediction_work(v, acc, art, gx, gy, dt, kind, phase, rho0, dl, n, held, False, mom)
    v1 = v + dt * (acc + [gx, gy])
    assert energy(v1, p1) - e0 == pytest.approx(wg + wv, rel=1e-12)
    assert np.allclose(p1 - p0, mom[Momentum.GRAVITY] + mom[Momentum.VISCOUS], rtol=1e-12, atol=1e-15)
    m = rho0[phase] * dl * dl
    assert wa == pytest.approx((m[:, None] * (v + 0.5 * dt * (acc + [gx, gy])) * art).sum() * dt, rel=1e-12)
    w = increment_work(v1, acc, dt, kind, phase, rho0, dl, n, mom, Momentum.PRESSURE)
    assert energy(v1 + dt * acc, p2) - energy(v1, p1) == pytest.approx(w, rel=1e-12)
    assert np.allclose(p2 - p1, mom[Momentum.PRESSURE], rtol=1e-12, atol=1e-15)


def test_the_impulse_kernels_split_by_kind_and_leave_held_grains_to_the_hold():
    """prediction_work: gravity and a_visc per kind, a held grain's a_visc (= -g) into HOLD;
    pair_shear_work: -tau dl dt on the water, +tau dl dt on a free grain, nothing on a held one."""
    from wcmps_cli.codes import Momentum
    from wcmps_cli.integrator.energy import pair_shear_work

    kind = np.array([0, 1, 1])
    phase = np.array([0, 1, 1])
    rho0 = np.array([1000.0, 2000.0])
    dl, dt, gy = 0.01, 1e-3, -9.81
    held = np.array([0, 0, 1], np.int8)
    acc = np.array([[1.0, 0.0], [2.0, 0.5], [0.0, -gy]])
    v = np.zeros((3, 2))
    mom = np.zeros((7, 2, 2))
    prediction_work(v, acc, np.zeros((0, 2)), 0.0, gy, dt, kind, phase, rho0, dl, 3, held, True, mom)
    m = rho0[phase] * dl * dl * dt
    assert mom[Momentum.GRAVITY, 1, 1] == pytest.approx(2 * m[1] * gy)
    assert mom[Momentum.VISCOUS, 0, 0] == pytest.approx(m[0]) and mom[Momentum.VISCOUS, 1, 0] == pytest.approx(2 * m[1])
    assert mom[Momentum.HOLD, 1, 1] == pytest.approx(-m[2] * gy)  # the held grain's weight
    pair = np.array([[0, 1], [0, 2]])
    shear = np.array([[3.0, 0.0], [5.0, 0.0]])
    pair_shear_work(pair, shear, v, acc, 0.0, gy, dt, kind, phase, rho0, dl, held, mom)
    assert mom[Momentum.BED_SHEAR, 0, 0] == pytest.approx(-8.0 * dt * dl)
    assert mom[Momentum.BED_SHEAR, 1, 0] == pytest.approx(3.0 * dt * dl)  # the held grain's 5 Pa is not counted
