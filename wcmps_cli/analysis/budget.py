"""The common part of a run's budgets (:mod:`~wcmps_cli.analysis.energy`, :mod:`~wcmps_cli.analysis.momentum`).

Each budget keeps a table of rows sampled at every ``output.sample_interval``.  The table survives a restart through
the checkpoint's probe state under the budget's ``PREFIX``; rows stored before a column was added read 0 there.  At
the end of a run it is written to the run folder as ``NAME.csv`` and ``NAME.png``.  A subclass sets ``NAME``,
``PREFIX``, ``UNITS`` and ``COLUMNS``, samples its rows, and draws its figure (:meth:`plot`); what it keeps of the
initial state it adds through :meth:`initial_state` and :meth:`load_initial_state`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np


def material_mass(sim) -> np.ndarray:
    """m_i = rho0[phase_i] dl^2 of the material particles of ``sim``, per unit depth [kg/m]."""
    s = sim.state
    return sim.prm.eos.rho0[s.phase[: s.n_material]] * sim.prm.lattice.dl**2


class SampledBudget:
    """Rows of a budget, their checkpoint state and their files (module docstring)."""

    NAME = ""  # the files' stem
    PREFIX = ""  # names of its arrays in a checkpoint's probe state
    UNITS = ""  # the CSV header's unit note
    COLUMNS: tuple[str, ...] = ()  # of a sample row

    def __init__(self, sim):
        self.sim = sim
        self.rows: list[tuple[float, ...]] = []

    def series(self) -> np.ndarray:
        return np.asarray(self.rows, float).reshape(-1, len(self.COLUMNS))

    def plot(self, a: np.ndarray, path: Path) -> None:
        raise NotImplementedError

    def write(self, folder: Path) -> list[Path]:
        """NAME.csv and NAME.png in ``folder``; returns their paths ([] before any sample)."""
        a = self.series()
        if not len(a):
            return []
        csv = folder / f"{self.NAME}.csv"
        np.savetxt(csv, a, delimiter=",", header=",".join(self.COLUMNS) + f"  [{self.UNITS}]", comments="")
        png = folder / f"{self.NAME}.png"
        self.plot(a, png)
        return [csv, png]

    def initial_state(self) -> dict[str, np.ndarray]:
        return {}

    def load_initial_state(self, d: dict[str, np.ndarray]) -> None:
        pass

    def state_dict(self) -> dict[str, np.ndarray]:
        return {self.PREFIX + "rows": self.series(), **{self.PREFIX + k: a for k, a in self.initial_state().items()}}

    def load_state_dict(self, d: dict[str, np.ndarray]) -> None:
        if self.PREFIX + "rows" in d:
            width = len(self.COLUMNS)  # rows stored before a column was added have 0 for it
            self.rows = [(tuple(r) + (0.0,) * width)[:width] for r in np.asarray(d[self.PREFIX + "rows"]).tolist()]
            self.load_initial_state({k[len(self.PREFIX) :]: a for k, a in d.items() if k.startswith(self.PREFIX)})
