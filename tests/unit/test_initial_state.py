"""The material loaded with its weight at t = 0 (numerics.initial_pressure: hydrostatic; physics/initial_state.py)."""

from __future__ import annotations

import numpy as np
import pytest

from wcmps_cli.config import load_case
from wcmps_cli.config.loader import CaseError
from wcmps_cli.operators.weights import divergence_constant, lattice_constants, weight_of_distances
from wcmps_cli.physics.eos import GAMMA
from wcmps_cli.physics.initial_state import compress_columns, vertical_strain, weight_above

from ..helpers import CASES

pytestmark = pytest.mark.unit

G = 9.81


def test_the_weight_above_counts_each_strip_from_its_top():
    """Two strips: water over a denser bed in one, water alone in the other; p = g (sum above rho dl + rho dl/2)."""
    dl = 0.01
    x = np.array([[0.005, 0.005], [0.005, 0.015], [0.005, 0.025], [0.015, 0.005], [0.015, 0.015]])
    rho = np.array([2000.0, 1000.0, 1000.0, 1000.0, 1000.0])
    p = weight_above(x, rho, dl, 0.0, G)
    expected = G * dl * np.array([2 * 1000.0 + 0.5 * 2000.0, 1000.0 + 500.0, 500.0, 1000.0 + 500.0, 500.0])
    np.testing.assert_allclose(p, expected, rtol=1e-12)
    assert not weight_above(x, rho, dl, 0.0, 0.0).any()  # no gravity, no weight


def _pressure_error_of_a_compressed_column(kernel: int, c0: float) -> float:
    """The largest |p_EOS / (rho g depth) - 1| over the particles more than a kernel from the ends of a column of
    water 0.3 m deep (dl = 5 mm, 21 strips) compressed by :func:`compress_columns` (the undisturbed lattice: 1)."""
    dl, rho0 = 0.005, 1000.0
    re = 3.1 * dl
    n0, _ = lattice_constants(dl, re, kernel)
    n1 = divergence_constant(dl, re, kernel)
    nx, ny = 21, 60
    ii, jj = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    x = np.stack([(ii.ravel() + 0.5) * dl, (jj.ravel() + 0.5) * dl], axis=1)
    rho = np.full(len(x), rho0)
    p_h = weight_above(x, rho, dl, 0.0, G)
    compress_columns(x, vertical_strain(p_h, rho, c0, n0, n1, 2), dl, 0.0)
    assert x[:, 1].max() < (ny - 0.5) * dl  # the column is shorter
    middle = np.flatnonzero((np.abs(x[:, 0] - 10.5 * dl) < 0.1 * dl) & (x[:, 1] > 4 * dl) & (x[:, 1] < (ny - 5) * dl))
    worst = 0.0
    for i in middle:
        r = np.hypot(*(x - x[i]).T)
        n = weight_of_distances(r[(r > 0) & (r < re)], re, kernel).sum()
        p = rho0 * c0**2 / GAMMA * ((n / n0) ** GAMMA - 1.0)
        worst = max(worst, abs(p / p_h[i] - 1.0))
    return worst


@pytest.mark.parametrize("kernel", [0, 1])
def test_the_compressed_lattice_carries_its_weight_by_the_equation_of_state(kernel):
    """The compression's EOS pressure is rho g depth to second order in the strain (g H / c0^2, 0.7 % at the bottom
    with c0 = 20 m/s): within 1 % at c0 = 20 m/s (0.37-0.53 % measured), and four times closer at twice c0."""
    coarse = _pressure_error_of_a_compressed_column(kernel, 20.0)
    fine = _pressure_error_of_a_compressed_column(kernel, 40.0)
    assert coarse < 0.01
    assert fine == pytest.approx(coarse / 4.0, rel=0.5)


def test_a_hydrostatic_start_under_a_gravity_ramp_is_refused_naming_both_fields():
    with pytest.raises(CaseError, match="initial_pressure: hydrostatic .* gravity_ramp = 0.2 s"):
        load_case(CASES / "hydrostatic_tank.yaml", ["numerics.initial_pressure=hydrostatic"])
    case = load_case(
        CASES / "hydrostatic_tank.yaml", ["numerics.initial_pressure=hydrostatic", "numerics.gravity_ramp=0"]
    )
    assert case.numerics.initial_pressure == "hydrostatic"
