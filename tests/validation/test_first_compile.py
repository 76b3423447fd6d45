"""The first run on a fresh machine: in an empty cache ``wcmps info`` says the step is not compiled, ``wcmps
compile`` says that it compiles before it does, and then info and a run see the cache.  A cold compile of a whole
step takes about 80 s of two busy cores, so this is not in the default run; the default tier checks the messages
of an empty and a filled cache without compiling (tests/integration/test_compile_cache.py)."""

from __future__ import annotations

import subprocess

import pytest

from ..helpers import WATER, check_a_cached_step_is_seen, cli_args, cli_env, set_args, timed_lines

pytestmark = pytest.mark.validation


@pytest.mark.slow
@pytest.mark.no_step  # its own, empty cache
def test_compile_then_info_and_run_see_the_cache(tmp_path):
    """In an empty cache: info says not cached; compile says so on its first line, before compiling, then
    compiles; info then says cached, and a run says so on its first line and loads the step instead of
    compiling it."""
    env = dict(cli_env(), NUMBA_CACHE_DIR=str(tmp_path / "numba"), WCMPS_STEP="auto")  # as a user runs it
    coarse = set_args()
    info = subprocess.run(cli_args("info", str(WATER), *coarse), env=env, capture_output=True, text=True)
    assert info.returncode == 0, info.stderr
    assert "compiled    no: the first run compiles the step kernels" in info.stdout

    lines, code = timed_lines(cli_args("compile", str(WATER), *coarse), env)
    assert code == 0, lines
    (t_first, first), (t_end, _) = lines[0], lines[-1]
    assert "compiling the step kernels (first run on this machine" in first, lines
    assert "step kernels compiled in" in lines[-2][1], lines
    assert t_first < 0.5 * t_end, lines  # said before the compile, not after it

    log = check_a_cached_step_is_seen(env, tmp_path / "run")
    assert log[0].endswith("compiled kernels cached") and "loaded from the cache" in log[2], log[:3]
