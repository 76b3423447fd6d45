"""Runs that stop early keep their data: guard stops (CLI exit 3, diagnosis, failed frame, last good checkpoint)
and SIGINT/SIGTERM (checkpoint of the last step, then a restart that completes the run)."""

from __future__ import annotations

import json
import signal
import subprocess

import meshio
import numpy as np
import pytest

from wcmps_cli.codes import Info, Status
from wcmps_cli.io.checkpoint import list_checkpoints, read_checkpoint
from wcmps_cli.io.vtu import read_pvd
from wcmps_cli.simulation import Simulation, SimulationError

from ..helpers import ROOT, cli_args, cli_env, coarse_case, run_cli

pytestmark = [pytest.mark.integration, pytest.mark.slow]

# c0 = 1 m/s for a flow reaching ~2.4 m/s: the density guard trips after ~14 steps.
DIVERGING = ("numerics.end_time=0.3", "numerics.cfl=1", "numerics.c0=1", "output.checkpoint_interval=0.01")


def test_guard_status_reaches_the_caller_with_its_details():
    """In process: the density guard stops advance with Status.DENSITY, a guard status, and the particle, place
    and value it tripped on; the state is left as it failed (the step was taken)."""
    sim = Simulation(coarse_case(*DIVERGING[:3], "output.frame_interval=null"))
    with pytest.raises(SimulationError) as exc:
        sim.run()
    assert exc.value.code == Status.DENSITY and Status(exc.value.code).is_guard
    info = sim.wk.info
    i = int(info[Info.PARTICLE])
    assert 0 <= i < sim.state.n_material
    assert np.allclose(sim.state.x[i], info[[Info.X, Info.Y]])
    assert info[Info.VALUE] > sim.case.numerics.max_density_deviation
    assert sim.wk.nd[i] / sim.prm.lattice.n0 - 1.0 == pytest.approx(info[Info.VALUE], rel=1e-12)
    assert f"particle {int(sim.state.pid[i])} (pid)" in exc.value.diagnosis
    assert 0 < sim.clock.step < 100


def test_diverging_run_stops_with_diagnosis(tmp_path, water_run_args):
    out = tmp_path / "run"
    r = run_cli(*water_run_args(out, *DIVERGING))
    assert r.returncode == 3
    assert "Traceback" not in r.stderr
    assert "STOPPED: the density deviation n*/n0 - 1 = " in r.stderr
    assert "raise numerics.c0 or numerics.expected_velocity, or lower numerics.cfl" in r.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "stopped by guard" and summary["diagnosis"].startswith("the density deviation")
    assert "STOPPED" in (out / "log.txt").read_text()
    # The failed state is kept for inspection, outside the collection ...
    (failed,) = (out / "frames").glob("failed_*.vtu")
    assert meshio.read(failed).points.shape[0] == summary["particles"]["total"]
    assert all(not name.startswith("failed") for _, name in read_pvd(out / "frames" / "frames.pvd"))
    # ... and the last checkpoint is the last good one, not the failed state.
    last = read_checkpoint(list_checkpoints(out / "checkpoints")[-1])
    # (checkpoints every 0.01 s: the last one written lies within one interval before the failed step)
    t_failed = summary["simulated_time"]
    assert last.step < summary["steps"] and t_failed - 0.01 - 1e-9 <= last.t < t_failed and last.t >= 0.01 - 1e-9
    assert summary["checkpoint"].endswith(f"checkpoint_{last.step:09d}.h5")


def test_guard_writes_failed_frame_without_frame_output(tmp_path, water_run_args):
    out = tmp_path / "run"
    r = run_cli(*water_run_args(out, *DIVERGING, "output.frame_interval=null"))
    assert r.returncode == 3 and "Traceback" not in r.stderr
    (only,) = (out / "frames").iterdir()
    assert only.name.startswith("failed_") and only.suffix == ".vtu"


@pytest.mark.parametrize("signum, code", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_signal_checkpoints_and_restart_continues(tmp_path, water_run_args, signum, code):
    out = tmp_path / "run"
    args = water_run_args(out, "numerics.end_time=0.3", "output.frame_interval=0.05")
    proc = subprocess.Popen(cli_args(*args), cwd=ROOT, env=cli_env(), stderr=subprocess.PIPE, text=True)
    try:
        for line in proc.stderr:  # the first progress line comes after the first chunk of steps
            if " step " in line and "dt = " in line:
                break
        proc.send_signal(signum)
        rest = proc.stderr.read()
        proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == code, rest
    assert "Traceback" not in rest
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == f"interrupted by signal {signal.Signals(signum).name}"
    ck = read_checkpoint(list_checkpoints(out / "checkpoints")[-1])
    assert ck.step == summary["steps"] and 0.0 < ck.t < 0.3

    r = run_cli("restart", str(out))
    assert r.returncode == 0, r.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "completed" and summary["simulated_time"] == 0.3
    times = [t for t, _ in read_pvd(out / "frames" / "frames.pvd")]
    assert times == pytest.approx(np.arange(7) * 0.05, abs=1e-12)
