"""The probe of each analysis kind, found among the modules of :mod:`wcmps_cli.analysis.benchmarks`.

Every module there names its probe class ``PROBE``; the class's ``kind`` is the ``kind``
literal of its config model in :mod:`wcmps_cli.config.analysis`.  Modules whose name starts
with an underscore are skipped (private helpers of the benchmarks).
"""

from __future__ import annotations

import importlib
import pkgutil
from types import MappingProxyType

from ..config.analysis import ANALYSIS_MODELS
from ..config.models import Case
from . import benchmarks
from .probe import Probe


def _discover() -> dict[str, type[Probe]]:
    found: dict[str, type[Probe]] = {}
    owner: dict[str, str] = {}
    for info in sorted(pkgutil.iter_modules(benchmarks.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"{benchmarks.__name__}.{info.name}")
        cls = getattr(module, "PROBE", None)
        if not (isinstance(cls, type) and issubclass(cls, Probe)):
            raise TypeError(f"{module.__name__} must define PROBE, its Probe subclass (found {cls!r})")
        kind = cls.kind
        if kind not in ANALYSIS_MODELS:
            raise ValueError(
                f"{module.__name__}: {cls.__name__}.kind = {kind!r} is not an analysis kind of "
                f"wcmps_cli.config.analysis ({', '.join(sorted(ANALYSIS_MODELS))})"
            )
        if kind in found:
            raise ValueError(
                f"analysis kind {kind!r} is claimed by two benchmark modules: "
                f"{owner[kind]} ({found[kind].__name__}) and {module.__name__} ({cls.__name__})"
            )
        found[kind], owner[kind] = cls, module.__name__
    return found


PROBES: MappingProxyType[str, type[Probe]] = MappingProxyType(_discover())
"""analysis kind -> probe class, read-only."""


def probe_class(kind: str) -> type[Probe]:
    """The probe class of the analysis ``kind``."""
    try:
        return PROBES[kind]
    except KeyError:
        raise KeyError(f"no benchmark probe for analysis kind {kind!r}; known: {', '.join(sorted(PROBES))}") from None


def make_probe(case: Case) -> Probe | None:
    """The probe of the case's ``analysis`` (None when the case has none)."""
    return probe_class(case.analysis.kind)(case) if case.analysis is not None else None


def analysis_conflicts(case: Case) -> list[str]:
    """Where the case's analysis section contradicts its geometry (empty without an analysis section)."""
    return probe_class(case.analysis.kind).analysis_conflicts(case) if case.analysis is not None else []
