"""The compiled step and the user: a run says at once whether it compiles, ``wcmps info`` says whether the
step of a case is cached, a run loads a cached step, and progress lines time the steps, not the compile.  The
cold compile itself (``wcmps compile`` into an empty cache, about 80 s of two cores) is in the validation tier:
tests/validation/test_first_compile.py."""

from __future__ import annotations

import os
import subprocess

import pytest

from wcmps_cli import cli

from ..helpers import COARSE, WATER, check_a_cached_step_is_seen, cli_args, cli_env, set_args

pytestmark = pytest.mark.integration


@pytest.mark.no_step  # an empty cache of its own, and nothing compiled into it
def test_info_in_an_empty_cache_says_the_first_run_compiles(tmp_path):
    """On a fresh machine (an empty cache) ``wcmps info`` says that the first run compiles, and does not compile the
    step itself (its run-time estimate compiles two small kernels)."""
    env = dict(cli_env(), NUMBA_CACHE_DIR=str(tmp_path / "numba"), WCMPS_STEP="auto")
    info = subprocess.run(cli_args("info", str(WATER), *set_args()), env=env, capture_output=True, text=True)
    assert info.returncode == 0, info.stderr
    assert "compiled    no: the first run compiles the step kernels" in info.stdout, info.stdout
    compiled = [p.name for p in (tmp_path / "numba").glob("**/*.nbi")]
    assert not [name for name in compiled if ".advance-" in name], compiled


def test_with_the_step_cached_info_and_a_run_say_so_and_load_it(tmp_path):
    """With a step in the cache (the tests' generic step, which a user's ``wcmps compile`` gives too), info says
    cached, and a run says so on its first line and loads the step instead of compiling it."""
    check_a_cached_step_is_seen(dict(cli_env(), WCMPS_STEP="auto"), tmp_path / "run")  # as a user runs it


@pytest.mark.no_step
def test_the_first_line_says_compiling_before_anything_is_compiled(monkeypatch, tmp_path):
    """The first line of a run comes before the set-up (which compiles): it names the state of the cache."""
    events: list[str] = []
    monkeypatch.setattr("wcmps_cli.integrator.specialise.case_cache_state", lambda case: (False, 21.0))

    class Refused(Exception):
        pass

    def refuse(case):
        events.append("set-up")
        raise Refused

    monkeypatch.setattr("wcmps_cli.runner.Run", refuse)
    monkeypatch.setattr(cli.click, "echo", lambda msg="", **kw: events.append(str(msg)))
    with pytest.raises(Refused):
        cli.run.callback(str(WATER), tmp_path / "out", tuple(COARSE))
    assert len(events) == 2 and events[1] == "set-up", events
    assert "compiling the step kernels (first run on this machine or after an update; about 21 s" in events[0]


class _Clock:
    def __init__(self, t, step, dt=1e-5):
        self.t, self.step, self.dt = t, step, dt


class _Sim:
    def __init__(self):
        self.clock = _Clock(0.0, 0)


@pytest.mark.no_step
def test_progress_times_the_steps_not_the_compile(monkeypatch):
    """The rate and the ETA start at the first progress call (after the first steps), so a compile before it
    does not enter them: 0.01 s simulated per wall second after a 60 s compile gives an ETA of 9 s, not 540."""
    wall = [0.0]
    monkeypatch.setattr(cli.time, "perf_counter", lambda: wall[0])
    lines: list[str] = []
    progress = cli.Progress(0.11, 0.0, lines.append, live=False)
    sim = _Sim()
    wall[0] = 60.0  # the compile and the first chunk of steps
    sim.clock = _Clock(0.01, 20)
    progress(sim)
    assert len(lines) == 1 and "steps/s" not in lines[0] and "step 20" in lines[0]  # stepping, nothing to time yet
    wall[0] = 61.0
    sim.clock = _Clock(0.02, 1020)
    progress(sim)
    assert len(lines) == 2 and "ETA 9 s" in lines[1] and "1,000 steps/s" in lines[1], lines


@pytest.mark.no_step
def test_compile_without_a_case_compiles_the_generic_step(monkeypatch):
    """``wcmps compile`` alone compiles the generic step (one compile serves every plan)."""
    from click.testing import CliRunner

    seen: list[str] = []

    class FakeSimulation:
        compile_seconds, compiled_from = 1.0, "compiled"

        def __init__(self, case):
            seen.append(os.environ.get("WCMPS_STEP", ""))

    monkeypatch.setattr("wcmps_cli.simulation.Simulation", FakeSimulation)
    monkeypatch.setenv("WCMPS_STEP", "auto")
    result = CliRunner().invoke(cli.main, ["compile"])
    assert result.exit_code == 0, result.output
    assert seen == ["generic"], seen
    assert "the generic step (every case)" in result.output and "compiled in 1.0 s" in result.output
