"""The step specialised per plan (wcmps_cli.integrator.specialise): every branch on the plan is decided in the
source that numba compiles, so a case compiles only the terms it runs; the module is written once per plan."""

from __future__ import annotations

import ast
import os

import pytest

from wcmps_cli.codes import ViscousTerm
from wcmps_cli.config import load_case
from wcmps_cli.integrator import specialise, stepper
from wcmps_cli.integrator.plan import StepPlan, build_plan
from wcmps_cli.integrator.specialise import (
    SPECIALISED_FIELDS,
    plan_key,
    specialised_source,
    step_function,
    step_module_path,
)

from ..helpers import COLLAPSE, EROSIONAL, WATER, shipped_runs

pytestmark = pytest.mark.unit


def _plans() -> dict[str, StepPlan]:
    """One case per distinct plan among the shipped cases and study runs."""
    out: dict[tuple, tuple[str, StepPlan]] = {}
    for name, case in shipped_runs():
        try:
            plan = build_plan(case)
        except ValueError:
            continue
        out.setdefault(plan_key(plan), (name, plan))
    return dict(out.values())


PLANS = _plans()


def _functions(src: str) -> dict[str, ast.FunctionDef]:
    return {n.name: n for n in ast.parse(src).body if isinstance(n, ast.FunctionDef)}


def _plan_reads(node: ast.AST) -> set[str]:
    return {
        n.attr
        for n in ast.walk(node)
        if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name) and n.value.id == "plan"
    }


def _called(src: str) -> set[str]:
    """Names called by the specialised advance, through the terms it calls (the generated module's functions)."""
    funcs = _functions(src)
    seen, todo = set(), ["advance"]
    while todo:
        f = todo.pop()
        for n in ast.walk(funcs[f]):
            if isinstance(n, ast.Call) and isinstance(n.func, ast.Name) and n.func.id not in seen:
                seen.add(n.func.id)
                if n.func.id in funcs:
                    todo.append(n.func.id)
    return seen


def test_the_shipped_cases_have_several_plans():
    assert len(PLANS) >= 5, sorted(PLANS)


@pytest.mark.parametrize("name", sorted(PLANS))
def test_every_branch_on_the_plan_is_decided(name):
    """No if-test or conditional expression of the generated step reads a specialised plan field; the gate's
    tests stay (the gate is removed in the middle of a run); the module is valid Python."""
    src = specialised_source(PLANS[name])
    compile(src, "<generated>", "exec")
    tests = [n.test for n in ast.walk(ast.parse(src)) if isinstance(n, (ast.If, ast.IfExp, ast.While))]
    read = set().union(*(_plan_reads(t) for t in tests))
    assert not read & set(SPECIALISED_FIELDS), read
    assert "gate" in read


def test_the_water_step_calls_only_its_terms():
    """The water dam break runs no rheology, elasticity, multiphase, erosion or implicit term: the step numba
    compiles for it does not call them (the generic step calls them all)."""
    called = _called(specialised_source(build_plan(load_case(WATER))))
    assert {
        "viscous_acceleration_uniform",
        "density_and_pressure",
        "pressure_acceleration",
        "collision_velocity",
        "face_noslip_velocity",  # the default walls (no_slip_face)
    } <= called
    absent = {
        "strain_rate",
        "material_viscosity",
        "viscous_and_elastic_acceleration",
        "viscous_acceleration_variable",
        "density_and_pressure_multiphase",
        "pressure_acceleration_multiphase",
        "bed_shields_number",
        "implicit_viscous_acceleration",
        "shifting_displacement",
        "continuity_density",
    }
    assert not called & absent, called & absent
    generic = _called(ast.unparse(ast.parse(open(stepper.__file__).read())))
    assert absent <= generic  # the names are right: the generic step does call them


def test_the_erosional_step_keeps_its_terms():
    plan = build_plan(load_case(EROSIONAL))
    assert plan.erosion and plan.multiphase and plan.elastic
    called = _called(specialised_source(plan))
    for name in ("bed_mobility_term", "add_bed_shear", "density_and_pressure_multiphase", "subtract_water_above"):
        assert name in called, name
    assert "corrected_strain_rate_and_pressure" in called and "strain_rate" not in called  # the elastic form
    assert "viscous_acceleration_uniform" not in called and "implicit_viscous_acceleration" not in called


def test_implicit_plan_calls_the_implicit_step():
    case = load_case(COLLAPSE, ["numerics.viscous_integration=implicit", "numerics.stress_divergence=direct"])
    plan = build_plan(case)
    assert plan.viscous == ViscousTerm.IMPLICIT
    called = _called(specialised_source(plan))
    assert "implicit_viscous_acceleration" in called and "viscous_and_elastic_acceleration" not in called


def test_folding_rules():
    """and/or with known operands, not, conditional expressions, code after a decided return."""
    plan = build_plan(load_case(WATER))._replace(erosion=True, elastic=False)
    folder = specialise._Folder({f: getattr(plan, f) for f in SPECIALISED_FIELDS}, {"ViscousTerm": ViscousTerm})
    src = (
        "def f(plan, a, b):\n"
        "    if plan.erosion and a:\n"
        "        x = 1\n"
        "    if plan.elastic or b:\n"
        "        y = 2\n"
        "    if not plan.elastic:\n"
        "        z = 3\n"
        "    w = a if plan.viscous == ViscousTerm.UNIFORM else b\n"
        "    if plan.erosion:\n"
        "        return w\n"
        "    return 0\n"
    )
    out = ast.unparse(folder.visit(ast.parse(src).body[0]))
    expected = (
        "def f(plan, a, b):\n    if a:\n        x = 1\n    if b:\n        y = 2\n    z = 3\n    w = a\n    return w"
    )
    assert out == expected, out


def test_module_written_once_per_plan(monkeypatch):
    monkeypatch.setenv("WCMPS_STEP", "specialised")
    water = build_plan(load_case(WATER))
    path = step_module_path(water)
    stamp = os.stat(path).st_mtime_ns
    assert step_module_path(water) == path and os.stat(path).st_mtime_ns == stamp  # not rewritten
    assert step_module_path(water._replace(gate=not water.gate)) == path  # the gate is decided at run time
    assert step_module_path(water._replace(collisions=not water.collisions)) != path
    assert step_function(water) is step_function(water._replace(gate=True))
    assert step_function(water) is not stepper.advance and step_function(water).py_func.__module__ == path.stem


def test_auto_takes_the_cached_form(monkeypatch):
    """auto: the plan's own step when it is cached, else the generic one when that is cached, else the plan's."""
    water = build_plan(load_case(WATER))
    monkeypatch.setenv("WCMPS_STEP", "auto")
    for cached, expected in (({"generic"}, "generic"), ({"generic", "own"}, "own"), (set(), "own")):
        monkeypatch.setattr(specialise, "_loaded", {})
        monkeypatch.setattr(
            specialise, "_has_entries", lambda d: ("generic" if d is stepper.advance else "own") in cached
        )
        got = step_function(water)
        assert (got is stepper.advance) == (expected == "generic"), (cached, got)


def test_generic_step_on_request(monkeypatch):
    monkeypatch.setenv("WCMPS_STEP", "generic")
    assert step_function(build_plan(load_case(WATER))) is stepper.advance
