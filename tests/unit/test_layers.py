"""Import rule of the package: every module of wcmps_cli (parsed with ast, imports inside functions included)
may import only modules of a lower layer, the package root (``__version__``) and its own unit; and the
top-level units import one another without cycles.

Layers, bottom to top (a unit is a top-level module or subpackage of wcmps_cli)::

    0  codes                       (data: resource package, imports nothing)
    1  config, state
    2  geometry, neighbours, operators
    3  physics
    4  params
    5  integrator
    6  workspace
    7  simulation
    8  io, analysis
    9  runner, studies
    10 cli, __main__

Units of one rank may import each other only where SAME_RANK_ALLOWED lists the pair; it lists only
__main__ -> cli (``python -m wcmps_cli`` is nothing but ``cli.main()``).  In particular io and analysis
import neither the other.  An edge that breaks the rule on the current tree is
not allowed here: it is reported to the lead and recorded in REPORTED, whose tests are strict xfails (they
fail once the edge is gone, so the record is removed with it).
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import pytest

import wcmps_cli

pytestmark = pytest.mark.unit

PACKAGE = Path(wcmps_cli.__file__).resolve().parent
ROOT_NAME = "wcmps_cli"

LAYERS = [
    {"codes", "data"},
    {"config", "state"},
    {"geometry", "neighbours", "operators"},
    {"physics"},
    {"params"},
    {"integrator"},
    {"workspace"},
    {"simulation"},
    {"io", "analysis"},
    {"runner"},
    {"studies"},
    {"cli", "__main__"},
]
RANK = {unit: k for k, units in enumerate(LAYERS) for unit in units}
SAME_RANK_ALLOWED = {("__main__", "cli")}  # (importer, imported) pairs of one rank that may import
PACKAGE_ROOT = "__init__"  # wcmps_cli/__init__.py (__version__, the numba cache set-up): anyone may import it

# Edges of the current tree that break the rule, reported to the lead (unit -> unit: why it is kept for now).
REPORTED: dict[tuple[str, str], str] = {}


@dataclass(frozen=True)
class Import:
    module: str  # importing module, dotted (wcmps_cli.io.checkpoint)
    target: str  # imported wcmps_cli module, dotted
    path: Path
    line: int

    def __str__(self) -> str:
        return f"{self.path.relative_to(PACKAGE.parent)}:{self.line} imports {self.target}"


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


MODULES = modules()


def unit_of(module: str) -> str:
    """Top-level unit of a dotted wcmps_cli module: 'io' for wcmps_cli.io.checkpoint, '__init__' for the root."""
    parts = module.split(".")
    assert parts[0] == ROOT_NAME, module
    return parts[1] if len(parts) > 1 else PACKAGE_ROOT


def resolve(base: str, name: str | None) -> str:
    """The module ``from base import name`` loads: base.name when that is a module of the tree, else base."""
    if name is not None and f"{base}.{name}" in MODULES:
        return f"{base}.{name}"
    return base


def imports_of(module: str, path: Path) -> list[Import]:
    """Every import of another wcmps_cli module in ``path``, relative or absolute, at any depth of the tree."""
    is_package = path.name == "__init__.py"
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        targets: list[str] = []
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names if a.name.split(".")[0] == ROOT_NAME]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                pkg = module.split(".") if is_package else module.split(".")[:-1]
                up = pkg[: len(pkg) - (node.level - 1)]
                assert up and up[0] == ROOT_NAME, f"{path}:{node.lineno}: relative import leaves the package"
                base = ".".join(up + ([node.module] if node.module else []))
            elif node.module and node.module.split(".")[0] == ROOT_NAME:
                base = node.module
            else:
                continue
            targets = [resolve(base, a.name) for a in node.names]
        out += [Import(module, t, path, node.lineno) for t in dict.fromkeys(targets)]  # one per module and line
    return out


EDGES = [imp for m, p in MODULES.items() for imp in imports_of(m, p)]


def unit_edges() -> dict[tuple[str, str], list[Import]]:
    """(importer unit, imported unit) -> the imports behind it (imports of the package root and within a unit left
    out)."""
    out: dict[tuple[str, str], list[Import]] = {}
    for imp in EDGES:
        a, b = unit_of(imp.module), unit_of(imp.target)
        if a != b and b != PACKAGE_ROOT:
            out.setdefault((a, b), []).append(imp)
    return out


UNIT_EDGES = unit_edges()


def rule_breaks(a: str, b: str) -> str | None:
    """Why the unit edge a -> b breaks the layer rule (None when it does not)."""
    if a == PACKAGE_ROOT:
        return f"the package root imports {b}: it may import no unit (anyone may import it)"
    if a not in RANK or b not in RANK:
        unknown = a if a not in RANK else b
        return f"unit {unknown!r} has no layer: add it to LAYERS"
    if RANK[b] > RANK[a]:
        return f"{a} (rank {RANK[a]}) imports {b} (rank {RANK[b]}), a layer above it"
    if RANK[b] == RANK[a] and (a, b) not in SAME_RANK_ALLOWED:
        return f"{a} (rank {RANK[a]}) imports {b} (rank {RANK[b]}), a unit of its own layer not listed as allowed"
    return None


def _edge_params():
    for a, b in sorted(UNIT_EDGES):
        marks = [pytest.mark.xfail(reason=REPORTED[a, b], strict=True)] if (a, b) in REPORTED else []
        yield pytest.param(a, b, id=f"{a}->{b}", marks=marks)


def test_the_parser_sees_the_package():
    """The walk finds the known imports of every kind (a rule that parses nothing passes vacuously)."""
    assert len(MODULES) > 40 and "wcmps_cli.integrator.stepper" in MODULES
    seen = {(imp.module, imp.target) for imp in EDGES}
    assert ("wcmps_cli.simulation", "wcmps_cli.params") in seen  # from . import params as params_mod
    assert ("wcmps_cli.io.checkpoint", "wcmps_cli") in seen  # from .. import __version__
    assert ("wcmps_cli.analysis.registry", "wcmps_cli.analysis.benchmarks") in seen  # from . import benchmarks
    assert ("wcmps_cli.cli", "wcmps_cli.runner") in seen  # inside a function
    assert ("wcmps_cli.integrator.stepper", "wcmps_cli.physics.rheology") in seen  # a parenthesised list
    assert ("wcmps_cli.__main__", "wcmps_cli.cli") in seen
    assert all(t in MODULES for _, t in seen), sorted(t for _, t in seen if t not in MODULES)


def test_every_unit_has_a_layer():
    units = {unit_of(m) for m in MODULES} - {PACKAGE_ROOT}
    assert units <= set(RANK), f"units without a layer: {sorted(units - set(RANK))}"


def test_io_and_analysis_import_neither_the_other():
    assert ("io", "analysis") not in SAME_RANK_ALLOWED and ("analysis", "io") not in SAME_RANK_ALLOWED
    bad = [str(i) for pair in (("io", "analysis"), ("analysis", "io")) for i in UNIT_EDGES.get(pair, [])]
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("a, b", list(_edge_params()))
def test_unit_imports_only_layers_below(a, b):
    why = rule_breaks(a, b)
    assert why is None, why + ":\n  " + "\n  ".join(str(i) for i in UNIT_EDGES[a, b])


def test_package_root_imports_no_unit():
    bad = [str(i) for i in EDGES if unit_of(i.module) == PACKAGE_ROOT and i.target != ROOT_NAME]
    assert not bad, "\n".join(bad)


def test_reported_edges_exist():
    """A REPORTED entry whose edge is gone from the tree must be removed (else it hides nothing, silently)."""
    assert set(REPORTED) <= set(UNIT_EDGES), sorted(set(REPORTED) - set(UNIT_EDGES))


def test_no_import_cycle_between_units():
    graph: dict[str, set[str]] = {}
    for a, b in UNIT_EDGES:
        graph.setdefault(a, set()).add(b)
    colour: dict[str, int] = {}  # 1: on the DFS path, 2: done
    path: list[str] = []
    cycles: list[list[str]] = []

    def visit(u: str) -> None:
        colour[u] = 1
        path.append(u)
        for w in sorted(graph.get(u, ())):
            if colour.get(w) == 1:
                cycles.append(path[path.index(w) :] + [w])
            elif w not in colour:
                visit(w)
        path.pop()
        colour[u] = 2

    for u in sorted(graph):
        if u not in colour:
            visit(u)
    msg = []
    for c in cycles:
        edges = [f"  {a} -> {b}: {UNIT_EDGES[a, b][0]}" for a, b in zip(c, c[1:])]
        msg.append(" -> ".join(c) + "\n" + "\n".join(edges))
    assert not cycles, "import cycles between units:\n" + "\n".join(msg)


def test_rule_catches_upward_same_rank_and_unknown_edges():
    """The rule itself: an upward edge, a same-rank edge and an unknown unit are each reported; downward is not."""
    assert rule_breaks("physics", "params") and "a layer above" in rule_breaks("physics", "params")
    assert rule_breaks("io", "analysis") and rule_breaks("analysis", "io")
    assert rule_breaks("geometry", "operators")
    assert rule_breaks("physics", "plugins") and "no layer" in rule_breaks("physics", "plugins")
    assert rule_breaks("runner", "simulation") is None and rule_breaks("cli", "codes") is None


def test_parser_resolves_a_synthetic_module(tmp_path):
    """Relative imports of every depth, absolute imports and imports inside functions of a made-up physics module."""
    src = tmp_path / "fake.py"
    src.write_text(
        "from .. import params\n"
        "from ..integrator.plan import build_plan\n"
        "from . import rheology\n"
        "import wcmps_cli.simulation\n"
        "import numpy\n"
        "def f():\n"
        "    from wcmps_cli.runner import Run\n"
        "    from .. import __version__\n"
    )
    found = sorted((i.target, i.line) for i in imports_of("wcmps_cli.physics.fake", src))
    assert found == sorted(
        [
            ("wcmps_cli.params", 1),
            ("wcmps_cli.integrator.plan", 2),
            ("wcmps_cli.physics.rheology", 3),
            ("wcmps_cli.simulation", 4),
            ("wcmps_cli.runner", 7),
            ("wcmps_cli", 8),
        ]
    )
    ups = [rule_breaks("physics", unit_of(t)) for t, _ in found if unit_of(t) not in ("physics", PACKAGE_ROOT)]
    assert all(ups) and len(ups) == 4  # params, integrator, simulation, runner: all above physics


# --------------------------------------------------------------------------- the numba cache key
def _kernel_modules() -> list[str]:
    """Modules that define numba kernels (they import numba)."""
    out = []
    for m, p in MODULES.items():
        tree = ast.parse(p.read_text())
        names = [a.name for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names]
        names += [n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module and not n.level]
        if any(name.split(".")[0] == "numba" for name in names):
            out.append(m)
    return out


def hashed_modules(monkeypatch) -> set[str]:
    """The wcmps_cli modules whose source the numba cache key hashes (observed: the bytes it hashes)."""
    read: list[Path] = []
    original = Path.read_bytes

    def spy(self):  # the key hashes what read_bytes returns; the numba-import filter reads with read_text
        read.append(Path(self).resolve())
        return original(self)

    monkeypatch.setattr(Path, "read_bytes", spy)
    wcmps_cli._numba_cache_dir()
    monkeypatch.undo()
    return {module_name(f) for f in read if f.is_relative_to(PACKAGE) and f.suffix == ".py"}


def test_numba_cache_key_covers_what_the_kernels_import(monkeypatch):
    """The compile cache is keyed on a hash of the sources the kernels are built from (wcmps_cli/__init__.py):
    numba's own cache sees only the file of the cached function, so every kernel module and every wcmps_cli
    module it imports (constants such as the codes' enum values and callees are frozen into the cache) must be
    among the hashed sources."""
    kernels = _kernel_modules()
    assert "wcmps_cli.integrator.stepper" in kernels and "wcmps_cli.physics.rheology" in kernels
    hashed = hashed_modules(monkeypatch)
    assert hashed, "the cache key read no source"
    assert set(kernels) <= hashed, sorted(set(kernels) - hashed)
    missing = sorted(
        {str(i) for i in EDGES if i.module in kernels and i.target != ROOT_NAME and i.target not in hashed}
    )
    assert not missing, "kernel modules import sources outside the numba cache key:\n" + "\n".join(missing)
    assert "wcmps_cli.integrator.plan" not in hashed  # no kernel there: editing it recompiles nothing
