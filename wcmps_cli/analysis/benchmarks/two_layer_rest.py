"""Two-layer rest: saturated sediment under still water; both layers must stay at rest.

Reference: the continuous two-layer hydrostatic pressure (model section 6; docs/validation.md section 2
applied layer by layer): p = rho_w g (H - y) above the bed top y_b and
p = rho_w g (H - y_b) + rho_b g (y_b - y) below it, with the scene's own H and y_b.  It holds for a
sediment layer under a water layer, each filling the tank's width, stacked from the floor; for another
scene the pressure metrics are left out (``metrics_skipped``).

Series (``two_layer_rest_series.csv``): t [s], pressure_l2_rel (all material particles),
pressure_l2_rel_interface (particles within re of the interface), max_speed, max_speed_sediment
[m/s] and bed_centroid_y [m].  The pressure compared is the total vertical stress p - s_yy (the
pressure itself unless the bed is an elastic solid below yield, model S1, whose deviatoric stress
carries part of the weight).  Metrics over t >= ``settle_time``: those of the hydrostatic tank
(``pressure_l2_rel``, ``pressure_l2_rel_final``, ``max_speed``, ``max_speed_over_sqrt_gH``),
``pressure_l2_rel_interface``, ``max_speed_sediment`` and ``bed_centroid_drop_over_dl`` (the
bed's settling from t = 0 in particle spacings); for an elastic bed also ``bed_yielded_fraction``, the share
of its particles whose stress is on the yield surface (|s| >= tau_y, model S1b) at the last sample: a bed at
rest should hold well inside it; and ``pressure_l2_rel_water``, the water's pressure alone at the last sample (a
bed held rigid by the erosion model, E4, keeps the EOS pressure of its initial lattice, not the hydrostatic one).
"""

from __future__ import annotations

import math

import numpy as np

from ...config.analysis import TwoLayerRestAnalysis
from ...config.models import Case
from ...state import N_MATERIAL_KINDS, Kind, ParticleState
from ..applicability import blocks_of, layers_problems
from ..metrics import relative_l2, rest_metrics
from ..probe import Probe, phase_density


def yielded_fraction(s: ParticleState, tau_y: np.ndarray) -> float:
    """Share of the sediment particles whose elastic stress is on the yield surface, |s| >= tau_y (model S1b).

    The radial return leaves |s| = tau_y to rounding, hence the 0.999; a particle without strength (tau_y = 0,
    p' = 0) counts as at yield whatever its stress.
    """
    n = min(tau_y.size, s.n)
    sed = s.kind[:n] == Kind.SEDIMENT
    radius = s.stress_radius()[:n][sed]
    return float(np.mean(radius >= 0.999 * tau_y[:n][sed])) if sed.any() else float("nan")


PRESSURE = "pressure_l2_rel*"  # the metrics against the two-layer hydrostatic profile


class TwoLayerRestProbe(Probe):
    """Sediment under still water: pressure against the two-layer hydrostatic profile, spurious velocity."""

    cfg: TwoLayerRestAnalysis
    kind = "two_layer_rest"
    columns = ("t", "pressure_l2_rel", "pressure_l2_rel_interface", "max_speed", "max_speed_sediment", "bed_centroid_y")
    fields = ("tau_y",)

    def __init__(self, case: Case):
        super().__init__(case)
        self.surface = max(b.box[1][1] for b in case.geometry.blocks)
        beds, waters = blocks_of(case, "sediment"), blocks_of(case, "fluid")
        self.bed_top = max((b.box[1][1] for _, b in beds), default=self.y0)
        self.rho_w = phase_density(case, "fluid", default=math.nan)
        self.rho_b = phase_density(case, "sediment", default=math.nan)
        problems = layers_problems(case)
        used = {b.material for b in case.geometry.blocks} | {ps.material for ps in case.geometry.particles}
        if not beds or not waters or len(used) != 2:
            problems.insert(0, f"the scene's materials are not one sediment and one fluid ({', '.join(sorted(used))})")
        elif max(b.box[1][1] for _, b in beds) > min(b.box[0][1] for _, b in waters) + 0.5 * self.dl:
            problems.insert(0, "the sediment does not lie under the water")
        if problems:
            self.skip(
                PRESSURE, "; ".join(problems) + " (the reference is a sediment layer at rest under a water layer)"
            )
        self.elastic = any(getattr(m.rheology, "elasticity", None) is not None for m in case.materials.values())
        self.yielded = float("nan")  # bed_yielded_fraction at the last sample
        self.water_l2 = float("nan")  # pressure_l2_rel_water at the last sample

    def reference_pressure(self, y: np.ndarray) -> np.ndarray:
        """Continuous two-layer hydrostatic pressure at heights y [m] -> [Pa]."""
        above = self.rho_w * self.g * (self.surface - y)
        below = self.rho_w * self.g * (self.surface - self.bed_top) + self.rho_b * self.g * (self.bed_top - y)
        return np.where(y >= self.bed_top, above, below)

    def sample(self, t: float, s: ParticleState, fields: dict | None = None) -> None:
        m = s.kind < N_MATERIAL_KINDS
        sed = s.kind == Kind.SEDIMENT
        if self.elastic and fields is not None and fields["tau_y"].size:
            self.yielded = yielded_fraction(s, fields["tau_y"])
        speed = np.sqrt((s.v**2).sum(axis=1))
        band = m & (np.abs(s.x[:, 1] - self.bed_top) < self.case.numerics.re)  # kernels that cross the interface
        # the total vertical stress: the pressure, less the vertical deviatoric stress of an elastic bed (model S1)
        sigma_v = s.p - s.stress[:, 2]
        water = s.kind == Kind.FLUID
        self.water_l2 = relative_l2(sigma_v[water], self.reference_pressure(s.x[water, 1]))
        self.rows.append(
            (
                t,
                relative_l2(sigma_v[m], self.reference_pressure(s.x[m, 1])),
                relative_l2(sigma_v[band], self.reference_pressure(s.x[band, 1])),
                float(speed[m].max()),
                float(speed[sed].max()) if sed.any() else 0.0,
                float(s.x[sed, 1].mean()) if sed.any() else math.nan,
            )
        )

    def state_dict(self) -> dict:
        return {**super().state_dict(), "yielded": np.array(self.yielded), "water_l2": np.array(self.water_l2)}

    def load_state_dict(self, d: dict) -> None:
        super().load_state_dict(d)
        self.yielded = float(d["yielded"]) if "yielded" in d else float("nan")
        self.water_l2 = float(d["water_l2"]) if "water_l2" in d else float("nan")

    def metrics(self) -> dict[str, float]:
        d = self.series()
        pressure = self.applies(PRESSURE)
        out = rest_metrics(d, self.cfg.settle_time, math.sqrt(self.g * self.surface), pressure=pressure)
        if not out:
            return out
        late = d["t"] >= self.cfg.settle_time
        return {
            **out,
            **(
                {
                    "pressure_l2_rel_interface": float(d["pressure_l2_rel_interface"][late].mean()),
                    "pressure_l2_rel_water": self.water_l2,
                }
                if pressure
                else {}
            ),
            **({"bed_yielded_fraction": self.yielded} if self.elastic else {}),
            "max_speed_sediment": float(d["max_speed_sediment"][late].max()),
            # settling of the bed: drop of the sediment centroid from t = 0, in particle spacings
            "bed_centroid_drop_over_dl": float(
                (d["bed_centroid_y"][0] - d["bed_centroid_y"][-1]) / self.case.numerics.dl
            ),
        }


PROBE = TwoLayerRestProbe
