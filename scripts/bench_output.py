"""Output overhead: wall time of a run with VTU frames against the same run without.

Usage: PYTHONPATH=. python scripts/bench_output.py [--end 0.4] [--repeat 3] [--dl 0.0073]

Runs the water dam break (as shipped, dl = a/40, unless --dl) alternately with
``output.frame_interval = 0.01`` and ``null`` (final checkpoint in both), and
prints the median wall and CPU time of each [s], their ratios, and the frame
size in bytes per particle per frame.  On a shared machine the CPU-time ratio
is the steadier figure: the wall time of identical runs varies by tens of per cent.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from wcmps_cli.config import load_case
from wcmps_cli.io.run_folder import RunFolder
from wcmps_cli.runner import Run, execute
from wcmps_cli.simulation import Simulation


def timed_run(end: float, frame_interval: str, root: Path, dl: list[str]) -> tuple[float, float]:
    """(wall, CPU) seconds of :func:`execute`, compile excluded."""
    case = load_case(
        "cases/dambreak_water.yaml",
        dl
        + [
            f"numerics.end_time={end}",
            f"output.frame_interval={frame_interval}",
        ],
    )
    run = Run(case)
    folder = RunFolder(root, echo=None)
    w0, c0 = time.perf_counter(), time.process_time()
    execute(run, folder)
    wall, cpu = time.perf_counter() - w0, time.process_time() - c0
    folder.close()
    return wall, cpu


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--end", type=float, default=0.4, help="simulated end time [s]")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--dl", type=float, help="particle spacing [m] (default: the case's)")
    a = ap.parse_args()
    dl = [f"numerics.dl={a.dl!r}"] if a.dl else []
    walls: dict[str, list[float]] = {"0.01": [], "null": []}
    cpus: dict[str, list[float]] = {"0.01": [], "null": []}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(a.repeat):
            for fi in walls:
                wall, cpu = timed_run(a.end, fi, Path(tmp) / f"{fi}_{k}", dl)
                walls[fi].append(wall)
                cpus[fi].append(cpu)
        frames = sorted((Path(tmp) / "0.01_0" / "frames").glob("frame_*.vtu"))
        n = Simulation(load_case("cases/dambreak_water.yaml", dl)).state.n
        size = sum(f.stat().st_size for f in frames) / len(frames)
    for label, t in (("wall", walls), ("CPU", cpus)):
        on, off = statistics.median(t["0.01"]), statistics.median(t["null"])
        print(
            f"{label}: frames every 0.01 s {[round(x, 2) for x in t['0.01']]} s, median {on:.3f} s "
            f"({len(frames)} frames); "
            f"null {[round(x, 2) for x in t['null']]} s, median {off:.3f} s; "
            f"ratio {on / off:.3f} ({100 * (on / off - 1):+.1f} %)"
        )
    print(f"{size / n:.1f} bytes per particle per frame ({n} particles, {size / 1024:.1f} KiB per frame)")


if __name__ == "__main__":
    main()
