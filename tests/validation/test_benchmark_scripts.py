"""The benchmark scripts still run against the current step (they call its term functions one by one, so a changed
signature breaks them, and no default test would see it).  A few milliseconds of a coarse case each, on a compiled
cache (a fresh one compiles each term on its own: minutes)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from ..helpers import ROOT, cli_env

pytestmark = [pytest.mark.validation, pytest.mark.slow]


@pytest.mark.parametrize(
    "args",
    [
        ["--per-side", "12", "--t-end", "0.002"],
        ["--case", "cases/erosional_dambreak_fraccarollo2002.yaml", "--dl", "0.02", "--t-end", "0.002"],
    ],
    ids=["water", "erosional"],
)
def test_the_throughput_benchmark_profiles_every_term(args):
    r = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "bench_throughput.py"), *args],
        cwd=ROOT, env=cli_env(), capture_output=True, text=True, timeout=900,
    )  # fmt: skip
    assert r.returncode == 0, r.stderr[-2000:]
    result = json.loads(r.stdout.strip().splitlines()[-1])
    assert result["steps"] > 0 and result["particle_steps_per_second"] > 0
    assert {"viscous", "pressure", "pressure_gradient", "guards"} <= set(result["profile_ms"])
    if "erosional" in args[1]:
        assert {"rheology", "bed_mobility"} <= set(result["profile_ms"])


@pytest.mark.parametrize(
    "script, args",
    [
        ("bench_output.py", ["--end", "0.005", "--repeat", "1", "--dl", "0.0146"]),
        ("bench_scale.py", ["--dl", "0.0146", "--steps", "10"]),
    ],
    ids=["output", "scale"],
)
def test_the_other_benchmarks_run(script, args):
    r = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / script), *args],
        cwd=ROOT, env=cli_env(), capture_output=True, text=True, timeout=900,
    )  # fmt: skip
    assert r.returncode == 0, r.stderr[-2000:]
    if script == "bench_output.py":
        assert "bytes per particle per frame" in r.stdout
    else:
        assert json.loads(r.stdout.splitlines()[-1])["steps"] == 10
