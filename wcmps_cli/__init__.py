"""wcmps: weakly-compressible MPS for fast granular flows and sediment transport."""

import hashlib
import os
import sys
from pathlib import Path

__version__ = "0.1.0"


# Packages that hold numba kernels (and the constants they freeze at compile time).
_COMPILED_DIRS = ("operators", "neighbours", "physics", "integrator")


def _kernel_sources() -> list[Path]:
    """The sources the compiled kernels are built from: the modules of the compiled packages that import numba,
    and state.py and codes.py, whose constants they freeze."""
    root = Path(__file__).parent
    modules = sorted(f for d in _COMPILED_DIRS for f in (root / d).rglob("*.py"))
    return [root / "state.py", root / "codes.py"] + [f for f in modules if _imports_numba(f.read_text())]


def _imports_numba(source: str) -> bool:
    return "from numba" in source or "import numba" in source


def _numba_cache_dir() -> str:
    """A compile cache keyed by a hash of the kernel sources (:func:`_kernel_sources`).

    Numba's own cache is invalidated per file: a kernel whose *callee* in another
    module changed would be loaded stale.  Keying the whole cache on the kernel
    sources makes every edit of them (and every upgrade) recompile exactly once,
    and an edit of a module without kernels (the step plan, say) none.
    """
    h = hashlib.sha1(__version__.encode())
    for f in _kernel_sources():
        h.update(f.read_bytes())
    base = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
    return str(base / "wcmps" / f"numba-{h.hexdigest()[:16]}")


os.environ.setdefault("NUMBA_CACHE_DIR", _numba_cache_dir())
if "numba" in sys.modules:  # imported before us: its config has already read the environment
    sys.modules["numba"].config.CACHE_DIR = os.environ["NUMBA_CACHE_DIR"]
