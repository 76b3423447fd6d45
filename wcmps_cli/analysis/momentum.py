"""The momentum budget of a run: what gave the fluid and the sediment their momentum, and what took it.

The compiled step accumulates the impulse of each sub-step on the fluid and on the sediment particles apart
(:mod:`~wcmps_cli.integrator.energy`, slots :class:`~wcmps_cli.codes.Momentum`); summed over the terms that are not
shares, a kind's impulses are the change of its momentum to round-off.  :class:`MomentumBudget` samples them with the
momentum at every ``output.sample_interval`` and reports, in ``summary.json`` under ``momentum``, for each material
kind the scene has (``fluid``, ``sediment``) [x, y in N s per metre of depth]:

- ``momentum``, ``momentum_initial`` [kg m/s per metre];
- the impulse of each term: ``gravity``, ``viscous`` (rheology, elastic stress, wall friction, artificial viscosity,
  bed shear, drag), of which ``bed_shear`` (E5) and ``interphase_drag`` (E6), ``pressure``, ``collisions``,
  ``bed_hold`` (E4: grains stopped, and the held grains kept still);
- ``closure``: (momentum gained - the sum of the impulses) / the largest impulse of either component, per
  component.

Pairs of one kind cancel in that kind's sums where the pair force is antisymmetric, so a fluid's ``viscous`` and
``collisions`` are what the sediment and the walls exert on it.  Its ``pressure`` also holds what the MPS gradient
does not conserve among its own pairs.  ``momentum.csv`` and ``momentum.png`` in the run folder hold the time
series.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..codes import N_MATERIAL_KINDS, Kind, Momentum
from .budget import SampledBudget, material_mass

TERMS = {  # name -> Momentum slot
    "gravity": Momentum.GRAVITY,
    "viscous": Momentum.VISCOUS,
    "bed_shear": Momentum.BED_SHEAR,
    "interphase_drag": Momentum.DRAG,
    "pressure": Momentum.PRESSURE,
    "collisions": Momentum.COLLISION,
    "bed_hold": Momentum.HOLD,
}
SHARES = ("bed_shear", "interphase_drag")  # parts of viscous
KINDS = tuple(Kind(k).label for k in range(N_MATERIAL_KINDS))  # fluid, sediment
QUANTITIES = ("momentum", *TERMS)
COLUMNS = ("t", *(f"{k}_{q}_{c}" for k in KINDS for q in QUANTITIES for c in "xy"))  # of a sample row


class MomentumBudget(SampledBudget):
    """Samples the momentum budget of a simulation (module docstring)."""

    NAME = "momentum"
    PREFIX = "momentum."
    UNITS = "s; kg m/s and N s per metre"
    COLUMNS = COLUMNS

    def __init__(self, sim):
        super().__init__(sim)
        self.present = [k for k in range(N_MATERIAL_KINDS) if np.any(sim.state.kind[: sim.state.n_material] == k)]
        self.p0 = self._momentum(sim)

    def _momentum(self, sim) -> np.ndarray:
        """(kind, component) momentum of the material now [kg m/s per metre]."""
        s = sim.state
        n = s.n_material
        mv = material_mass(sim)[:, None] * s.v[:n]
        return np.array([mv[s.kind[:n] == k].sum(axis=0) for k in range(N_MATERIAL_KINDS)])

    def sample(self, sim) -> None:
        p = self._momentum(sim)
        mom = sim.wk.momentum
        row = [sim.clock.t]
        for k in range(N_MATERIAL_KINDS):
            row += [p[k, 0], p[k, 1]]
            for slot in TERMS.values():
                row += [mom[slot, k, 0], mom[slot, k, 1]]
        self.rows.append(tuple(float(v) for v in row))

    def metrics(self) -> dict:
        """The budget at the last sample, for each kind the scene has (module docstring); {} before any."""
        if not self.rows:
            return {}
        last = dict(zip(COLUMNS, self.rows[-1]))
        out = {}
        for k in self.present:
            name = KINDS[k]
            vec = {q: np.array([last[f"{name}_{q}_x"], last[f"{name}_{q}_y"]]) for q in QUANTITIES}
            gained = vec["momentum"] - self.p0[k]
            summed = sum(vec[t] for t in TERMS if t not in SHARES)
            scale = max(max(float(np.abs(vec[t]).max()) for t in TERMS), 1e-300)  # x and y alike: at rest x is 0
            out[name] = {
                "momentum": vec["momentum"].tolist(),
                "momentum_initial": self.p0[k].tolist(),
                **{t: vec[t].tolist() for t in TERMS},
                "closure": ((gained - summed) / scale).tolist(),
            }
        return out

    def plot(self, a: np.ndarray, path: Path) -> None:
        _plot(a, path, self.sim.case.name, [KINDS[k] for k in self.present])

    def initial_state(self) -> dict[str, np.ndarray]:
        return {"p0": self.p0}

    def load_initial_state(self, d: dict[str, np.ndarray]) -> None:
        self.p0 = np.asarray(d["p0"])


def _plot(a: np.ndarray, path: Path, title: str, kinds: list[str]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    c = dict(zip(COLUMNS, a.T))
    fig, axes = plt.subplots(1, len(kinds), figsize=(6.5 * len(kinds), 4.2), squeeze=False)
    for ax, kind in zip(axes[0], kinds):
        ax.plot(c["t"], c[f"{kind}_momentum_x"] - c[f"{kind}_momentum_x"][0], "k-", lw=2, label="momentum gained")
        for t, style in zip(TERMS, ("C7", "C0", "C0:", "C0--", "C1", "C2", "C3")):
            if np.any(c[f"{kind}_{t}_x"] != 0.0):
                ax.plot(c["t"], c[f"{kind}_{t}_x"], style, label=t.replace("_", " "))
        ax.set_xlabel("t [s]")
        ax.set_ylabel("x impulse [N s/m]")
        ax.set_title(f"{kind}")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle(f"{title}: x-momentum budget")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
