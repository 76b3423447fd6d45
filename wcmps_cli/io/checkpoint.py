"""HDF5 checkpoints: everything an exact (bit-identical) restart needs, written atomically.

The layout is documented in ``docs/checkpoint_format.md``.  A checkpoint holds
the prognostic :class:`~wcmps_cli.state.ParticleState` arrays, the clock, the
validated case as YAML text, the neighbour-row capacity, the probe's sampled
rows and a SHA-256 checksum over all of these, verified on read.  Work arrays
(number density, accelerations, neighbour rows) are not stored: a restarted run
rebuilds them at its first step, and the writing run does the same rebuild
(:meth:`~wcmps_cli.simulation.Simulation.snapshot` marks a restart point), which is
what makes the continuation bit-identical.
"""

from __future__ import annotations

import hashlib
import json
import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import h5py
import numpy as np

from .. import __version__
from ..codes import N_ENERGY, N_MOMENTUM_VALUES
from ..config.loader import CaseError, case_from_text, case_to_yaml
from ..config.models import Case
from ..simulation import Clock, Snapshot
from ..state import ParticleState
from .atomic import atomic_path, fsync_dir

FORMAT = "wcmps-checkpoint"
FORMAT_VERSION = 2  # 2 added /particles/stress; version 1 files read with zero stress
READS = (1, 2)
NAME_PATTERN = re.compile(r"^checkpoint_(\d{9})\.h5$")

# Exact dtypes on disk; a restart must see the arrays the writer had.
DTYPES_V1 = {"x": np.float64, "v": np.float64, "p": np.float64, "kind": np.int8, "phase": np.int8, "pid": np.int64}
DTYPES = {**DTYPES_V1, "stress": np.float64}


def stored_dtypes(version: int) -> dict[str, type]:
    """The state arrays a checkpoint of format ``version`` holds, with their dtypes on disk."""
    return DTYPES if version >= 2 else DTYPES_V1


class CheckpointError(Exception):
    """A checkpoint that cannot be used. The message is meant for the user, verbatim."""


@dataclass
class Checkpoint:
    """The content of a checkpoint file (see ``docs/checkpoint_format.md``)."""

    case: Case
    state: ParticleState
    t: float  # simulated time [s]
    dt: float  # last step [s]
    step: int
    neighbour_capacity: int  # neighbour-row width of the writing run's workspace
    probe_state: dict[str, np.ndarray] = field(default_factory=dict)  # the probe's arrays ({} without analysis)
    initial_counts: dict[str, int] = field(default_factory=dict)
    events: list[str] = field(default_factory=list)
    dt_stats: tuple[float, ...] = (0.0, 0.0, 0.0)  # time-step statistics of the run so far (codes.DtStat)
    cg_stats: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0)  # implicit-solver statistics (codes.CgStat)
    energy: tuple[float, ...] = (0.0,) * N_ENERGY  # the energy budget of the run so far (codes.Energy)
    momentum: tuple[float, ...] = (0.0,) * N_MOMENTUM_VALUES  # its momentum budget (codes.Momentum, flat)
    bed_offset: tuple[float, ...] = ()  # the bed load's column offsets [m], flat (model E7)
    wcmps_version: str = __version__
    path: Path | None = None

    @classmethod
    def of(cls, snap: Snapshot, probe_state: dict[str, np.ndarray] | None = None) -> Checkpoint:
        """The checkpoint content of a simulation snapshot and its probe's arrays."""
        return cls(
            case=snap.case,
            state=snap.state,
            t=snap.clock.t,
            dt=snap.clock.dt,
            step=snap.clock.step,
            neighbour_capacity=snap.neighbour_capacity,
            probe_state=dict(probe_state or {}),
            initial_counts=dict(snap.initial_counts),
            events=list(snap.events),
            dt_stats=tuple(snap.dt_stats),
            cg_stats=tuple(snap.cg_stats),
            energy=tuple(snap.energy),
            momentum=tuple(snap.momentum),
            bed_offset=tuple(snap.bed_offset),
        )

    def snapshot(self) -> Snapshot:
        """The simulation snapshot stored in this checkpoint."""
        return Snapshot(
            case=self.case,
            state=self.state,
            clock=Clock(self.t, self.dt, self.step),
            neighbour_capacity=self.neighbour_capacity,
            initial_counts=dict(self.initial_counts),
            events=tuple(self.events),
            dt_stats=tuple(self.dt_stats),
            cg_stats=tuple(self.cg_stats),
            energy=tuple(self.energy),
            momentum=tuple(self.momentum),
            bed_offset=tuple(self.bed_offset),
        )


def checkpoint_name(step: int) -> str:
    """File name of the checkpoint taken after ``step`` steps."""
    return f"checkpoint_{step:09d}.h5"


def checksum(ck: Checkpoint, case_text: str, version: int = FORMAT_VERSION) -> str:
    """SHA-256 (hex) over the clock, case text, state arrays and probe arrays (by name), in a fixed order.

    ``version``: the format version whose state arrays are covered (version 1 had no stress).
    """
    h = hashlib.sha256()
    h.update(np.array([ck.t, ck.dt], np.float64).tobytes())
    h.update(np.array([ck.step, ck.neighbour_capacity], np.int64).tobytes())
    h.update(case_text.encode())
    for name, dtype in stored_dtypes(version).items():
        h.update(np.ascontiguousarray(getattr(ck.state, name), dtype=dtype).tobytes())
    for name in sorted(ck.probe_state):
        h.update(np.ascontiguousarray(ck.probe_state[name], np.float64).tobytes())
    return h.hexdigest()


# --------------------------------------------------------------------------- write
def write_checkpoint(path: Path, ck: Checkpoint) -> Path:
    """Write ``ck`` to ``path`` atomically (temporary file, fsync, rename, fsync folder)."""
    path = Path(path)
    case_text = case_to_yaml(ck.case)
    with atomic_path(path, durable=True) as tmp:
        with h5py.File(tmp, "w") as f:
            f.attrs.update(
                {
                    "format": FORMAT,
                    "format_version": FORMAT_VERSION,
                    "wcmps_version": ck.wcmps_version,
                    "numpy_version": np.__version__,
                    "h5py_version": h5py.__version__,
                    "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                    "sha256": checksum(ck, case_text),
                }
            )
            f.create_dataset("case", data=case_text, dtype=h5py.string_dtype())
            clock = f.create_group("clock")
            clock.attrs.update({"t": ck.t, "dt": ck.dt, "step": ck.step})
            f.create_group("workspace").attrs["neighbour_capacity"] = ck.neighbour_capacity
            parts = f.create_group("particles")
            for name, dtype in DTYPES.items():
                parts.create_dataset(name, data=np.asarray(getattr(ck.state, name), dtype=dtype))
            if ck.probe_state:
                probe = f.create_group("probe")
                for name, a in ck.probe_state.items():
                    probe.create_dataset(name, data=np.asarray(a, np.float64))
            run = f.create_group("run")
            run.attrs["initial_counts"] = json.dumps(ck.initial_counts)
            run.attrs["events"] = json.dumps(ck.events)
            run.attrs["dt_stats"] = json.dumps(list(ck.dt_stats))
            run.attrs["cg_stats"] = json.dumps(list(ck.cg_stats))
            run.attrs["energy"] = json.dumps(list(ck.energy))
            run.attrs["momentum"] = json.dumps(list(ck.momentum))
            if ck.bed_offset:
                run.attrs["bed_offset"] = json.dumps(list(ck.bed_offset))
            f.flush()
    return path


# --------------------------------------------------------------------------- read
def read_checkpoint(path: Path) -> Checkpoint:
    """Read and verify a checkpoint; raise :class:`CheckpointError` saying what is wrong."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint file")
    try:
        f = h5py.File(path, "r")
    except OSError:
        raise CheckpointError(
            f"{path}: not a readable HDF5 file ({path.stat().st_size:,d} bytes); it is truncated or corrupt. "
            f"Restart from an earlier checkpoint in {path.parent}."
        ) from None
    with f:
        version = _check_format(path, f)
        try:
            ck, stored = _read_content(path, f, version)
        except (KeyError, OSError, ValueError, TypeError) as exc:
            raise CheckpointError(
                f"{path}: incomplete or corrupt checkpoint ({exc}). "
                f"Restart from an earlier checkpoint in {path.parent}."
            ) from None
    case_text, digest = stored
    found = checksum(ck, case_text, version)
    if found != digest:
        raise CheckpointError(
            f"{path}: checksum mismatch, the stored data are corrupt (sha256 {digest[:12]}... expected, "
            f"{found[:12]}... found). Restart from an earlier checkpoint in {path.parent}."
        )
    return ck


def _check_format(path: Path, f: h5py.File) -> int:
    """The format version; refuse files that are not wcmps checkpoints of a version this reader knows."""
    if f.attrs.get("format") != FORMAT:
        raise CheckpointError(f"{path}: not a wcmps checkpoint (no format = '{FORMAT}' attribute)")
    version = int(f.attrs.get("format_version", -1))
    if version not in READS:
        raise CheckpointError(
            f"{path}: checkpoint format version {version} (written by wcmps {f.attrs.get('wcmps_version', '?')}); "
            f"this wcmps {__version__} reads format versions {', '.join(map(str, READS))}"
        )
    return version


def _read_content(path: Path, f: h5py.File, version: int) -> tuple[Checkpoint, tuple[str, str]]:
    """The checkpoint and (case text, stored checksum); h5py errors propagate."""
    case_text = f["case"][()].decode()
    try:
        case = case_from_text(case_text, f"{path}:/case")
    except CaseError as exc:
        raise CheckpointError(f"{path}: the stored case no longer validates with wcmps {__version__}:\n{exc}") from None
    parts = f["particles"]
    stored = stored_dtypes(version)  # a version-1 state gets zero stress
    state = ParticleState(**{name: np.ascontiguousarray(parts[name][()], dtype=dt) for name, dt in stored.items()})
    clock = f["clock"].attrs
    run = f["run"].attrs
    ck = Checkpoint(
        case=case,
        state=state,
        t=float(clock["t"]),
        dt=float(clock["dt"]),
        step=int(clock["step"]),
        neighbour_capacity=int(f["workspace"].attrs["neighbour_capacity"]),
        probe_state={name: f["probe"][name][()] for name in f["probe"]} if "probe" in f else {},
        initial_counts=json.loads(run["initial_counts"]),
        events=json.loads(run["events"]),
        dt_stats=tuple(json.loads(run["dt_stats"])) if "dt_stats" in run else (0.0, 0.0, 0.0),
        cg_stats=tuple(json.loads(run["cg_stats"])) if "cg_stats" in run else (0.0, 0.0, 0.0, 0.0),
        energy=_slots(json.loads(run["energy"]) if "energy" in run else [], N_ENERGY),
        momentum=_slots(json.loads(run["momentum"]) if "momentum" in run else [], N_MOMENTUM_VALUES),
        bed_offset=tuple(json.loads(run["bed_offset"])) if "bed_offset" in run else (),
        wcmps_version=str(f.attrs["wcmps_version"]),
        path=path,
    )
    return ck, (case_text, str(f.attrs["sha256"]))


def _slots(values: list[float], n: int) -> tuple[float, ...]:
    """A stored accumulator array as n slots: a checkpoint written before a slot was added has 0 in it."""
    return tuple(values[:n]) + (0.0,) * max(n - len(values), 0)


# --------------------------------------------------------------------------- folder of checkpoints
def list_checkpoints(folder: Path) -> list[Path]:
    """Checkpoint files in ``folder``, oldest (fewest steps) first."""
    folder = Path(folder)
    if not folder.is_dir():
        return []
    return sorted(p for p in folder.iterdir() if NAME_PATTERN.match(p.name))


def latest_checkpoint(folder: Path) -> Checkpoint:
    """The newest checkpoint in ``folder`` that reads and verifies; older ones are tried in turn."""
    errors = []
    for path in reversed(list_checkpoints(folder)):
        try:
            return read_checkpoint(path)
        except CheckpointError as exc:
            errors.append(str(exc))
    detail = "".join(f"\n  {e}" for e in errors)
    raise CheckpointError(f"{folder}: no usable checkpoint{detail}")


def checkpoint_at(path: Path) -> Checkpoint:
    """The checkpoint a user names: a checkpoint file, or a run folder (or its checkpoints/ folder), whose
    newest good checkpoint is taken (:func:`latest_checkpoint`)."""
    path = Path(path)
    if path.is_dir():
        return latest_checkpoint(path / "checkpoints" if (path / "checkpoints").is_dir() else path)
    return read_checkpoint(path)


def prune(folder: Path, keep: int) -> list[Path]:
    """Delete all but the newest ``keep`` checkpoints in ``folder``; returns the deleted paths."""
    old = list_checkpoints(folder)[:-keep]
    for p in old:
        p.unlink(missing_ok=True)
    if old:
        fsync_dir(Path(folder))
    return old


class Checkpointer:
    """Writes checkpoints into a folder and keeps the newest K.

    Parameters
    ----------
    folder : where ``checkpoint_<step>.h5`` files go (created if needed)
    keep : how many to keep
    log : called with one line per written checkpoint
    """

    def __init__(self, folder: Path, keep: int, log: Callable[[str], None] = lambda msg: None):
        self.folder = Path(folder)
        self.keep = keep
        self.log = log
        self.last_step: int | None = None
        self.folder.mkdir(parents=True, exist_ok=True)

    def write(self, ck: Checkpoint) -> Path:
        """Write ``ck`` as ``checkpoint_<step>.h5``, prune older ones, log it."""
        path = write_checkpoint(self.folder / checkpoint_name(ck.step), ck)
        self.last_step = ck.step
        prune(self.folder, self.keep)
        self.log(f"checkpoint t = {ck.t:.6g} s, step {ck.step:,d} -> {path}")
        return path
