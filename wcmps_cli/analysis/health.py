"""Health of any run, whatever its benchmark: energy, compressibility, escapes.

:class:`HealthMonitor` samples the material at every ``output.sample_interval``
and reports, in ``summary.json`` under ``health``:

- ``max_density_deviation``: max over samples and material particles of n*/n0 - 1 [-]
  (the weak-compressibility error; c0 = 10 U aims at about 0.01);
- ``energy_growth``: the largest rise of the mechanical energy
  E = sum_i m_i (|u_i|^2/2 - g . x_i) after any earlier minimum,
  max_t (E(t) - min_{s <= t} E(s)) / max(E(0) - min_t E, M |g| dl), in units of the
  energy released (or of lifting the whole mass M by one spacing when little is
  released).  The flows solved here only dissipate, so a value above ~0.01 means the
  scheme injects energy;
- ``escaped``: material particles lost (removed, or more than dl outside the domain; the
  open top of a tank is not a bound);
- ``c0_over_max_speed``: the sound-speed margin c0/|u|max (10 is the design value).
"""

from __future__ import annotations

import numpy as np

from .budget import material_mass


class HealthMonitor:
    """Samples energy, density deviation and speed of the material of a simulation."""

    PREFIX = "health."  # names of its arrays in a checkpoint's probe state

    def __init__(self, sim):
        s = sim.state
        self.sim = sim
        self.case = sim.case
        self.n0 = sim.prm.lattice.n0
        self.dl = sim.prm.lattice.dl
        self.c0 = sim.prm.eos.c0
        self.g = np.asarray(sim.case.gravity, dtype=float)
        self.n_initial = s.n_material
        self.rows: list[tuple[float, float, float, float]] = []  # (t, energy [J/m], max n*/n0 - 1, max speed)

    def sample(self, sim) -> None:
        s = sim.state
        n = s.n_material
        v2 = (s.v[:n] ** 2).sum(axis=1)
        energy = float((material_mass(sim) * (0.5 * v2 - s.x[:n] @ self.g)).sum())
        dev = float(sim.wk.nd[:n].max() / self.n0 - 1.0) if sim.clock.step > 0 else -np.inf  # n* after a step
        self.rows.append((sim.clock.t, energy, dev, float(np.sqrt(v2.max())) if n else 0.0))

    def metrics(self) -> dict[str, float]:
        if not self.rows:
            return {}
        a = np.asarray(self.rows)
        e = a[:, 1]
        sim = self.sim
        mass = material_mass(sim).sum()
        scale = max(e[0] - e.min(), mass * np.linalg.norm(self.g) * self.dl)
        umax = a[:, 3].max()
        return {
            "max_density_deviation": float(a[:, 2].max()),
            "energy_growth": float((e - np.minimum.accumulate(e)).max() / scale) if scale > 0 else 0.0,
            "escaped": self.escaped(sim),
            "c0_over_max_speed": float(self.c0 / umax) if umax > 0 else float("inf"),
        }

    def escaped(self, sim) -> int:
        s = sim.state
        d = self.case.domain
        x = s.x[: s.n_material]
        out = (x[:, 0] < d.lo[0] - self.dl) | (x[:, 0] > d.hi[0] + self.dl) | (x[:, 1] < d.lo[1] - self.dl)
        if self.case.geometry.walls.top:
            out |= x[:, 1] > d.hi[1] + self.dl
        return int(out.sum()) + (self.n_initial - s.n_material)

    def state_dict(self) -> dict[str, np.ndarray]:
        return {
            self.PREFIX + "rows": np.asarray(self.rows, float).reshape(-1, 4),
            self.PREFIX + "n_initial": np.array([float(self.n_initial)]),
        }

    def load_state_dict(self, d: dict[str, np.ndarray]) -> None:
        if self.PREFIX + "rows" in d:
            self.rows = [tuple(r) for r in np.asarray(d[self.PREFIX + "rows"]).tolist()]
            self.n_initial = int(d[self.PREFIX + "n_initial"][0])
