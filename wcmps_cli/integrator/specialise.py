"""The step compiled for one plan: :func:`~wcmps_cli.integrator.stepper.advance` with the plan's choices decided
before numba sees the code.

:mod:`~wcmps_cli.integrator.stepper` reads the plan at run time (``if plan.erosion:``), so numba types and
compiles every term of every plan into one ``advance``: about 50 s on two cores, most of it for terms a given
case never runs.  :func:`step_function` instead writes a copy of the functions of ``stepper.py`` that take the
plan, with every branch on the plan's codes decided (:func:`specialise`), as a module in the compile cache, and
imports it: numba then compiles only the terms that the plan runs.  The copy is written once per plan and source
(its name is the hash of its text), so numba's on-disk cache of it stays valid, and a second run of the plan
loads it.

What is decided: the ``if`` tests and conditional expressions that read only plan fields (other than
:data:`RUNTIME_FIELDS`), the enum members of :mod:`~wcmps_cli.codes` and constants.  Everything else, the plan
values passed on to kernels included, stays as it was: those kernels compile with the same argument types as
before, and a step gives the same bits as the generic ``stepper.advance``.  ``plan.gate`` stays a run-time
branch, because the plan loses its gate in the middle of a run (the gate is removed once it has cleared the
material) and the gate's terms are small.

The generic ``stepper.advance`` stays: one compile (about 65 s on two cores) serves every plan.
:func:`step_function` takes it where it is cached and the plan's own step is not (``wcmps compile`` without a
case compiles it), and ``WCMPS_STEP`` (environment) can ask for either form.
"""

from __future__ import annotations

import ast
import enum
import hashlib
import importlib.util
import os
import sys
import tempfile
from pathlib import Path

from .. import codes
from ..config.models import Case
from . import stepper
from .plan import StepPlan, build_plan

RUNTIME_FIELDS = frozenset({"gate"})  # plan fields left as run-time branches (see the module docstring)
SPECIALISED_FIELDS = tuple(f for f in StepPlan._fields if f not in RUNTIME_FIELDS)
_UNKNOWN = object()  # an expression whose value is not known before the run
_loaded: dict[tuple, object] = {}  # plan key -> the compiled advance of this process


def plan_key(plan: StepPlan) -> tuple:
    """The plan's values that select a specialised step (the run-time fields left out)."""
    return tuple(int(getattr(plan, f)) for f in SPECIALISED_FIELDS)


def requested_form() -> str:
    """``WCMPS_STEP`` (environment): "auto" (the default), "specialised" or "generic" (see :func:`step_function`)."""
    form = os.environ.get("WCMPS_STEP", "").strip().lower() or "auto"
    if form not in ("auto", "specialised", "generic"):
        raise ValueError(f"WCMPS_STEP={form!r}: expected auto, specialised or generic")
    return form


def step_function(plan: StepPlan):
    """The compiled ``advance`` for ``plan`` (same arguments as :func:`~wcmps_cli.integrator.stepper.advance`).

    ``WCMPS_STEP=auto`` (default): the specialised step of the plan if it is cached, else the generic step if
    that is cached (one compile for every plan, e.g. by ``wcmps compile``), else the specialised step (compiled
    at its first call: a fraction of the generic's time).  "specialised" / "generic" pick one.  Both give the
    same bits (tests/validation/test_specialised_step.py), so a restart may use the other.
    """
    form = requested_form()
    if form == "generic":
        return stepper.advance
    key = (form, plan_key(plan))
    if key not in _loaded:
        special = _import(step_module_path(plan)).advance
        if form == "auto" and not _has_entries(special) and _has_entries(stepper.advance):
            special = stepper.advance
        _loaded[key] = special
    return _loaded[key]


def step_module_path(plan: StepPlan) -> Path:
    """The specialised module of ``plan`` in the compile cache (written if missing, never rewritten: numba's cache
    of it is keyed on the file's time stamp)."""
    text = specialised_source(plan)
    name = f"wcmps_step_{hashlib.sha1(text.encode()).hexdigest()[:16]}"
    for folder in (_cache_folder(), Path(tempfile.gettempdir()) / f"wcmps-steps-{os.getuid()}"):
        path = folder / f"{name}.py"
        try:
            if path.exists() and path.read_text() == text:
                return path
            folder.mkdir(parents=True, exist_ok=True)
            tmp = folder / f".{name}.{os.getpid()}.tmp"
            tmp.write_text(text)
            try:
                if path.exists():  # not the text its name promises (a torn write): replace it
                    os.replace(tmp, path)
                else:
                    os.link(tmp, path)  # exclusive: a concurrent writer's file is kept, with its time stamp
            except FileExistsError:
                pass
            finally:
                tmp.unlink(missing_ok=True)
            return path
        except OSError:
            continue
    raise OSError(f"cannot write the specialised step module {name}.py (compile cache not writable)")


def _cache_root() -> Path:
    """numba's cache folder (wcmps_cli/__init__.py sets NUMBA_CACHE_DIR, keyed on the kernel sources)."""
    return Path(os.environ.get("NUMBA_CACHE_DIR") or tempfile.gettempdir())


def _cache_folder() -> Path:
    return _cache_root() / "steps"


def _import(path: Path):
    name = path.stem
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


# --------------------------------------------------------------------------- is it compiled already?
def is_cached(plan: StepPlan) -> bool | None:
    """True when numba's on-disk cache holds the compiled step of ``plan`` for this machine and these sources
    (loading it takes a fraction of a second), False when the first call compiles it, None when it cannot tell.

    It reads numba's index of the step's cache (the keys numba itself looks up: CPU, numba version, the
    function's bytecode and source time stamp); every case shares one argument signature per plan, so the entry
    found is the one the run loads.
    """
    return _has_entries(step_function(plan))


def compile_counts(plan: StepPlan) -> tuple[int, int] | None:
    """(compiles, loads from the on-disk cache) of the step of ``plan`` in this process so far; None when the step
    is a Python function (NUMBA_DISABLE_JIT)."""
    stats = getattr(step_function(plan), "stats", None)
    return None if stats is None else (sum(stats.cache_misses.values()), sum(stats.cache_hits.values()))


def case_cache_state(case: Case) -> tuple[bool | None, float]:
    """(:func:`is_cached`, :func:`compile_estimate`) for the step of ``case``, in well under a second: on a cache
    without any compiled step (a fresh machine, or after an update) it derives no parameters (which would compile
    a kernel), and otherwise only from kernels already cached."""
    if not anything_cached():
        num = case.numerics.model_copy(update={"viscous_integration": "explicit"})  # auto needs the params
        return False, compile_estimate(build_plan(case.model_copy(update={"numerics": num})))
    plan = build_plan(case)
    return is_cached(plan), compile_estimate(plan)


def anything_cached() -> bool:
    """Whether the cache holds any compiled step (a fresh machine or update has none): cheap, reads no index."""
    root = _cache_root()
    return any(root.glob("steps_*/*.nbi")) or any(root.glob("integrator_*/stepper.advance-*.nbi"))


def _has_entries(dispatcher) -> bool | None:
    """Whether numba's cache index of ``dispatcher`` has an entry for this CPU and bytecode (None: unreadable)."""
    try:
        cache = dispatcher._cache
        _, magic, code = cache._index_key(None, dispatcher.targetctx.codegen())
        index = cache._cache_file._load_index()  # {} when missing, stale (source stamp) or of another numba version
    except Exception:  # numba's cache internals differ (another numba version) or NUMBA_DISABLE_JIT
        return None
    return any(k[1:] == (magic, code) for k in index)


def compile_estimate(plan: StepPlan) -> float:
    """Seconds a cold compile of the step of ``plan`` takes on 2 cores (measured, docs/numerics.md), about."""
    if step_function(plan) is stepper.advance:
        return 65.0
    return (
        20.0
        + 10.0 * plan.rheology
        + 3.0 * plan.multiphase
        + 3.0 * plan.erosion
        + 8.0 * (plan.viscous == codes.ViscousTerm.IMPLICIT)
    )


# --------------------------------------------------------------------------- the source transformation
def specialised_source(plan: StepPlan) -> str:
    """The text of the specialised step module of ``plan`` (see the module docstring)."""
    src = Path(stepper.__file__).read_text()
    tree = ast.parse(src)
    values = {f: getattr(plan, f) for f in SPECIALISED_FIELDS}
    enums = {
        name: obj
        for name, obj in vars(codes).items()
        if isinstance(obj, type) and issubclass(obj, enum.Enum) and obj.__module__ == codes.__name__
    }
    folder = _Folder(values, enums)
    body: list[ast.stmt] = []
    shared: list[str] = []
    for node in tree.body:
        if isinstance(node, ast.ImportFrom) and node.level:
            body.append(_absolute(node))
        elif isinstance(node, ast.FunctionDef) and any(a.arg == "plan" for a in node.args.args):
            body.append(folder.visit(node))
        elif isinstance(node, ast.FunctionDef):
            shared.append(node.name)  # compiled once, in stepper, for every plan
        elif isinstance(node, ast.Import) or (isinstance(node, ast.ImportFrom) and node.module != "__future__"):
            body.append(node)
    body.insert(0, ast.ImportFrom(module=stepper.__name__, names=[ast.alias(n) for n in shared], level=0))
    header = (
        f'"""Generated by {__name__} from {stepper.__name__} for the step plan\n'
        f"{plan._replace(gate=False)._asdict()!r}\n(gate: decided at run time).  Do not edit: it is rewritten.\n"
        '"""\n\n'
    )
    module = ast.Module(body=body, type_ignores=[])
    return header + "from __future__ import annotations\n\n" + ast.unparse(ast.fix_missing_locations(module)) + "\n"


def _absolute(node: ast.ImportFrom) -> ast.ImportFrom:
    """``from ..codes import X`` of stepper.py as an absolute import."""
    pkg = stepper.__name__.split(".")[:-1]
    base = pkg[: len(pkg) - (node.level - 1)]
    module = ".".join(base + ([node.module] if node.module else []))
    return ast.ImportFrom(module=module, names=node.names, level=0)


class _Folder(ast.NodeTransformer):
    """Decides the ``if`` statements and conditional expressions whose tests read only the plan (and constants)."""

    def __init__(self, values: dict, enums: dict):
        self.values, self.enums = values, enums

    # value of an expression, or _UNKNOWN
    def value(self, node: ast.expr):
        if isinstance(node, ast.Constant):
            return node.value
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
            if node.value.id == "plan":
                return self.values.get(node.attr, _UNKNOWN)
            if node.value.id in self.enums and node.attr in self.enums[node.value.id].__members__:
                return self.enums[node.value.id][node.attr].value
            return _UNKNOWN
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.Not):
            v = self.value(node.operand)
            return _UNKNOWN if v is _UNKNOWN else not v
        if isinstance(node, ast.BoolOp):
            known = [self.value(v) for v in node.values]
            is_and = isinstance(node.op, ast.And)
            if any(v is not _UNKNOWN and bool(v) != is_and for v in known):
                return not is_and  # a False in an `and`, a True in an `or`, decides it
            return _UNKNOWN if any(v is _UNKNOWN for v in known) else is_and
        if isinstance(node, ast.Compare) and len(node.ops) == 1:
            a, b = self.value(node.left), self.value(node.comparators[0])
            if a is _UNKNOWN or b is _UNKNOWN:
                return _UNKNOWN
            op = type(node.ops[0])
            return {
                ast.Eq: lambda: a == b,
                ast.NotEq: lambda: a != b,
                ast.Lt: lambda: a < b,
                ast.LtE: lambda: a <= b,
                ast.Gt: lambda: a > b,
                ast.GtE: lambda: a >= b,
            }.get(op, lambda: _UNKNOWN)()
        return _UNKNOWN

    def simplify(self, node: ast.expr) -> ast.expr:
        """``node`` with the known operands of its and/or dropped (the unknown ones kept, in order)."""
        if isinstance(node, ast.BoolOp):
            is_and = isinstance(node.op, ast.And)
            rest = [self.simplify(v) for v in node.values if self.value(v) is _UNKNOWN]
            if len(rest) == len(node.values):
                return node
            return rest[0] if len(rest) == 1 else ast.BoolOp(op=node.op, values=rest) if rest else ast.Constant(is_and)
        return node

    def visit_FunctionDef(self, node: ast.FunctionDef) -> ast.FunctionDef:
        node.body = self.block(node.body)
        return node

    def block(self, stmts: list[ast.stmt]) -> list[ast.stmt]:
        out: list[ast.stmt] = []
        for s in stmts:
            if isinstance(s, ast.If):
                v = self.value(s.test)
                if v is _UNKNOWN:
                    s.test = self.visit(self.simplify(s.test))
                    s.body = self.block(s.body) or [ast.Pass()]
                    s.orelse = self.block(s.orelse)
                    out.append(s)
                else:
                    out += self.block(s.body if v else s.orelse)
            else:
                s = self.visit(s)
                for name in ("body", "orelse", "finalbody"):
                    if isinstance(getattr(s, name, None), list) and not isinstance(s, ast.FunctionDef):
                        setattr(s, name, self.block(getattr(s, name)) or ([ast.Pass()] if name == "body" else []))
                out.append(s)
            if isinstance(out[-1] if out else None, ast.Return):
                break  # the rest of the block is unreachable
        return out

    def visit_IfExp(self, node: ast.IfExp) -> ast.expr:
        v = self.value(node.test)
        if v is _UNKNOWN:
            return self.generic_visit(node)
        return self.visit(node.body if v else node.orelse)
