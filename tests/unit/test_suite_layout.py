"""The test suite's own layout: tiers as folders with their marker, a docstring atop every test file, no test
module importing another (shared code lives in tests/helpers.py), fixtures only in conftest.py, markers
registered, and the default run leaving out the validation tier."""

from __future__ import annotations

import ast
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

from ..helpers import ROOT

pytestmark = pytest.mark.unit

TESTS = ROOT / "tests"
TIERS = ("unit", "integration", "regression", "validation")
TEST_FILES = sorted(TESTS.rglob("test_*.py"))
PY_FILES = sorted(TESTS.rglob("*.py"))


def _tree(path: Path) -> ast.Module:
    return ast.parse(path.read_text(), str(path))


def _marks(path: Path) -> set[str]:
    """Marker names in the module-level ``pytestmark`` assignment."""
    for node in _tree(path).body:
        if isinstance(node, ast.Assign) and any(isinstance(t, ast.Name) and t.id == "pytestmark" for t in node.targets):
            return {
                n.attr
                for n in ast.walk(node.value)
                if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Attribute) and n.value.attr == "mark"
            }
    return set()


def test_every_test_file_is_in_a_tier():
    assert TEST_FILES
    stray = [str(p.relative_to(TESTS)) for p in TEST_FILES if p.relative_to(TESTS).parts[0] not in TIERS]
    assert not stray, f"test files outside tests/{{{','.join(TIERS)}}}/: {stray}"
    for tier in TIERS:
        assert (TESTS / tier / "__init__.py").is_file(), tier


@pytest.mark.parametrize("path", TEST_FILES, ids=lambda p: str(p.relative_to(TESTS)))
def test_file_has_a_docstring_and_its_tier_marker(path):
    assert ast.get_docstring(_tree(path)), f"{path}: no module docstring"
    tier = path.relative_to(TESTS).parts[0]
    marks = _marks(path)
    assert tier in marks, f"{path}: pytestmark must carry pytest.mark.{tier} (has {sorted(marks)})"
    assert not (set(TIERS) - {tier}) & marks, f"{path}: marked with another tier: {sorted(marks)}"


@pytest.mark.parametrize("path", PY_FILES, ids=lambda p: str(p.relative_to(TESTS)))
def test_no_test_module_imports_another(path):
    """Only tests/helpers.py (and the package) may be imported; never a test module or conftest."""
    bad = []
    for node in ast.walk(_tree(path)):
        names = []
        if isinstance(node, ast.ImportFrom):
            names = [node.module or ""] + [f"{node.module or ''}.{a.name}" for a in node.names]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        for name in names:
            leaf = [part for part in name.split(".") if part]
            if any(p.startswith("test_") or p == "conftest" for p in leaf) or (leaf[:1] == ["tests"]):
                bad.append(f"{path.relative_to(TESTS)}:{node.lineno}: imports {name}")
    assert not bad, "\n".join(bad)


def test_conftest_holds_fixtures_only():
    tree = _tree(TESTS / "conftest.py")
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            decorators = [ast.unparse(d) for d in node.decorator_list]
            hook = node.name.startswith("pytest_")  # a hook (pytest reads them only from here or a plugin)
            fixture = any(d.startswith("pytest.fixture") for d in decorators)
            assert hook or fixture, f"conftest.py: {node.name} is neither a fixture nor a hook"
            if hook:
                assert len(node.body) <= 3, f"conftest.py: {node.name} should call into helpers.py"
        elif isinstance(node, ast.ImportFrom) and node.level:
            assert node.module == "helpers", f"conftest.py imports .{node.module}"
        else:
            assert isinstance(node, (ast.Expr, ast.Import, ast.ImportFrom)), ast.unparse(node)


def test_markers_are_registered_and_validation_is_left_out_by_default():
    ini = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["pytest"]["ini_options"]
    names = {m.split(":")[0].strip() for m in ini["markers"]}
    assert names >= {*TIERS, "slow"}
    assert ini["addopts"] == "-m 'not validation'"
    assert ini.get("strict_markers") is True


@pytest.mark.parametrize(
    "args, selected, left_out",
    [
        ([], "tests/unit/test_suite_layout.py", "tests/validation/"),
        (["-m", "validation"], "tests/validation/", "tests/unit/"),
    ],
    ids=["default", "-m validation"],
)
def test_marker_selection(args, selected, left_out):
    """``pytest`` leaves the validation tier out; ``pytest -m validation`` (a later -m) selects exactly it."""
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "pytest",
            "--collect-only",
            "-q",
            "-p",
            "no:cacheprovider",
            *args,
            "tests/unit/test_suite_layout.py",
            "tests/validation",
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    ids = [line for line in r.stdout.splitlines() if "::" in line]
    assert any(i.startswith(selected) for i in ids), r.stdout
    assert not any(i.startswith(left_out) for i in ids), r.stdout
