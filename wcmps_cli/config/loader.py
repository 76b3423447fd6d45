"""Case and study files: YAML text -> validated model, with errors that name the field and line."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any, TypeVar

import numpy as np
import yaml
from pydantic import BaseModel, ValidationError

from .models import UNION_TAGS, Case

M = TypeVar("M", bound=BaseModel)


class CaseError(Exception):
    """A case file that cannot be used. The message is meant for the user, verbatim."""


def _line_map(text: str) -> dict[tuple, int]:
    """Map each YAML path (tuple of keys / indices) to its 1-based line number."""
    lines: dict[tuple, int] = {}

    def walk(node, path):
        lines[path] = node.start_mark.line + 1
        if isinstance(node, yaml.MappingNode):
            for k, v in node.value:
                key = k.value
                lines[path + (key,)] = k.start_mark.line + 1
                walk(v, path + (key,))
        elif isinstance(node, yaml.SequenceNode):
            for i, v in enumerate(node.value):
                walk(v, path + (i,))

    root = yaml.compose(text, Loader=yaml.SafeLoader)
    if root is not None:
        walk(root, ())
    return lines


def format_validation_error(err: ValidationError, source: str, lines: dict[tuple, int] | None = None) -> str:
    """One line per problem: ``source:line: field.path: message``."""
    out = []
    for e in err.errors():
        loc = tuple(p for p in e["loc"] if not (isinstance(p, str) and p in UNION_TAGS))
        path = ".".join(str(p) for p in loc) or "(top level)"
        msg = e["msg"]
        if e["type"] == "extra_forbidden":
            msg = "unknown key (check the spelling; see schemas/case.schema.json)"
        elif e["type"] == "missing":
            msg = "required field is missing"
        elif "input" in e and e["type"] not in ("value_error", "assertion_error") and not isinstance(e["input"], dict):
            msg = f"{msg} (got {e['input']!r})"
        msg = msg.removeprefix("Value error, ")
        line = None
        if lines:
            for n in range(len(loc), -1, -1):
                if loc[:n] in lines:
                    line = lines[loc[:n]]
                    break
        where = f"{source}:{line}" if line else source
        out.append(f"{where}: {path}: {msg}")
    return "\n".join(out)


def parse_override(item: str) -> tuple[list[str], Any]:
    """``numerics.dl=0.002`` -> (['numerics', 'dl'], 0.002); the value is read as YAML."""
    if "=" not in item:
        raise CaseError(f"--set {item!r}: expected key.path=value")
    key, raw = item.split("=", 1)
    keys = [k for k in key.strip().split(".") if k]
    if not keys:
        raise CaseError(f"--set {item!r}: empty key")
    try:
        value = yaml.safe_load(raw)
    except yaml.YAMLError as exc:
        raise CaseError(f"--set {item!r}: value is not valid YAML ({exc})") from None
    return keys, value


def apply_overrides(data: dict, overrides: list[str]) -> dict:
    """Set each ``key.path=value`` in the raw case dictionary (lists indexed by integers)."""
    for item in overrides:
        keys, value = parse_override(item)
        node = data
        for depth, k in enumerate(keys[:-1]):
            if isinstance(node, list):
                node = node[_index(k, keys, depth, len(node))]
            else:
                if not isinstance(node.get(k, {}), (dict, list)):
                    raise CaseError(f"--set {item!r}: {'.'.join(keys[: depth + 1])} is not a section")
                node = node.setdefault(k, {})
        last = keys[-1]
        if isinstance(node, list):
            node[_index(last, keys, len(keys) - 1, len(node))] = value
        else:
            node[last] = value
    return data


def _index(k: str, keys: list[str], depth: int, n: int) -> int:
    try:
        i = int(k)
    except ValueError:
        raise CaseError(f"--set {'.'.join(keys)}: {'.'.join(keys[:depth])} is a list; use an integer index") from None
    if not -n <= i < n:
        raise CaseError(f"--set {'.'.join(keys)}: index {i} out of range (list has {n} items)")
    return i


def model_from_text(
    text: str, model: type[M], source: str = "<file>", overrides: list[str] | None = None, prepare=None
) -> M:
    """Parse YAML text and validate it as ``model``; raise :class:`CaseError` with located messages."""
    try:
        data = yaml.safe_load(text)
        lines = _line_map(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"{source}:{mark.line + 1}:{mark.column + 1}" if mark else source
        problem = getattr(exc, "problem", None) or str(exc)
        raise CaseError(f"{where}: YAML syntax error: {problem}") from None
    if not isinstance(data, dict):
        raise CaseError(f"{source}: the file must be a YAML mapping (key: value), got {type(data).__name__}")
    if overrides:
        data = apply_overrides(data, overrides)
    if prepare is not None:
        data = prepare(data)
    try:
        return model.model_validate(data)
    except ValidationError as err:
        raise CaseError(format_validation_error(err, source, lines)) from None


def read_text(path: str | Path, what: str = "case file") -> str:
    """The UTF-8 text of ``path``, or a :class:`CaseError` naming it (and the line of a byte that is not UTF-8)."""
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise CaseError(f"{path}: cannot read {what} ({exc.strerror})") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = data[: exc.start].count(b"\n") + 1
        raise CaseError(
            f"{path}:{line}: not a text file: byte 0x{data[exc.start]:02x} at offset {exc.start} is not UTF-8 "
            f"(a {what} is YAML text)"
        ) from None


def case_from_text(
    text: str, source: str = "<case>", overrides: list[str] | None = None, base_dir: Path | None = None
) -> Case:
    """Parse and validate YAML case text; raise :class:`CaseError` with located messages.

    ``base_dir``: relative file names in the case (particle sets, gauge references) are resolved against it.
    """
    return model_from_text(text, Case, source, overrides, prepare=_resolve_files(base_dir) if base_dir else None)


def _resolve_files(base_dir: Path):
    """Make the file names of raw case data absolute, relative to ``base_dir``.

    The file fields of a case: ``geometry.particles[*].file`` and ``gauges[*].reference.file``.
    """

    def absolute(holder) -> None:
        if isinstance(holder, dict) and isinstance(holder.get("file"), str) and not Path(holder["file"]).is_absolute():
            holder["file"] = str((base_dir / holder["file"]).resolve())

    def prepare(data: dict) -> dict:
        geometry = data.get("geometry")
        for particle_set in (geometry.get("particles") if isinstance(geometry, dict) else None) or []:
            absolute(particle_set)
        for gauge in data.get("gauges") or []:
            absolute(gauge.get("reference") if isinstance(gauge, dict) else None)
        return data

    return prepare


def load_case(path: str | Path, overrides: list[str] | None = None) -> Case:
    """Read and validate a case file (relative file names in it are relative to its folder)."""
    return case_from_text(read_text(path), str(path), overrides, base_dir=Path(path).resolve().parent)


def case_to_yaml(case: Case) -> str:
    """The resolved case as YAML (round-trips through :func:`case_from_text`)."""
    return yaml.safe_dump(case.model_dump(mode="json"), sort_keys=False)


def read_csv_columns(path: str | Path, names: list[str]) -> dict[str, np.ndarray]:
    """The float columns ``names`` of a CSV file with a header row (``#`` comment lines and blank lines skipped).

    Raises OSError (unreadable), KeyError (a column missing) or ValueError (not a number) for the caller's message.
    """
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if line.strip() and not line.startswith("#")))
    return {n: np.array([float(r[n]) for r in rows]) for n in names}
