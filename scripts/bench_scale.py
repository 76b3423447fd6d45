#!/usr/bin/env python
"""Scale benchmark: a case at a given spacing for a few hundred steps; time per step, throughput, peak memory.

    python scripts/bench_scale.py                                   # ~1,000,000-particle water dam break, 200 steps
    python scripts/bench_scale.py --case cases/erosional_dambreak_fraccarollo2002.yaml --dl 0.0011 --steps 200
    python scripts/bench_scale.py --steps 150 --shuffle --set numerics.reorder_interval=0   # memory order at its worst

--shuffle stores the material particles in random order before the first step (what a flow that has mixed
looks like in memory, at its worst), to measure what the storage order costs and what the periodic reorder
(numerics.reorder_interval) wins back.

Prints the scene build time, the compile/cache-load time, the steps' wall time, ms per step, particle-steps per
second (all particles, and material only), the peak resident memory and its share per particle; the last line
is a JSON object.
"""

from __future__ import annotations

import argparse
import json
import resource
import time

import numba
import numpy as np

from wcmps_cli.config import load_case
from wcmps_cli.runner import Run


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="cases/dambreak_water.yaml")
    ap.add_argument("--dl", type=float, default=0.000206, help="spacing [m] (default: ~1e6 water particles)")
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY.PATH=VALUE")
    ap.add_argument("--shuffle", action="store_true", help="store the material particles in random order first")
    args = ap.parse_args()
    case = load_case(
        args.case,
        [f"numerics.dl={args.dl!r}", f"numerics.max_steps={args.steps}", "output.frame_interval=null", *args.overrides],
    )
    w0 = time.perf_counter()
    run = Run(case)
    if args.shuffle:
        s = run.sim.state
        order = np.arange(s.n)
        order[: s.n_material] = np.random.default_rng(0).permutation(s.n_material)
        run.sim.replace_state(s.take(order))
    setup = time.perf_counter() - w0
    run.run()
    sim = run.sim
    n, steps, wall = sim.state.n, sim.clock.step, sim.wall_seconds
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024.0
    out = {
        "case": case.name,
        "dl": args.dl,
        "particles": n,
        "material": sim.state.n_material,
        "steps": steps,
        "threads": numba.get_num_threads(),
        "setup_seconds": setup,
        "compile_seconds": sim.compile_seconds,
        "wall_seconds": wall,
        "ms_per_step": 1e3 * wall / steps,
        "particle_steps_per_second": n * steps / wall,
        "material_particle_steps_per_second": sim.state.n_material * steps / wall,
        "peak_rss_bytes": peak,
        "bytes_per_particle": peak / n,
        "shuffled": args.shuffle,
    }
    print(
        f"{case.name}: {n:,d} particles ({sim.state.n_material:,d} material), {steps} steps, "
        f"{numba.get_num_threads()} threads"
    )
    print(
        f"setup {setup:.1f} s (compile/cache {sim.compile_seconds:.1f} s); {out['ms_per_step']:.1f} ms/step; "
        f"{out['particle_steps_per_second'] / 1e6:.2f} M particle-steps/s "
        f"({out['material_particle_steps_per_second'] / 1e6:.2f} M material)"
    )
    print(f"peak memory {peak / 2**20:,.0f} MiB = {out['bytes_per_particle']:,.0f} bytes per particle")
    print(json.dumps(out))


if __name__ == "__main__":
    main()
