"""Particle state in struct-of-arrays form (the kinds are :class:`~wcmps_cli.codes.Kind`).

Particles are stored sorted by kind: material (fluid, sediment) first, then
pressure-carrying boundaries (wall, gate), then ghosts.  Kernels therefore loop
over contiguous ranges ``[0, n_material)`` and ``[0, n_pressure)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .codes import N_MATERIAL_KINDS, N_PRESSURE_KINDS, Kind

__all__ = ["N_MATERIAL_KINDS", "N_PRESSURE_KINDS", "Kind", "ParticleState", "from_arrays"]


@dataclass(slots=True)
class ParticleState:
    """What a restart needs; everything else is recomputed at the start of a step.

    Attributes
    ----------
    x : (n, 2) float64, position [m]
    v : (n, 2) float64, velocity [m/s]
    p : (n,) float64, pressure [Pa] (kept: the dynamic effective pressure reads the last step's value)
    kind : (n,) int8, :class:`Kind`
    phase : (n,) int8, index into the material tables of :class:`~wcmps_cli.params.SimParams`
    pid : (n,) int64, persistent particle id (survives reordering and gate removal)
    stress : (n, 3) float64, elastic deviatoric stress (s_xx, s_xy, s_yy) [Pa] of materials with
        elastic sub-yield behaviour (model section 5) and of wall rows; zeros otherwise
    """

    x: np.ndarray
    v: np.ndarray
    p: np.ndarray
    kind: np.ndarray
    phase: np.ndarray
    pid: np.ndarray
    stress: np.ndarray | None = None

    FIELDS = ("x", "v", "p", "kind", "phase", "pid", "stress")

    def __post_init__(self):
        if self.stress is None:
            self.stress = np.zeros((self.x.shape[0], 3))

    @property
    def n(self) -> int:
        return self.x.shape[0]

    @property
    def n_material(self) -> int:
        return int(np.searchsorted(self.kind, N_MATERIAL_KINDS))

    @property
    def n_pressure(self) -> int:
        return int(np.searchsorted(self.kind, N_PRESSURE_KINDS))

    def counts(self) -> dict[str, int]:
        """Particles by kind label, e.g. {'fluid': 800, 'wall': 170, ...}; kinds absent are left out."""
        k, c = np.unique(self.kind, return_counts=True)
        return {Kind(int(a)).label: int(b) for a, b in zip(k, c)}

    def stress_radius(self) -> np.ndarray:
        """|s| = sqrt(((s_xx - s_yy)/2)^2 + s_xy^2), the radius of each particle's in-plane Mohr circle [Pa]
        (what the radial return of model S1b compares with tau_y)."""
        s = self.stress
        return np.hypot(0.5 * (s[:, 0] - s[:, 2]), s[:, 1])

    def select(self, mask: np.ndarray) -> ParticleState:
        """A new state holding the particles where ``mask`` is true (order kept)."""
        return ParticleState(*(np.ascontiguousarray(getattr(self, f)[mask]) for f in self.FIELDS))

    def take(self, order: np.ndarray) -> ParticleState:
        """A new state holding the particles in ``order`` (a permutation of 0..n-1 that keeps the kinds sorted)."""
        return ParticleState(*(np.ascontiguousarray(getattr(self, f)[order]) for f in self.FIELDS))

    def check_sorted(self) -> None:
        if np.any(np.diff(self.kind) < 0):
            raise ValueError("particles must be stored sorted by kind")


def from_arrays(x, kind, phase, v=None) -> ParticleState:
    """Build a state from unsorted arrays: sort by kind (stable) and number the particles."""
    order = np.argsort(kind, kind="stable")
    x = np.ascontiguousarray(np.asarray(x, dtype=np.float64)[order])
    n = x.shape[0]
    v = np.zeros((n, 2)) if v is None else np.ascontiguousarray(np.asarray(v, dtype=np.float64)[order])
    return ParticleState(
        x=x,
        v=v,
        p=np.zeros(n),
        kind=np.ascontiguousarray(np.asarray(kind, dtype=np.int8)[order]),
        phase=np.ascontiguousarray(np.asarray(phase, dtype=np.int8)[order]),
        pid=np.arange(n, dtype=np.int64),
    )
