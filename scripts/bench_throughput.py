#!/usr/bin/env python
"""Throughput of the compiled step loop: the water dam break at ~20,000 particles, or any case (--case, --dl).

Runs the case after compilation, on all cores numba sees (NUMBA_NUM_THREADS),
and prints particle-steps per second, peak memory and where a step's time goes
(each kernel timed on its own on the final state).  The last line is a JSON
object for scripts.

    python scripts/bench_throughput.py            # ~20k particles, 0.1 s simulated
    python scripts/bench_throughput.py --per-side 48 --t-end 0.05
    python scripts/bench_throughput.py --case cases/erosional_dambreak_fraccarollo2002.yaml --dl 0.005 --t-end 0.1
    python scripts/bench_throughput.py --from runs/erosional_dambreak_fraccarollo2002 --t-end 0.1

--from continues a stored run (a checkpoint file, or a run folder: its newest) for --t-end more simulated
seconds, with the case it was run with: the profile of a late phase of a flow (at t = 1 s of the erosional case
most of the bed rests and reuses its sums; its first 0.1 s, with the gate lifting, is another mix).
"""

from __future__ import annotations

import argparse
import json
import resource
import time
from pathlib import Path

import numba

from wcmps_cli.config import load_case
from wcmps_cli.config.loader import apply_overrides
from wcmps_cli.config.models import Case
from wcmps_cli.integrator import stepper
from wcmps_cli.io.checkpoint import checkpoint_at
from wcmps_cli.physics.collision import collision_velocity
from wcmps_cli.runner import Run
from wcmps_cli.simulation import Simulation


def kernel_profile(sim: Simulation, repeats: int = 20, batches: int = 5) -> dict[str, float]:
    """Seconds per call of each term of a step (the stepper's own term functions) on the current state.

    Best batch mean: robust to noise.  Terms the step plan does not run are left out.  Each term is called from
    Python, so its figure includes passing the parameter and workspace tuples, about 50 us: most of what the
    small terms show (the staleness check alone takes ~14 us at 11.5k particles).
    """
    s, wk, prm, plan = sim.state, sim.wk, sim.prm, sim.plan
    n_mat, n_press = s.n_material, s.n_pressure
    x_copy = s.x.copy()
    g = prm.forces
    reuse = plan.erosion  # as in a step: the rows that stood still (wk.still, from the last step) reuse their sums
    calls = {
        "neighbour_rebuild": lambda: stepper.rebuild_neighbours(x_copy, n_press, prm, wk),
        "staleness_check": lambda: stepper.list_is_stale(x_copy, prm, wk),
        "boundary_velocities": lambda: stepper.boundary_velocities(plan, s.x, s.v, s.kind, n_mat, 1.0, prm, wk),
        "viscous": lambda: stepper.viscous_term(
            plan, s.v, s.x, s.stress.copy(), s.kind, s.phase, n_mat, n_press, sim.clock.dt, g.gx, g.gy, prm, wk
        ),
        "predict": lambda: stepper.predict_positions(
            s.x, s.v, wk.acc, 0.0, 0.0, 0.0, n_mat, prm.grid.lo0, prm.grid.period, wk.x_pred
        ),
        "pressure": lambda: stepper.pressure_term(
            plan, s.x, s.v, s.kind, s.phase, n_mat, n_press, g.gx, g.gy, sim.clock.dt, reuse, False, prm, wk, s.p
        ),
        "pressure_gradient": lambda: stepper.pressure_gradient_term(
            plan, s.p, s.x, s.kind, s.phase, n_mat, reuse, prm, wk
        ),
        "guards": lambda: stepper.check_guards(s.x, s.v, s.kind, wk.nd, n_mat, plan.bed_load, prm, wk.info),
    }
    if plan.rheology:
        calls["rheology"] = lambda: stepper.material_viscosity_term(
            plan, s.x, s.v, s.p, s.kind, s.phase, n_mat, n_press, reuse, prm, wk
        )
    if plan.collisions:
        col = prm.collision
        calls["collision"] = lambda: collision_velocity(
            s.v, s.x, s.kind, s.phase, wk.nbr, wk.nbr_count, n_mat, col.distance, col.restitution, prm.grid.period,
            prm.eos.rho0, wk.held, plan.erosion, wk.normal, plan.smooth_interface, wk.acc,
        )  # fmt: skip
    if plan.continuity_density:
        calls["density_update"] = lambda: stepper.density_update_term(s.x, s.phase, n_mat, sim.clock.dt, prm, wk, s.p)
    if plan.shifting:
        calls["shifting"] = lambda: stepper.shifting_term(x_copy, s.phase, n_mat, n_press, sim.clock.dt, prm, wk)
    if plan.erosion:
        calls["bed_mobility"] = lambda: stepper.bed_mobility_term(s.x, s.v, s.kind, s.phase, n_mat, n_press, prm, wk)
    stepper.rebuild_neighbours(x_copy, n_press, prm, wk)
    out = {}
    for name, f in calls.items():
        f()
        best = float("inf")
        for _ in range(batches):
            t0 = time.perf_counter()
            for _ in range(repeats):
                f()
            best = min(best, (time.perf_counter() - t0) / repeats)
        out[name] = best
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="cases/dambreak_water.yaml")
    ap.add_argument("--per-side", type=int, default=96, help="particles across the column width a (96: ~20k particles)")
    ap.add_argument("--dl", type=float, help="particle spacing [m] (instead of --per-side, for any case)")
    ap.add_argument("--t-end", type=float, default=0.1, help="simulated seconds to time [s]")
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE")
    ap.add_argument("--from", dest="start", type=Path, help="continue this checkpoint (file or run folder)")
    args = ap.parse_args()

    ck = None
    if args.start is not None:
        ck = checkpoint_at(args.start)
        data = apply_overrides(
            ck.case.model_dump(),
            [f"numerics.end_time={ck.t + args.t_end!r}", "output.frame_interval=null", *args.overrides],
        )
        case = Case.model_validate(data)
    else:
        dl = args.dl if args.dl else 0.146 / args.per_side
        case = load_case(
            args.case,
            [f"numerics.dl={dl!r}", f"numerics.end_time={args.t_end}", "output.frame_interval=null", *args.overrides],
        )
    w0 = time.perf_counter()
    run = Run(case, checkpoint=ck)
    sim = run.sim
    setup = time.perf_counter() - w0
    builds0 = int(sim.wk.builds[0])
    run.run()
    builds = int(sim.wk.builds[0]) - builds0  # neighbour rebuilds
    n = sim.state.n
    steps = sim.clock.step - (ck.step if ck is not None else 0)
    wall = sim.wall_seconds
    pss = steps * n / wall
    profile = kernel_profile(sim)
    step_time = wall / steps
    start = f" from t = {ck.t:.3f} s" if ck is not None else ""
    print(
        f"case {case.name}: {n:,d} particles ({sim.state.counts()}), {steps:,d} steps{start} to t = {sim.clock.t:.3f}"
    )
    print(
        f"threads {numba.get_num_threads()}; setup + compile {setup:.2f} s; run {wall:.2f} s; "
        f"{step_time * 1e3:.3f} ms/step; {builds:,d} neighbour rebuilds"
    )
    print(
        f"throughput {pss / 1e6:.3f} M particle-steps/s "
        f"({steps * sim.state.n_material / wall / 1e6:.3f} M material-particle-steps/s)"
    )
    print("kernel profile (ms per call; a step calls each once, the rebuild every few steps):")
    total = sum(v for k, v in profile.items() if k != "neighbour_rebuild")
    for k, v in sorted(profile.items(), key=lambda kv: -kv[1]):
        print(f"  {k:<22} {v * 1e3:8.3f} ms  {100 * v / step_time:5.1f} % of a step")
    print(f"  (sum without rebuild {total * 1e3:.3f} ms; the rest of a step is the rebuild share and loop overhead)")
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    print(
        json.dumps(
            {
                "case": case.name,
                "particles": n,
                "steps": steps,
                "wall_seconds": wall,
                "particle_steps_per_second": pss,
                "peak_rss_mb": peak,
                "threads": numba.get_num_threads(),
                "ms_per_step": step_time * 1e3,
                "neighbour_rebuilds": builds,
                "profile_ms": {k: v * 1e3 for k, v in profile.items()},
            }
        )
    )


if __name__ == "__main__":
    main()
