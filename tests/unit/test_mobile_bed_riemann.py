"""The two-layer (sheet-flow) model of the erosional dam break (analysis/mobile_bed_riemann.py): Ritter's solution
over a fixed bed, both phases' volumes to round-off, self-similarity without friction, the front and the scour
against the sheet coefficient m, the friction's slowing of the front (a constant C_f and the log law), the
characteristic speeds of Eq. (5) and the velocity recovered from the momentum."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wcmps_cli.analysis import mobile_bed_riemann as mbr

pytestmark = pytest.mark.unit

G = 9.81
H0, X_GATE = 0.1, 1.0
BED = mbr.MobileBed(thickness=0.05, grain_density=1540.0, volume_fraction=0.58, friction_angle=27.0)


def run(m, times, *, c_f=0.0, n=400, domain=(0.0, 2.5), start=None):
    return mbr.solve(H0, BED, m, times, x_gate=X_GATE, domain=domain, reservoir_start=start, c_f=c_f, n_cells=n)


def front_over_ritter(p) -> float:
    return mbr.front(p, X_GATE, H0) / mbr.ritter_front(p.t, H0)


def test_a_fixed_bed_gives_ritters_solution_and_converges_to_it():
    errors = []
    for n in (200, 400):
        (p,) = run(0.0, [0.4], n=n)
        assert np.all(p.z_b == BED.thickness) and np.all(p.h_s == 0.0)  # m = 0: nothing erodes
        spread = 3.0 * math.sqrt(G * H0) * p.t  # the rarefaction and the dry-bed wave: -c0 t .. 2 c0 t
        errors.append(float(np.abs(p.h_w - mbr.ritter_depth(p.x, p.t, H0, X_GATE)).sum() * (p.x[1] - p.x[0])))
        errors[-1] /= H0 * spread
    assert errors[1] < 0.005 and errors[1] < 0.6 * errors[0], errors  # first order at the kinks and the dry tip
    assert np.interp(X_GATE, p.x, p.h_w) == pytest.approx(4.0 * H0 / 9.0, rel=0.01)  # Ritter: 4 h0/9 at the dam
    level = 0.03  # Ritter's depth is level h0 at (2 - 3 sqrt(level)) c0 t
    expected = (2.0 - 3.0 * math.sqrt(level)) * math.sqrt(G * H0) * p.t
    assert mbr.front(p, X_GATE, H0, level) == pytest.approx(expected, rel=0.01)


def test_water_and_sediment_volumes_are_conserved_to_round_off():
    ps = run(0.1, [0.0, 0.3, 0.6], c_f=0.01, n=300)
    dx = ps[0].x[1] - ps[0].x[0]
    water = [p.h_w.sum() * dx for p in ps]
    sediment = [p.sediment_top.sum() * dx for p in ps]  # bed + sheet
    assert water[0] == pytest.approx(H0 * X_GATE, rel=1e-12)
    assert max(abs(w / water[0] - 1.0) for w in water) < 1e-13
    assert max(abs(s / sediment[0] - 1.0) for s in sediment) < 1e-13
    assert ps[-1].h_s.max() > 0.0 and ps[-1].z_b.min() < BED.thickness - 1e-3  # the bed did erode and move
    assert min(p.h_w.min() for p in ps) >= -1e-12 * H0


def test_without_friction_the_profiles_at_t_and_2t_coincide_in_x_over_t():
    a, b = run(0.06, [0.2, 0.4], n=500, domain=(0.0, 2.0))
    assert front_over_ritter(a) == pytest.approx(front_over_ritter(b), rel=0.02)  # 0.2 -> 0.4 s at one dx
    xi = (b.x - X_GATE) / b.t
    inside = (xi > -1.2 * math.sqrt(G * H0)) & (xi < 2.2 * math.sqrt(G * H0))
    for name, ref in (("h_w", 0.0), ("sediment_top", BED.thickness), ("u", 0.0)):
        at_a = np.interp(xi, (a.x - X_GATE) / a.t, getattr(a, name)) - ref
        at_b = getattr(b, name) - ref
        assert np.abs(at_a - at_b)[inside].mean() < 0.01 * np.abs(at_b).max(), name
    # the discrete scheme has no length scale either: a grid twice as coarse on a tank twice as long gives, at 2 t,
    # the same numbers in x/t (with friction, whose h/C_f is a length, it does not)
    for c_f, same in ((0.0, True), (0.01, False)):
        (p1,) = run(0.06, [0.2], c_f=c_f, n=200, domain=(0.0, 2.0))
        (p2,) = run(0.06, [0.4], c_f=c_f, n=200, domain=(2.0 * 0.0 - X_GATE, 2.0 * 2.0 - X_GATE))
        assert np.allclose(p1.h_w, p2.h_w, rtol=0, atol=1e-12 * H0) is same
        assert np.allclose(p1.u, p2.u, rtol=0, atol=1e-12) is same


def test_a_thicker_sheet_slows_the_front_and_deepens_the_scour():
    ms = (0.02, 0.05, 0.12)
    ps = [run(m, [0.3], n=300)[0] for m in ms]
    fronts = [front_over_ritter(p) for p in ps]
    scour = [mbr.scour_at(p, X_GATE, BED.thickness, half_width=0.02) for p in ps]
    static = [mbr.scour_at(p, X_GATE, BED.thickness, half_width=0.02, static_bed=True) for p in ps]
    assert all(a > b for a, b in zip(fronts, fronts[1:])), fronts
    assert all(0.0 < a < b for a, b in zip(scour, scour[1:])), scour
    assert all(s > v for s, v in zip(static, scour))  # the sheet's grains lie above the scoured bed
    assert all(0.0 < f < 1.0 for f in fronts)
    (fixed,) = run(0.0, [0.3], n=300)
    assert mbr.surface_at(fixed, X_GATE, BED.thickness) == pytest.approx(4.0 * H0 / 9.0, rel=0.02)


def test_bed_friction_slows_the_front_in_time():
    times = [0.25, 0.5, 1.0]
    free = [front_over_ritter(p) for p in run(0.06, times, n=300)]
    rough = [front_over_ritter(p) for p in run(0.06, times, c_f=0.01, n=300)]
    assert all(r < f for r, f in zip(rough, free))
    assert all(a > b for a, b in zip(rough, rough[1:])), rough
    assert rough[0] - rough[-1] > 2.0 * abs(free[0] - free[-1]), (rough, free)


def test_the_log_law_friction_is_keulegans_and_a_rougher_bed_slows_the_front_more():
    k_s = 0.01
    for log_term in (3.0, 5.0):  # h = k_s e^L / 11 gives C_f = (kappa / L)^2
        h = k_s * math.exp(log_term) / 11.0
        assert mbr.log_law_friction(np.array([h]), k_s)[0] == pytest.approx((0.41 / log_term) ** 2, rel=1e-12)
    shallow = mbr.log_law_friction(np.array([1e-6, k_s * math.e / 11.0, 0.0]), k_s)
    assert np.allclose(shallow, 0.41**2, rtol=1e-12)  # the logarithm held at 1 below h = e k_s / 11, and when dry
    times = [0.25, 0.5, 1.0]
    fronts = [
        [
            front_over_ritter(p)
            for p in mbr.solve(H0, BED, 0.0, times, x_gate=X_GATE, domain=(0.0, 3.5), roughness=k, n_cells=350)
        ]
        for k in (None, 0.001, 0.01)
    ]
    for free, smooth, rough in zip(*fronts):
        assert free > smooth > rough
    for law in fronts[1:]:
        assert law[0] > law[1] > law[2]  # a length (k_s) in the friction: not self-similar, slower in time
    with pytest.raises(ValueError, match="not both"):
        mbr.solve(H0, BED, 0.0, [0.1], x_gate=X_GATE, domain=(0.0, 2.5), c_f=0.01, roughness=k_s)


def test_the_sheet_is_at_coulomb_equilibrium_with_the_water_shear():
    c_f, u = 0.01, np.array([0.3, 1.0, 1.5])
    m = mbr.sheet_coefficient(c_f, BED)
    h_s = m * u**2 / G
    shear = BED.water_density * c_f * u**2
    strength = (BED.grain_density - BED.water_density) * BED.volume_fraction * G * h_s
    assert np.allclose(shear, strength * math.tan(math.radians(BED.friction_angle)), rtol=1e-12)
    rho_m = BED.volume_fraction * BED.grain_density + (1.0 - BED.volume_fraction) * BED.water_density
    assert BED.sheet_density == pytest.approx(rho_m, rel=1e-12)


def physics(m):
    return mbr._Physics(g=G, m=m, rho_w=BED.water_density, rho_m=BED.sheet_density, h_eps=1e-6 * H0)


@pytest.mark.parametrize("m", [0.0, 0.03, 0.15])
def test_the_wave_speeds_are_the_eigenvalues_of_the_systems_jacobian(m):
    """Eq. (5) against the eigenvalues of dF/dU + g M e_3 (dz_b/dU), by central differences in U."""
    ph = physics(m)
    rng = np.random.default_rng(7)
    states = [(0.1, 0.0), (0.04, 0.6), (0.005, 1.2), (0.0, 1.0), *zip(rng.uniform(0, 0.1, 4), rng.uniform(-1, 2, 4))]
    for h_w, u in states:
        if m == 0.0 and h_w == 0.0:
            continue
        h_s = m * u * u / G
        U = np.array([h_w, BED.thickness + h_s, ph.column_mass(h_w, h_s) * u])

        def parts(U):
            v = ph.velocity(np.array([U[0]]), np.array([U[2]]))
            hs = ph.sheet(v)
            M = ph.column_mass(np.array([U[0]]), hs)
            return ph.flux(np.array([U[0]]), hs, M, v)[:, 0], (U[1] - hs)[0]

        J = np.zeros((3, 3))
        dzb = np.zeros(3)
        for k in range(3):
            e = np.zeros(3)
            e[k] = 1e-7 * max(abs(U[k]), 1e-3)
            (fp, zp), (fm, zm) = parts(U + e), parts(U - e)
            J[:, k] = (fp - fm) / (2 * e[k])
            dzb[k] = (zp - zm) / (2 * e[k])
        J[2] += G * ph.column_mass(h_w, h_s) * dzb
        eig = np.linalg.eigvals(J)
        assert np.abs(eig.imag).max() < 1e-6 * np.abs(eig).max()  # hyperbolic here
        slow, fast = ph.wave_speeds(np.array([h_w]), np.array([u]))
        assert slow[0] == pytest.approx(eig.real.min(), abs=1e-5) and fast[0] == pytest.approx(eig.real.max(), abs=1e-5)


@pytest.mark.parametrize("m", [0.0, 0.01, 0.15])
def test_the_velocity_is_recovered_from_the_momentum(m):
    ph = physics(m)
    rng = np.random.default_rng(3)
    h_w = np.concatenate([rng.uniform(1e-3, 0.2, 50), np.full(5, 0.0 if m > 0 else 1e-3)])
    u = rng.uniform(-2.0, 2.0, h_w.size)
    q = ph.column_mass(h_w, ph.sheet(u)) * u
    assert np.allclose(ph.velocity(h_w, q), u, rtol=1e-10, atol=1e-12)
    assert np.all(ph.velocity(np.zeros(3), np.zeros(3)) == 0.0)  # dry and at rest


def test_a_fixed_bed_with_bumps_keeps_them_and_barely_slows_the_front():
    """Three bumps 5 mm high and 1.5-2 cm long (the shape a 5 mm eroding run leaves; docs/numerics.md, "What the
    eroded bed's shape costs the front") in the shallow-water model with the log-law friction: the bed keeps them,
    the water climbs them, and the front at 1 s moves by under 1 %."""
    bumps = [(1.15, 1.17), (1.505, 1.52), (1.715, 1.735)]

    def offset(x):
        return sum(np.where((x > a) & (x < b), 0.005, 0.0) for a, b in bumps)

    def fronts(bed_offset):
        ps = mbr.solve(
            H0, BED, 0.0, [0.5, 1.0], x_gate=X_GATE, domain=(0.0, 2.5), roughness=0.0105, n_cells=2000,
            bed_offset=bed_offset,
        )  # fmt: skip
        return ps, [front_over_ritter(p) for p in ps]

    flat_profiles, flat = fronts(None)
    bumpy_profiles, bumpy = fronts(offset)
    p = bumpy_profiles[-1]
    assert np.allclose(p.z_b, BED.thickness + offset(p.x))  # m = 0: the bumps stay as they are
    on_bump = (p.x > 1.505) & (p.x < 1.52)
    assert np.all(p.surface[on_bump] > p.z_b[on_bump])  # wetted: the wave has passed over them
    for a, b in zip(flat, bumpy):
        assert b <= a and a - b < 0.01 * a
