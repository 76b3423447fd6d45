"""Helpers shared by the test tiers: paths, coarse cases, the shipped case and study files, the CLI as a
subprocess, neighbour rows on a lattice.  conftest.py turns some of them into fixtures; test modules import
them from here (never from one another)."""

from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest

from wcmps_cli.config import load_case
from wcmps_cli.io.checkpoint import Checkpointer, list_checkpoints, read_checkpoint
from wcmps_cli.neighbours.cell_list import bin_particles, brute_force_neighbours, build_neighbour_rows
from wcmps_cli.runner import Run
from wcmps_cli.studies import is_study_file, load_study, study_runs

ROOT = Path(__file__).resolve().parents[1]
CASES = ROOT / "cases"
STUDIES = CASES / "studies"
STRESS_SUITE = STUDIES / "stress_suite.yaml"
WATER = CASES / "dambreak_water.yaml"
POISEUILLE = CASES / "poiseuille_bingham.yaml"
COLLAPSE = CASES / "granular_collapse_lajeunesse2005.yaml"
EROSIONAL = CASES / "erosional_dambreak_fraccarollo2002.yaml"
# the erosional case with its bed grains moving as particles (E3) instead of its bed load (E7)
PARTICLE_BED = "materials.pvc_bed.erosion.bed_load=none"
TWO_LAYER = CASES / "two_layer_rest.yaml"
HYDROSTATIC = CASES / "hydrostatic_tank.yaml"
COARSE = ["numerics.dl=0.0073"]  # a/20: ~1,800 particles, ~1,000 steps per 0.06 s
# The source paper's glass beads (Herschel-Bulkley-Papanastasiou, Drucker-Prager with the dynamic p', mu_max =
# 100 Pa s), as the collapse case shipped them before mu(I): tests of the viscoplastic options pin it explicitly.
PAPER_BEADS = (
    "materials.beads.rheology={model: herschel_bulkley, consistency: 1.5, flow_index: 1.0, "
    "yield_stress: {cohesion: 0.0, friction_angle: 22.0, effective_pressure: dynamic}, "
    "regularisation: papanastasiou, papanastasiou_m: 50.0, mu_max: 100.0}"
)
NO_STILL = np.zeros(0, np.int8)  # still rows of a kernel called with skip_still False (physics.bed_mobility.still_rows)


# --------------------------------------------------------------------------- cases
def coarse_case(*overrides: str):
    """The water dam break at dl = 0.0073 m with ``key=value`` overrides."""
    return load_case(WATER, COARSE + list(overrides))


def case_files() -> list[Path]:
    """Every case file shipped under cases/ (study files excluded), sorted."""
    return sorted(p for p in CASES.rglob("*.yaml") if not is_study_file(p))


def study_files() -> list[Path]:
    """Every study file shipped under cases/studies/, sorted."""
    return sorted(p for p in CASES.rglob("*.yaml") if is_study_file(p))


def shipped_runs(*overrides: str) -> list[tuple[str, object]]:
    """(id, case) of every top-level cases/*.yaml and of every run of every study file, with ``overrides``."""
    out = [(p.stem, load_case(p, list(overrides))) for p in sorted(CASES.glob("*.yaml")) if not is_study_file(p)]
    for path in study_files():
        out += [(f"{path.stem}/{r.name}", r.case) for r in study_runs(load_study(path), path, overrides)]
    return out


# --------------------------------------------------------------------------- the CLI as a subprocess
def run_and_resume(case, t_mid: float, folder: Path) -> tuple[Run, Run]:
    """Run ``case`` to its end with a checkpoint at ``t_mid`` [s] (in ``folder``), then continue a second run from
    that checkpoint to the end: (direct run, resumed run)."""
    direct = Run(case)
    ck = Checkpointer(folder, keep=5)
    direct.sim.add_schedule("checkpoint", t_mid, lambda s: ck.write(direct.checkpoint()), fire_at_start=False)
    direct.run()
    mid = next(p for p in list_checkpoints(folder) if read_checkpoint(p).t == pytest.approx(t_mid))
    resumed = Run(None, checkpoint=read_checkpoint(mid))
    resumed.run()
    return direct, resumed


def compile_threads() -> int:
    """Compiled-loop threads of the tests, in process and in CLI subprocesses: NUMBA_NUM_THREADS if set, else 1."""
    return int(os.environ.get("NUMBA_NUM_THREADS", "1"))


def cli_env() -> dict[str, str]:
    return dict(os.environ, PYTHONPATH=str(ROOT), NUMBA_NUM_THREADS=str(compile_threads()))


def cli_args(*args: str) -> list[str]:
    return [sys.executable, "-m", "wcmps_cli", *args]


def run_cli(*args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    """``python -m wcmps_cli ARGS`` in a subprocess (real exit code, real stderr)."""
    return subprocess.run(cli_args(*args), env=cli_env(), cwd=ROOT, capture_output=True, text=True, timeout=timeout)


def set_args(*overrides: str) -> list[str]:
    """``--set`` arguments for the coarse water dam break with ``overrides``."""
    return [a for o in COARSE + list(overrides) for a in ("--set", o)]


def water_run_args(out, *overrides: str) -> list[str]:
    """``run`` arguments for the coarse water dam break into the run folder ``out``."""
    return ["run", str(WATER), "--out", str(out), *set_args(*overrides)]


# --------------------------------------------------------------------------- neighbour rows
def square_lattice(re_over_dl: float, kernel: int, dl: float = 0.01, side: float = 0.3):
    """A square lattice of spacing ``dl`` [m] filling a ``side`` x ``side`` box, with its neighbour rows within
    re = re_over_dl dl: (x, interior, nbr, cnt, re, kernel, n0, lam), ``interior`` marking the particles whose
    kernel (and one spacing more) lies inside the box."""
    from wcmps_cli.geometry.primitives import lattice_block
    from wcmps_cli.operators.weights import lattice_constants

    re = re_over_dl * dl
    x = lattice_block((0.0, 0.0), (0.0, 0.0), (side, side), dl)
    interior = np.all(np.abs(x - side / 2) < side / 2 - re - dl, axis=1)
    nbr, cnt = neighbour_rows(x, len(x), re)
    n0, lam = lattice_constants(dl, re, kernel)
    return x, interior, nbr, cnt, re, kernel, n0, lam


def neighbour_rows(x: np.ndarray, n_dest: int, r: float, cap: int = 64) -> tuple[np.ndarray, np.ndarray]:
    """Cell-list neighbour rows (the solver's builder) of the first ``n_dest`` particles within ``r``."""
    lo = x.min(axis=0) - r
    nx, ny = (np.ceil((x.max(axis=0) + r - lo) / r)).astype(int)
    start = np.zeros(nx * ny + 1, np.int32)
    order = np.zeros(len(x), np.int32)
    bin_particles(x, lo[0], lo[1], r, nx, ny, start, order)
    nbr = np.zeros((n_dest, cap), np.int32)
    cnt = np.zeros(n_dest, np.int32)
    worst = build_neighbour_rows(x, n_dest, r, lo[0], lo[1], r, nx, ny, 0.0, start, order, nbr, cnt)
    assert worst <= cap
    return nbr, cnt


def brute_force_rows(x: np.ndarray, r: float) -> tuple[np.ndarray, np.ndarray]:
    """Neighbour rows (sorted) of every particle within ``r`` by the all-pairs reference."""
    rows = brute_force_neighbours(x, len(x), r)
    cap = max(len(s) for s in rows)
    nbr = np.zeros((len(x), cap), np.int32)
    cnt = np.zeros(len(x), np.int32)
    for i, s in enumerate(rows):
        nbr[i, : len(s)] = sorted(s)
        cnt[i] = len(s)
    return nbr, cnt


# issue 22's second material: a sand at 32 deg (cases/studies/granular_rest_sand.yaml), a 45 deg wedge 0.1 m high
SAND = [
    "materials.beads.rheology.mu_s=0.625",
    "materials.beads.rheology.mu_2=0.90",
    "materials.beads.rheology.grain_diameter=0.0005",
]
SAND_WEDGE = SAND + ["geometry.blocks.0.polygon=[[0.0, 0.0], [0.1, 0.0], [0.0, 0.1]]", "domain.hi=[0.25, 0.11]"]


# --------------------------------------------------------------------------- the generic step, compiled once
# On an empty cache (a fresh clone) every pytest-xdist worker's first run compiled the generic step at the same time,
# each for one to two minutes of a core: the same work twice.  Instead the controller starts one `wcmps compile` (the
# generic step) in the background before the workers start (conftest.pytest_configure), the unit tests, which call
# kernels and not the step, run first, and every other test waits for that compile and loads its result.
# WCMPS_TEST_PRECOMPILE=0 turns this off.
COMPILE_DONE = "WCMPS_TEST_COMPILE_DONE"  # environment: the file the background compile writes its exit code to
COMPILE_WAIT = 900.0  # the longest a test waits for it [s]; after that it compiles what it needs itself


def start_generic_compile() -> None:
    """Start ``wcmps compile`` (the generic step) in the background when the tests use the generic step and the
    cache lacks it; its exit code goes to the file named by $WCMPS_TEST_COMPILE_DONE, which the workers inherit."""
    if os.environ.get(COMPILE_DONE) or os.environ.get("WCMPS_TEST_PRECOMPILE", "1") == "0":
        return
    if os.environ.get("WCMPS_STEP") != "generic":
        return
    from wcmps_cli.integrator import specialise, stepper

    if specialise._has_entries(stepper.advance) is not False:  # cached already, or numba's index cannot be read
        return
    done = Path(tempfile.mkdtemp(prefix="wcmps-test-compile-")) / "exit_code"
    os.environ[COMPILE_DONE] = str(done)
    wrapper = (  # `wcmps compile`, then its exit code into the file, whatever it was
        f"import subprocess, sys, pathlib; r = subprocess.call({cli_args('compile')!r}, "
        "stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL); pathlib.Path(sys.argv[1]).write_text(str(r))"
    )
    subprocess.Popen([sys.executable, "-c", wrapper, str(done)], env=cli_env(), cwd=ROOT)


def wait_for_generic_compile() -> None:
    """Return once the background compile of :func:`start_generic_compile` has ended (at once if none runs)."""
    path = os.environ.get(COMPILE_DONE)
    deadline = time.monotonic() + COMPILE_WAIT
    while path and not os.path.exists(path) and time.monotonic() < deadline:
        time.sleep(0.2)


def is_unit_test(item) -> bool:
    """The pytest item is in tests/unit."""
    return Path(str(item.fspath)).parent.name == "unit"


def runs_without_the_step(item) -> bool:
    """The pytest item needs no compiled step of the tests' cache: a unit test, or one marked ``no_step`` (it
    validates and stops, or compiles into a cache of its own).  Such tests run while the generic step compiles."""
    return is_unit_test(item) or item.get_closest_marker("no_step") is not None


def timed_lines(args: list[str], env: dict[str, str], timeout: float = 300) -> tuple[list[tuple[float, str]], int]:
    """(seconds since the start, line) of everything the command writes on stderr, and its exit code."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(args, env=env, stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True)
    lines = [(time.perf_counter() - t0, line.rstrip("\n")) for line in proc.stderr]
    code = proc.wait(timeout=timeout)
    lines.append((time.perf_counter() - t0, "<exit>"))
    return lines, code


def check_a_cached_step_is_seen(env: dict[str, str], out: Path) -> list[str]:
    """With the step of the coarse water dam break in the cache that ``env`` names: ``wcmps info`` says cached, and
    a short run into ``out`` says so on its first line and loads the step instead of compiling it.  Returns the
    lines of the run's log.txt."""
    info = subprocess.run(cli_args("info", str(WATER), *set_args()), env=env, capture_output=True, text=True)
    assert "compiled    yes: the step kernels of this plan are cached" in info.stdout, info.stdout
    lines, code = timed_lines(cli_args("run", str(WATER), "--out", str(out), *set_args("numerics.end_time=0.004")), env)
    assert code == 0, lines
    assert lines[0][1].endswith("compiled kernels cached"), lines
    assert any("step kernels loaded from the cache" in line for _, line in lines), lines
    return (out / "log.txt").read_text().splitlines()
