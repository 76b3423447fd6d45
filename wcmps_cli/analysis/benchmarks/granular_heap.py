"""Granular heap: material that should stand still must stand still; a heap too steep must relax to its angle.

No experiment is needed for the reference: a cohesionless Drucker-Prager / Mohr-Coulomb
material whose surface slopes below its friction angle phi carries its weight without
flowing (the infinite-slope limit: a layer on a slope theta is stable while
tan(theta) < tan(phi)), and a steeper heap flows until its slope is near phi (the angle of
repose of glass beads is close to their internal friction angle, e.g. 22-23 deg for the
Lajeunesse et al. 2005 beads).

Series (``granular_heap_series.csv``): t [s], the median and largest displacement of the
grains since ``settle_time`` [m] (0 before it; the grains are the sediment particles, or every material
particle where none is sediment, so that a heap under water is measured without its water), their largest
speed [m/s], and the surface
slope [deg].  Metrics: ``displacement_median_over_dl`` and ``displacement_max_over_dl`` at
the end (from ``settle_time``; the issue's bound for a heap at rest: 0.25 and 1),
the same from t = 0 (``..._from_start``, elastic settling included), ``slope_deg_initial`` and
``slope_deg_final`` (least-squares line through the surface heights h(x) on strips dl wide
where h is within ``slope_band`` of its maximum), ``slope_minus_friction_deg``, and
``max_speed_final_over_sqrt_gH``; and the stresses of the last sample against the overburden
(:meth:`GranularHeapProbe.stress_state`: ``vertical_stress_l2_rel``, ``p_eff_l2_rel``,
``p_eff_over_mean_stress``, ``lateral_stress_ratio``).

The friction angle is the scene's: the material's own (``analysis.friction_angle``, where given, is
checked against it and used for a material without one).  The slope is compared with it, and the
stresses with the overburden rho g (h - y), only for one material under vertical gravity; otherwise, or
for a material without a friction angle, those metrics are left out (``metrics_skipped``).
"""

from __future__ import annotations

import math

import numpy as np

from ...codes import Kind
from ...config.analysis import GranularHeapAnalysis
from ...config.models import Case
from ...params import material_height
from ...state import N_MATERIAL_KINDS, ParticleState
from ..applicability import RTOL, SceneValue, gravity_problem
from ..metrics import relative_l2, strip_tops
from ..probe import Probe


def surface_slope_deg(x: np.ndarray, dl: float, band: tuple[float, float]) -> float:
    """Slope angle [deg] of the free surface of the material at positions x (n, 2): 0 for a flat top.

    The surface height of each strip dl wide is its highest particle + dl/2; a line is fitted
    through the strips whose height is within ``band`` (fractions) of the largest.
    """
    if len(x) < 3:
        return float("nan")
    lo = x[:, 0].min()
    _, top = strip_tops(x, lo, dl)
    base = x[:, 1].min() - 0.5 * dl
    h = top + 0.5 * dl - base
    xc = lo + (np.arange(h.size) + 0.5) * dl
    keep = np.isfinite(h) & (h >= band[0] * h.max()) & (h <= band[1] * h.max())
    if keep.sum() < 3:
        return float("nan")
    return float(math.degrees(math.atan(abs(np.polyfit(xc[keep], h[keep], 1)[0]))))


def reference_angle(case: Case) -> float:
    """The material's angle [deg]: the friction angle of a Herschel-Bulkley material, atan(mu_s) for mu(I) (the first
    material that has one; NaN if none)."""
    return next((phi for m in case.materials.values() if (phi := m.friction_angle) is not None), float("nan"))


SLOPE, LITHOSTATIC = "slope_minus_friction_deg", "*_l2_rel"  # against phi; the stresses against the overburden


class GranularHeapProbe(Probe):
    """Granular heap: displacement since settling, largest speed and surface slope."""

    cfg: GranularHeapAnalysis
    kind = "granular_heap"
    columns = ("t", "displacement_median", "displacement_max", "max_speed", "slope_deg")
    fields = ("p_eff",)

    def __init__(self, case: Case):
        super().__init__(case)
        self.height = material_height(case)
        self.rho = next(iter(case.materials.values())).density  # the heap's material [kg/m^3]
        phi = self.scene_values(case)["friction_angle"].value
        self.phi = phi if phi is not None else float("nan")
        used = sorted({b.material for b in case.geometry.blocks} | {ps.material for ps in case.geometry.particles})
        problems = [f"the scene holds more than one material ({', '.join(used)})"] if len(used) > 1 else []
        if (g := gravity_problem(case)) is not None:
            problems.append(g)
        if problems:
            why = "; ".join(problems) + " (the references are for one granular material under vertical gravity)"
            self.skip(SLOPE, why)
            self.skip(LITHOSTATIC, why)
        if not math.isfinite(self.phi):
            self.skip(SLOPE, "the material has no friction angle and analysis.friction_angle is not given")
        self.x_start: np.ndarray | None = None  # positions at t = 0, by pid
        self.x_settle: np.ndarray | None = None  # positions at settle_time, by pid
        self.final_from_start = (float("nan"), float("nan"))
        self.stresses: dict[str, float] = {}

    @classmethod
    def scene_values(cls, case: Case) -> dict[str, SceneValue]:
        """The friction angle of the material (the first that has one)."""
        phi = reference_angle(case)
        scene = phi if math.isfinite(phi) else None
        return {
            "friction_angle": SceneValue(
                "friction_angle",
                scene,
                case.analysis.friction_angle,
                RTOL * (scene or 0.0),
                "the material's friction angle",
                unit="deg",
            )
        }

    @staticmethod
    def _grains(s: ParticleState) -> np.ndarray:
        """The heap's particles: the sediment ones (a heap under water: not the water), else every material one."""
        grains = s.kind == Kind.SEDIMENT
        return grains if grains.any() else s.kind < N_MATERIAL_KINDS

    def _material(self, s: ParticleState) -> np.ndarray:
        m = self._grains(s)
        order = np.argsort(s.pid[m])
        return s.x[m][order]

    def sample(self, t: float, s: ParticleState, fields: dict | None = None) -> None:
        if fields is not None:
            self.stresses = self.stress_state(s, fields["p_eff"])
        x = self._material(s)
        if self.x_start is None:
            self.x_start = x.copy()
        if self.x_settle is None and t >= self.cfg.settle_time * (1 - 1e-12):
            self.x_settle = x.copy()
        if self.x_settle is not None and len(self.x_settle) == len(x):
            d = np.hypot(*(x - self.x_settle).T)
            med, big = float(np.median(d)), float(d.max())
        else:
            med = big = 0.0
        d0 = np.hypot(*(x - self.x_start).T) if len(self.x_start) == len(x) else np.array([np.nan])
        self.final_from_start = (float(np.median(d0)), float(d0.max()))
        speed = float(np.sqrt((s.v[self._grains(s)] ** 2).sum(axis=1)).max())
        self.rows.append((t, med, big, speed, surface_slope_deg(x, self.dl, tuple(self.cfg.slope_band))))

    def stress_state(self, s: ParticleState, p_eff: np.ndarray) -> dict[str, float]:
        """Stresses of the material now against the overburden, away from walls and the surface.

        The lithostatic vertical stress is rho g (h(x) - y), h the surface of the particle's strip
        dl wide; compared are the total vertical stress p - s_yy (``vertical_stress_l2_rel``), the
        effective pressure of the yield stress p' (``p_eff_l2_rel`` against the lithostatic value,
        ``p_eff_over_mean_stress`` against the mean stress p), and the lateral stress ratio
        K = (p - s_xx)/(p - s_yy) (``lateral_stress_ratio``), over particles more than 3 dl from the
        side walls and 2 dl below the surface.
        """
        m = s.kind < N_MATERIAL_KINDS
        x, p, st = s.x[m], s.p[m], s.stress[m]
        if p_eff.size < m.sum() or x.shape[0] < 3:
            return {}
        pe = p_eff[: m.sum()]
        dl, lo, hi = self.dl, self.case.domain.lo, self.case.domain.hi
        strip, top = strip_tops(x, lo[0], dl)
        depth = top[strip] + 0.5 * dl - x[:, 1]
        inner = (depth > 2 * dl) & (x[:, 0] > lo[0] + 3 * dl) & (x[:, 0] < hi[0] - 3 * dl)
        if inner.sum() < 3:
            return {}
        lith = self.rho * self.g * depth[inner]
        sv = p[inner] - st[inner, 2]
        sh = p[inner] - st[inner, 0]

        against_overburden = (
            {"vertical_stress_l2_rel": relative_l2(sv, lith), "p_eff_l2_rel": relative_l2(pe[inner], lith)}
            if self.applies(LITHOSTATIC)
            else {}
        )
        return {
            **against_overburden,
            "p_eff_over_mean_stress": float(pe[inner].sum() / p[inner].sum()) if p[inner].sum() > 0 else float("nan"),
            "lateral_stress_ratio": float(sh.sum() / sv.sum()) if sv.sum() > 0 else float("nan"),
        }

    def metrics(self) -> dict[str, float]:
        d = self.series()
        if len(d["t"]) < 2:
            return {}
        g = self.case.g_abs
        return {
            **self.stresses,
            "displacement_median_over_dl": float(d["displacement_median"][-1] / self.dl),
            "displacement_max_over_dl": float(d["displacement_max"][-1] / self.dl),
            "displacement_median_from_start_over_dl": self.final_from_start[0] / self.dl,
            "displacement_max_from_start_over_dl": self.final_from_start[1] / self.dl,
            "slope_deg_initial": float(d["slope_deg"][0]),
            "slope_deg_final": float(d["slope_deg"][-1]),
            **({SLOPE: float(d["slope_deg"][-1] - self.phi)} if self.applies(SLOPE) else {}),
            "max_speed_final_over_sqrt_gH": float(d["max_speed"][-1] / math.sqrt(g * self.height)),
        }

    def write(self, run_dir):
        paths = super().write(run_dir)
        from ..plotting import pyplot, save_figure

        d = self.series()
        plt = pyplot()
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        ax1.semilogy(d["t"], np.maximum(d["displacement_median"], 1e-12) / self.dl, "k-", label="median")
        ax1.semilogy(d["t"], np.maximum(d["displacement_max"], 1e-12) / self.dl, "r-", label="max")
        ax1.axhline(0.25, color="k", ls=":", lw=0.8)
        ax1.axhline(1.0, color="r", ls=":", lw=0.8)
        ax1.set_xlabel("t [s]")
        ax1.set_ylabel(f"displacement since t = {self.cfg.settle_time:g} s [dl]")
        ax1.legend()
        ax2.plot(d["t"], d["slope_deg"], "k-", label="surface slope")
        ax2.axhline(self.phi, color="b", ls="--", label=f"friction angle {self.phi:g} deg")
        ax2.set_xlabel("t [s]")
        ax2.set_ylabel("slope [deg]")
        ax2.legend()
        fig.suptitle(f"{self.case.name}: dl = {self.dl:g} m")
        paths.append(save_figure(fig, run_dir / "granular_heap.png"))
        return paths

    def state_dict(self) -> dict:
        out = super().state_dict()
        for key, a in (("x0", self.x_start), ("x_settle", self.x_settle)):
            if a is not None:
                out[key] = a
        out["final_from_start"] = np.array(self.final_from_start)
        out.update({f"stress.{k}": np.array(v) for k, v in self.stresses.items()})
        return out

    def load_state_dict(self, d: dict) -> None:
        super().load_state_dict(d)
        self.x_start = np.asarray(d["x0"]) if "x0" in d else None
        self.x_settle = np.asarray(d["x_settle"]) if "x_settle" in d else None
        if "final_from_start" in d:
            self.final_from_start = tuple(np.asarray(d["final_from_start"]).tolist())
        self.stresses = {k[len("stress.") :]: float(v) for k, v in d.items() if k.startswith("stress.")}


PROBE = GranularHeapProbe
