"""Implicit viscous step in a run: backward-Euler decay far above the explicit limit, agreement with the
explicit integration on the Poiseuille start-up, unconverged solves counted and logged."""

from __future__ import annotations

import numpy as np
import pytest

from wcmps_cli.config import load_case
from wcmps_cli.simulation import Simulation

from ..helpers import CASES, POISEUILLE

pytestmark = [pytest.mark.integration, pytest.mark.slow]


def _shear_decay(integration: str, t_end: float, steps: int = 1, theta: float = 1.0) -> tuple[float, Simulation]:
    """Decay of u_x = U sin(pi y/H) between no-slip walls (Newtonian, nu = 0.01 m^2/s, no gravity).

    The run is split into ``steps`` equal intervals (one time step each when t_end/steps is below the
    CFL step).  Returns the amplitude ratio A(t_end)/A(0), the projection on the sine over the middle section.
    """
    case = load_case(
        POISEUILLE,
        [
            "gravity=[0.0, 0.0]",
            "materials.bingham.rheology.yield_stress.cohesion=0.0",
            "materials.bingham.rheology.consistency=10.0",
            "materials.bingham.rheology.mu_max=10.0",
            "numerics.cfl=1.0",
            f"numerics.viscous_integration={integration}",
            f"numerics.implicit_solver.theta={theta!r}",
            f"numerics.end_time={t_end!r}",
            "output.sample_interval=1.0",
            "analysis=null",
            # the boundary rows at rest: the viscous operator is then one matrix, whose eigenmode both integrators
            # follow exactly (the face walls' boundary velocities are extrapolated from the last step's)
            "geometry.walls.slip=no_slip",
        ],
    )
    sim = Simulation(case)
    s = sim.state
    n = s.n_material
    mode = np.sin(np.pi * s.x[:n, 1] / 0.02)
    s.v[:n, 0] = 1e-3 * mode
    mid = (s.x[:n, 0] > 0.02) & (s.x[:n, 0] < 0.04)
    a0 = np.dot(s.v[:n, 0][mid], mode[mid])
    pid_mid = s.pid[:n][mid]
    for k in range(1, steps + 1):  # each interval ends on a sample, the steps land on k t_end/steps
        sim.run(until=k * t_end / steps)
    order = np.argsort(s.pid[:n])
    u = s.v[:n, 0][order][np.searchsorted(s.pid[:n][order], pid_mid)]
    return float(np.dot(u, mode[mid]) / a0), sim


def test_implicit_shear_decay_far_above_explicit_limit():
    """Given dt = CFL dl/c0 ~ 40 x the explicit viscous limit, the mode decays as backward Euler predicts.

    The explicit reference (forward Euler at its stable dt) measures the discrete decay rate
    lambda_h from A_N/A_0 = (1 - lambda_h dt_e)^N; backward Euler must then give
    (1 + lambda_h dt_i)^-N_i.  Both formulas are exact for the discrete eigenmode, so what is left
    is the projection of the initial sine on faster modes (the next, 9 lambda, by (1 + 9 lambda dt)^-4 < 1e-2
    against 0.3 for the first) and the weak pressure coupling: 1 % covers them.
    """
    t_end = 7.6e-3
    r_exp, se = _shear_decay("explicit", t_end)
    r_imp, si = _shear_decay("implicit", t_end, steps=4)  # dt_i = 1.9e-3 s, just under CFL dl/c0 = 2e-3 s
    dt_e = t_end / se.clock.step
    dt_i = t_end / si.clock.step
    limit = se.case.numerics.viscous_cfl * 0.002**2 / 0.01
    assert si.clock.step == 4 and dt_i > 30 * limit
    lam = (1.0 - r_exp ** (1.0 / se.clock.step)) / dt_e
    assert lam * dt_i > 0.2  # the slowest mode alone changes by > 20 % per step: far from the small-dt regime
    assert r_imp == pytest.approx((1.0 + lam * dt_i) ** -si.clock.step, rel=0.01)
    assert si.summary()["implicit_solver"]["unconverged_solves"] == 0


def test_crank_nicolson_shear_decay_follows_its_amplification_factor():
    """Given the same mode and steps, theta = 1/2 gives ((1 - lambda dt/2)/(1 + lambda dt/2))^N, not backward Euler's.

    lambda_h from the explicit reference as above; at lambda dt ~ 0.3 the two factors differ by ~15 % over the
    four steps, against the 1 % the projection on faster modes and the pressure coupling allow.
    """
    t_end = 7.6e-3
    r_exp, se = _shear_decay("explicit", t_end)
    r_cn, sc = _shear_decay("implicit", t_end, steps=4, theta=0.5)
    r_be, _ = _shear_decay("implicit", t_end, steps=4)
    lam = (1.0 - r_exp ** (1.0 / se.clock.step)) / (t_end / se.clock.step)
    z = lam * t_end / sc.clock.step
    assert r_cn == pytest.approx(((1.0 - z / 2) / (1.0 + z / 2)) ** sc.clock.step, rel=0.01)
    assert abs(r_cn - np.exp(-lam * t_end)) < 0.25 * abs(r_be - np.exp(-lam * t_end))  # second against first order


def test_explicit_and_implicit_agree_on_poiseuille_start_up():
    """Given the Bingham Poiseuille start-up to t = 0.05 s, both integrations give the same u(y).

    Tolerance: backward Euler at dt_i = CFL dl/c0 = 4e-4 s (lagged mu_eff) against forward Euler at
    the viscous limit; the slowest Newtonian mode has lambda = nu pi^2/(2h)^2 = 25 1/s, so the first-
    order time error on the transient is ~ lambda^2 dt t/2 ~ 0.6 % of it, and the transient is ~30 %
    of the profile at t = 0.05 s: ~0.2 %.  The plug (mu = mu_max) and the yield surfaces add an O(dt)
    lag of the same size; 2 % of the profile norm bounds both with margin.
    """
    out = {}
    for mode in ("explicit", "implicit"):
        case = load_case(POISEUILLE, [f"numerics.viscous_integration={mode}", "numerics.end_time=0.05"])
        sim = Simulation(case)
        sim.run()
        s = sim.state
        n = s.n_material
        order = np.argsort(s.pid[:n])
        out[mode] = (s.x[:n][order], s.v[:n, 0][order], sim)
    x, ue, se = out["explicit"]
    _, ui, si = out["implicit"]
    mid = (x[:, 0] > 0.02) & (x[:, 0] < 0.04)
    diff = np.linalg.norm(ui[mid] - ue[mid]) / np.linalg.norm(ue[mid])
    assert diff < 0.02
    assert si.clock.step * 5 < se.clock.step  # the point of it: dt no longer set by mu_max


def test_viscous_limit_ratio_predicts_the_step_ratio():
    """The a priori ratio (CFL step at rest over the explicit viscous limit) is the measured ratio of mean steps.

    Bounds from the step rules: the explicit run sits on its viscous limit, the implicit one on the CFL step
    C dl/(c0 + |u|max), which the flow shortens by the factor 1 + |u|max/c0 (the ratio is an at-rest figure),
    and the implicit run's last step is cut to land on t_end (1/N of its mean at most).
    """
    from wcmps_cli import params
    from wcmps_cli.integrator.plan import viscous_limit_ratio

    case = load_case(POISEUILLE, ["numerics.end_time=0.05"])
    predicted = viscous_limit_ratio(params.from_case(case))
    mean_dt, umax = {}, 0.0
    for mode in ("explicit", "implicit"):
        sim = Simulation(load_case(POISEUILLE, ["numerics.end_time=0.05", f"numerics.viscous_integration={mode}"]))
        sim.run()
        mean_dt[mode] = sim.time_step_stats()["mean_dt"]
        umax = max(umax, float(np.abs(sim.state.v).max()))
        steps = sim.clock.step
    measured = mean_dt["implicit"] / mean_dt["explicit"]
    c0 = params.from_case(case).eos.c0
    assert predicted / ((1.0 + umax / c0) * (1.0 + 1.0 / steps)) <= measured <= predicted * (1.0 + 1e-12)


def test_unconverged_solves_are_counted_and_logged():
    """Given a CG iteration cap too small for the tolerance, the run says so (summary and event log)."""
    case = load_case(
        POISEUILLE,
        [
            "numerics.viscous_integration=implicit",
            "numerics.max_steps=5",
            "numerics.implicit_solver.max_iterations=1",
            "numerics.implicit_solver.tolerance=1e-12",
        ],
    )
    sim = Simulation(case)
    sim.run()
    cg = sim.summary()["implicit_solver"]
    assert cg["unconverged_solves"] == 5 and cg["max_cg_iterations"] == 1
    assert any("max_iterations = 1" in e for e in sim.events)


def test_the_warm_start_saves_cg_iterations_and_keeps_a_restart_exact():
    """numerics.implicit_solver.warm_start: the CG starts from the last step's viscous acceleration, so it needs
    fewer iterations for the same answer (within the solver tolerance); a snapshot makes the next solve start cold,
    as the restored run does, so the continuation repeats the run to the bit."""
    from wcmps_cli.codes import CgStat

    def case(warm: bool, t_end: float = 0.04):
        return load_case(
            CASES / "granular_collapse_lajeunesse2005.yaml",
            [
                "numerics.dl=0.005",
                "numerics.viscous_integration=implicit",
                # the Laplacian artificial viscosity is inside the implicit system; the corrected form, applied
                # explicitly after the solve, leaves a system the cold start solves about as fast (0.99 of it)
                "numerics.artificial_viscosity_form=laplacian",
                f"numerics.implicit_solver.warm_start={warm}",
                f"numerics.end_time={t_end}",
                "output.frame_interval=null",
                "analysis=null",
            ],
        )

    warm, cold = Simulation(case(True)), Simulation(case(False))
    warm.run()
    cold.run()
    mean = [s.wk.cg_stats[CgStat.ITERATIONS] / s.wk.cg_stats[CgStat.SOLVES] for s in (warm, cold)]
    assert mean[0] < 0.9 * mean[1]
    assert np.max(np.abs(warm.state.x - cold.state.x)) < 1e-6 * 0.005

    direct, split = Simulation(case(True)), Simulation(case(True))
    direct.run(until=0.02)
    direct.snapshot()  # the checkpoint moment: rows rebuilt, the solve started cold at the next step
    direct.run()
    split.run(until=0.02)
    resumed = Simulation.from_snapshot(split.snapshot())
    resumed.run()
    for name in ("x", "v", "p"):
        np.testing.assert_array_equal(getattr(resumed.state, name), getattr(direct.state, name), err_msg=name)
