"""Fixtures shared by every tier (the helpers they wrap are in tests/helpers.py)."""

from __future__ import annotations

import os

import numba
import pytest

from .helpers import (
    coarse_case,
    compile_threads,
    is_unit_test,
    runs_without_the_step,
    start_generic_compile,
    wait_for_generic_compile,
)
from .helpers import water_run_args as _water_run_args

# The tests run the step of some thirty plans: the generic step (one compile for all of them) is cheaper than thirty
# specialised ones (wcmps_cli.integrator.specialise).  CLI subprocesses inherit it; tests of the specialised step set
# WCMPS_STEP themselves, and tests/validation/test_specialised_step.py holds the two to the same bits.
os.environ.setdefault("WCMPS_STEP", "generic")


@pytest.fixture(autouse=True, scope="session")
def compiled_loop_threads():
    """In-process runs use the thread count of the CLI runs (helpers.compile_threads: NUMBA_NUM_THREADS, else 1):
    the test cases are small, and two threads on two shared cores wait on each other at every parallel loop."""
    numba.set_num_threads(min(compile_threads(), numba.config.NUMBA_NUM_THREADS))
    yield numba.get_num_threads()


@pytest.fixture
def coarse_dambreak():
    """The water dam break at dl = a/20 without frames."""
    return coarse_case("output.frame_interval=null")


@pytest.fixture
def water_run_args():
    """``run`` arguments for the coarse water dam break into a folder: f(out, *overrides)."""
    return _water_run_args


# --------------------------------------------------------------------------- hooks: the generic step, compiled once
def pytest_configure(config):
    """On the controller (not in a pytest-xdist worker), before the workers start: helpers.start_generic_compile."""
    if not hasattr(config, "workerinput"):
        start_generic_compile()


def pytest_collection_modifyitems(config, items):
    """The tests that need no step first (a stable sort, the same on every worker), so that they run while the step
    compiles: the unit tests, then those marked ``no_step``, the slow ones (a compile into a cache of its own, a
    wheel build) before the quick ones."""

    def rank(item) -> int:
        if is_unit_test(item):
            return 0
        if runs_without_the_step(item):
            return 1 if item.get_closest_marker("slow") is not None else 2
        return 3

    items.sort(key=rank)


def pytest_runtest_setup(item):
    """A test outside tests/unit that is not marked ``no_step`` may run the step: it waits for the background
    compile (helpers)."""
    if not runs_without_the_step(item):
        wait_for_generic_compile()
