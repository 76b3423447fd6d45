"""The energy budget of a run: where the energy released by gravity went, term by term.

The compiled step accumulates the work of each sub-step on the material (:mod:`~wcmps_cli.integrator.energy`,
slots :class:`~wcmps_cli.codes.Energy`); their sum is the change of the kinetic energy to round-off.
:class:`EnergyBudget` samples these sums with the kinetic and potential energy at every
``output.sample_interval`` and reports, in ``summary.json`` under ``energy`` [J per metre of depth]:

- ``gravity_work`` and ``potential_released`` (the potential energy given up, sum_i m_i g . (x_i - x_i(0)); the two
  differ by the time discretisation);
- ``kinetic``, ``kinetic_initial``;
- the work of each term (negative: taken from the flow): ``viscous`` (rheology, elastic stress, wall friction and
  the artificial viscosity), of which ``artificial_viscosity`` (its corrected form; the Laplacian form's is not
  separable), ``pressure`` (the EOS pressure and the bulk artificial viscosity), of which ``bulk_viscosity``,
  ``collisions``, ``bed_hold`` (grains stopped by the bed-mobility term), ``bed_shear`` (the bed-shear wall
  function's share of ``viscous``: the work of tau_b on the water above the bed and on the surface grains, model E5),
  ``interphase_drag`` (the drag's share of ``viscous``, between the water and the grains in suspension, model E6);
- ``bed_load_lift``: the potential energy the bed load gives the grains whose columns it moves (model E7), which
  move without a velocity, so it is not a work of the kinetic energy's split;
- ``dissipated`` = gravity work - kinetic energy gained, ``closure`` = the budget's residual relative to it;
- ``shares``: each term's part of ``dissipated``, and ``numerical``: the part of the terms that are not physics
  (artificial viscosity, pressure work with the bulk viscosity, collisions; the Laplacian artificial viscosity is
  not separable from the viscous work: ``viscous_includes_artificial_viscosity`` says when it is there).

``energy.csv`` and ``energy.png`` in the run folder hold the time series.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..codes import ArtificialViscosity, Energy
from .budget import SampledBudget, material_mass

TERMS = {  # column -> Energy slot
    "gravity": Energy.GRAVITY,
    "viscous": Energy.VISCOUS,
    "artificial_viscosity": Energy.ARTIFICIAL,
    "pressure": Energy.PRESSURE,
    "bulk_viscosity": Energy.BULK,
    "collisions": Energy.COLLISION,
    "bed_hold": Energy.HOLD,
    "bed_shear": Energy.BED_SHEAR,
    "interphase_drag": Energy.DRAG,
}
# Not a work: the potential energy the bed load gives the grains of the columns it moves (model E7).  It is what
# potential_released falls short of the work of gravity by, beside the time discretisation.
LIFT = "bed_load_lift"
COLUMNS = ("t", "kinetic", "potential_released", *TERMS, LIFT)  # of a sample row (energy.csv)
TAKEN = tuple(k for k in TERMS if k != "gravity")  # the terms that take energy from the flow (or give it)


class EnergyBudget(SampledBudget):
    """Samples the energy budget of a simulation (module docstring)."""

    NAME = "energy"
    PREFIX = "energy."
    UNITS = "s; J/m"
    COLUMNS = COLUMNS

    def __init__(self, sim):
        super().__init__(sim)
        self.g = np.asarray(sim.case.gravity, dtype=float)
        self.x0 = self._material_by_id(sim)[1]  # initial positions by particle id, for the potential energy
        self.ke0 = self._kinetic(sim)

    @staticmethod
    def _material_by_id(sim) -> tuple[np.ndarray, np.ndarray]:
        s = sim.state
        n = s.n_material
        order = np.argsort(s.pid[:n])
        return order, s.x[:n][order]

    def _kinetic(self, sim) -> float:
        s = sim.state
        return float(0.5 * (material_mass(sim) * (s.v[: s.n_material] ** 2).sum(axis=1)).sum())

    def sample(self, sim) -> None:
        order, x = self._material_by_id(sim)
        m = material_mass(sim)[order]
        released = float((m * ((x - self.x0[: x.shape[0]]) @ self.g)).sum()) if x.shape == self.x0.shape else np.nan
        e = sim.wk.energy
        self.rows.append(
            (
                sim.clock.t,
                self._kinetic(sim),
                released,
                *(float(e[k]) for k in TERMS.values()),
                float(e[Energy.BED_LOAD]),
            )
        )

    def metrics(self) -> dict:
        """The budget at the last sample (module docstring); {} before any."""
        if not self.rows:
            return {}
        last = dict(zip(COLUMNS, self.rows[-1]))
        gained = last["kinetic"] - self.ke0
        work = sum(last[k] for k in ("gravity", "viscous", "pressure", "collisions", "bed_hold"))
        dissipated = last["gravity"] - gained
        scale = max(abs(last["gravity"]), abs(dissipated), 1e-300)
        taken = {k: -last[k] for k in TAKEN}
        shares = {k: v / dissipated for k, v in taken.items()} if dissipated > 0 else {}
        if shares:
            numerical = taken["artificial_viscosity"] + taken["pressure"] + taken["collisions"]
            shares["numerical"] = numerical / dissipated
        return {
            "gravity_work": last["gravity"],
            "potential_released": last["potential_released"],
            LIFT: last[LIFT],
            "kinetic": last["kinetic"],
            "kinetic_initial": self.ke0,
            **{k: last[k] for k in TAKEN},
            "dissipated": dissipated,
            "closure": (gained - work) / scale,
            "shares": shares,
            "viscous_includes_artificial_viscosity": self.sim.plan.artificial_viscosity
            in (ArtificialViscosity.LAPLACIAN, ArtificialViscosity.MIXED),
        }

    def plot(self, a: np.ndarray, path: Path) -> None:
        _plot(a, path, self.sim.case.name)

    def initial_state(self) -> dict[str, np.ndarray]:
        return {"x0": self.x0, "ke0": np.array([self.ke0])}

    def load_initial_state(self, d: dict[str, np.ndarray]) -> None:
        self.x0 = np.asarray(d["x0"])
        self.ke0 = float(d["ke0"][0])


def _plot(a: np.ndarray, path: Path, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    c = dict(zip(COLUMNS, a.T))
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.plot(c["t"], c["gravity"], "k-", label="work of gravity")
    ax.plot(c["t"], c["kinetic"] - c["kinetic"][0], "k--", label="kinetic energy gained")
    for k, style in zip(TAKEN, ("C0", "C5", "C1", "C2", "C3", "C4", "C6", "C7")):
        if np.any(c[k] != 0.0):
            ax.plot(c["t"], -c[k], style, label=f"taken by {k.replace('_', ' ')}")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("energy [J/m]")
    ax.set_title(f"{title}: energy budget")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
