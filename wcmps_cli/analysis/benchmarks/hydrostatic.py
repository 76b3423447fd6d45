"""Hydrostatic tank: water at rest, whose pressure must settle to rho0 g (H - y).

Reference: the hydrostatic solution p(y) = rho0 g (H - y), H the top of the water block
(docs/validation.md section 2): the scene's own depth.  It holds for water at rest: one fluid in
horizontal layers that fill the tank from its floor (an obstacle inside is allowed); for another scene
the pressure metrics are left out (``metrics_skipped``).

Series (``hydrostatic_series.csv``): t [s], pressure_l2_rel (relative L2 error of the fluid
particles' pressure against the reference) and max_speed (largest spurious fluid speed [m/s]).
Metrics over the samples with t >= ``settle_time``: ``pressure_l2_rel`` (mean),
``pressure_l2_rel_final`` (last sample), ``max_speed`` and ``max_speed_over_sqrt_gH``.
"""

from __future__ import annotations

import math

import numpy as np

from ...config.analysis import HydrostaticAnalysis
from ...config.models import Case
from ...state import Kind, ParticleState
from ..applicability import blocks_of, layers_problems
from ..metrics import relative_l2, rest_metrics
from ..probe import Probe

PRESSURE = "pressure_l2_rel*"  # the metrics against the hydrostatic profile


class HydrostaticProbe(Probe):
    """Water at rest: pressure against rho0 g (H - y) and the spurious velocity."""

    cfg: HydrostaticAnalysis
    kind = "hydrostatic"
    columns = ("t", "pressure_l2_rel", "max_speed")

    def __init__(self, case: Case):
        super().__init__(case)
        self.surface = max(b.box[1][1] for b in case.geometry.blocks)
        self.rho0 = next(iter(case.materials.values())).density
        problems = layers_problems(case)
        used = {b.material for b in case.geometry.blocks} | {ps.material for ps in case.geometry.particles}
        if len(used) > 1 or len(blocks_of(case, "fluid")) < len(case.geometry.blocks):
            problems.insert(0, f"the scene holds more than one material or a sediment ({', '.join(sorted(used))})")
        if problems:
            self.skip(PRESSURE, "; ".join(problems) + " (the reference is one fluid at rest filling the tank)")

    def sample(self, t: float, s: ParticleState) -> None:
        m = s.kind == Kind.FLUID
        p_ref = self.rho0 * self.g * (self.surface - s.x[m, 1])
        speed = np.sqrt((s.v[m] ** 2).sum(axis=1)).max()
        self.rows.append((t, relative_l2(s.p[m], p_ref), float(speed)))

    def metrics(self) -> dict[str, float]:
        return rest_metrics(
            self.series(), self.cfg.settle_time, math.sqrt(self.g * self.surface), pressure=self.applies(PRESSURE)
        )


PROBE = HydrostaticProbe
