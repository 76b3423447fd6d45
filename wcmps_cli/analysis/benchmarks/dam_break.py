"""Dam break on a dry bed: the collapse of a water column of width a and height H0 = n^2 a.

References (``wcmps_cli/data/reference``): the surge front Z = x_front/a against
T = t sqrt(2g/a) of Martin & Moyce (1952) Table 2 (n^2 = 2) and of the Koshizuka & Oka (1996)
experiment (n^2 = 2), the residual height eta = h/H0 at the back wall against tau = t sqrt(g/a) of
Martin & Moyce (1952) Table 6 (n^2 = 2), and Ritter's front a + 2 sqrt(g H0) t (docs/validation.md
section 1), an upper bound for a column of any n^2.

The column (a, H0) is the scene's: the case's one water block, standing on the floor against the back
wall (``analysis.column_width`` and ``column_height``, where given, are checked against it).  The
experiments' curves are compared only for a column with n^2 = 2 (within 1 %), in their dimensionless
variables (Froude scaling: any size); for another n^2 they are left out (``metrics_skipped``), and
Ritter's front, with the scene's own H0, is the reference.  A scene that is not a column collapse on a
dry floor (more material, an obstacle, the column away from the back wall, gravity not vertical) has no
reference at all.

Series (``dam_break_series.csv``): t [s], front_x (front from the back wall [m]) and
height_at_wall (water height in the first two spacings from the back wall [m]); figure
``dam_break_front.png``.  Metrics, per front reference (``_martin_moyce``, ``_koshizuka_oka``):
``front_rms`` (RMS of Z - Z_ref over the reference points before the front reaches the far wall,
over Z_ref,max - 1), ``front_max_abs``, the same RMS after the best release lag up to MAX_SHIFT
(``front_rms_shifted``, ``front_shift_s``) and ``front_points``; ``height_rms_martin_moyce``
(RMS of eta - eta_ref over tau <= 3) and ``height_points_martin_moyce``; against Ritter, before the
front nears the far wall: ``front_over_ritter`` ((x_front - a) over 2 sqrt(g H0) t at the last such
sample), ``front_speed_over_ritter`` (the slope of a straight-line fit of x_front(t) over the later
half of those samples, over 2 sqrt(g H0)) and ``front_minus_ritter_max_over_H0`` (largest lead of the
front over Ritter's, over H0: at most about dl/(2 H0), since the front is the outer edge of the
leading particle).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ...config.analysis import DamBreakAnalysis
from ...config.models import Case
from ...state import Kind, ParticleState
from .. import references
from ..applicability import RTOL, SceneValue, find_column, length_tolerance
from ..metrics import best_time_shift, interp_at, normalised_rms
from ..plotting import pyplot, save_figure
from ..probe import Probe

MM_FRONT = "martin_moyce_1952_surge_front_n2eq2_table2"
MM_HEIGHT = "martin_moyce_1952_residual_height_n2eq2_table6"
KO_FRONT = "koshizuka_oka_1996_surge_front_pysph"
N2_EXPERIMENTS = 2.0  # n^2 = H0/a of the columns of Martin & Moyce's Tables 2 and 6 and of Koshizuka & Oka
# the metric groups (glob patterns of their names) that a scene may leave without a reference
FRONT_MM, FRONT_KO, HEIGHT_MM = "front_*_martin_moyce", "front_*_koshizuka_oka", "height_*_martin_moyce"
RITTER = "front_*ritter*"


class DamBreakProbe(Probe):
    """Water column collapse: surge front and residual height against Martin & Moyce (1952)."""

    cfg: DamBreakAnalysis
    kind = "dam_break"
    columns = ("t", "front_x", "height_at_wall")
    MAX_SHIFT = 0.05  # [s] largest release lag searched

    def __init__(self, case: Case):
        super().__init__(case)
        self.x_end = case.domain.hi[0]
        scene = self.scene_values(case)
        self.a, self.h0 = scene["column_width"].value, scene["column_height"].value
        if self.a is None or self.h0 is None:
            raise ValueError(
                "dam_break analysis: the scene has no rectangular water block to take the column from; "
                "give analysis.column_width and analysis.column_height"
            )
        _, problems = find_column(case, "fluid")
        if problems:
            why = "; ".join(problems) + " (every reference is a water column collapsing on a dry floor)"
            for group in (FRONT_MM, FRONT_KO, HEIGHT_MM, RITTER):
                self.skip(group, why)
        n2 = self.h0 / self.a
        if abs(n2 - N2_EXPERIMENTS) > RTOL * N2_EXPERIMENTS:
            this = f"this column has n^2 = {n2:.3g} ({self.a:g} m wide, {self.h0:g} m high)"
            self.skip(FRONT_MM, f"Martin & Moyce (1952) Table 2 is the front of a column with n^2 = H0/a = 2; {this}")
            self.skip(FRONT_KO, f"the Koshizuka & Oka (1996) experiment is a column with n^2 = H0/a = 2; {this}")
            self.skip(HEIGHT_MM, f"Martin & Moyce (1952) Table 6 is the height of a column with n^2 = H0/a = 2; {this}")

    @classmethod
    def scene_values(cls, case: Case) -> dict[str, SceneValue]:
        """The column's width a and height H0: the first rectangular water block."""
        col, _ = find_column(case, "fluid")
        dl, cfg = case.numerics.dl, case.analysis
        w, h = (col.width, col.height) if col is not None else (None, None)
        where = col.where if col is not None else "the column"
        return {
            "column_width": SceneValue(
                "column_width", w, cfg.column_width, length_tolerance(w or 0.0, dl), f"the width of {where}"
            ),
            "column_height": SceneValue(
                "column_height", h, cfg.column_height, length_tolerance(h or 0.0, dl), f"the height of {where}"
            ),
        }

    def sample(self, t: float, s: ParticleState) -> None:
        m = s.kind == Kind.FLUID
        x = s.x[m]
        front = x[:, 0].max() + 0.5 * self.dl
        strip = x[:, 0] < self.x0 + 2.0 * self.dl
        height = (x[strip, 1].max() + 0.5 * self.dl - self.y0) if strip.any() else 0.0
        self.rows.append((t, front - self.x0, height))

    def _front_vs(self, name: str, d, a: float, out: dict, key: str) -> None:
        ref = references.load(name)
        T, Z = ref.columns["T"], ref.columns["Z"]
        keep = Z < (self.x_end - self.x0) / a - 0.05  # the front reaches the far wall at Z = tank/a
        T, Z = T[keep], Z[keep]
        t_ref = T / math.sqrt(2.0 * self.g / a)
        z_sim = d["front_x"] / a
        scale = Z.max() - 1.0
        sim_at = interp_at(d["t"], z_sim, t_ref)
        out[f"front_rms_{key}"] = normalised_rms(sim_at, Z, scale)
        err = np.abs(sim_at - Z)
        out[f"front_max_abs_{key}"] = float(np.nanmax(err)) if np.isfinite(err).any() else float("nan")
        shift, e = best_time_shift(d["t"], z_sim, t_ref, Z, scale, np.linspace(0.0, self.MAX_SHIFT, 501))
        out[f"front_rms_shifted_{key}"] = e
        out[f"front_shift_s_{key}"] = shift
        out[f"front_points_{key}"] = int(np.isfinite(sim_at).sum())

    def _ritter(self, d) -> dict[str, float]:
        """The front against Ritter's a + 2 sqrt(g H0) t before it nears the far wall (Z < tank/a - 0.05)."""
        speed = 2.0 * math.sqrt(self.g * self.h0)
        tank = self.x_end - self.x0
        before = np.cumprod(d["front_x"] < tank - 0.05 * self.a).astype(bool)  # until the front first nears the wall
        t, x = d["t"][before], d["front_x"][before] - self.a
        moving = t > 0.0
        if moving.sum() < 2:
            return {}
        t, x = t[moving], x[moving]
        late = t >= 0.5 * t[-1]
        out = {"front_over_ritter": float(x[-1] / (speed * t[-1]))}
        if late.sum() >= 2:
            out["front_speed_over_ritter"] = float(np.polyfit(t[late], x[late], 1)[0] / speed)
        out["front_minus_ritter_max_over_H0"] = float((x - speed * t).max() / self.h0)
        return out

    def metrics(self) -> dict[str, float]:
        d = self.series()
        if len(d["t"]) < 2:
            return {}
        a, h0 = self.a, self.h0
        out: dict[str, float] = {}
        if self.applies(FRONT_MM):
            self._front_vs(MM_FRONT, d, a, out, "martin_moyce")
        if self.applies(FRONT_KO):
            self._front_vs(KO_FRONT, d, a, out, "koshizuka_oka")
        if self.applies(HEIGHT_MM):
            ref = references.load(MM_HEIGHT)
            tau, eta = ref.columns["tau"], ref.columns["eta"]
            keep = tau <= 3.0  # docs/validation.md section 3.2: RMS over tau <= 3
            sim_at = interp_at(d["t"], d["height_at_wall"] / h0, tau[keep] / math.sqrt(self.g / a))
            out["height_rms_martin_moyce"] = normalised_rms(sim_at, eta[keep], 1.0)
            out["height_points_martin_moyce"] = int(np.isfinite(sim_at).sum())
        if self.applies(RITTER):
            out.update(self._ritter(d))
        return out

    def convergence_series(self):
        d = self.series()
        a, h0 = self.a, self.h0
        z = d["front_x"] / a
        return {"front": (d["t"], z, max(z.max() - 1.0, 1e-12)), "height": (d["t"], d["height_at_wall"] / h0, 1.0)}

    def write(self, run_dir: Path) -> list[Path]:
        paths = super().write(run_dir)
        paths.append(self._plot(run_dir))
        return paths

    def _plot(self, run_dir: Path) -> Path:
        """The front (Z against T) and the height at the back wall (eta against tau), with the references that apply."""
        plt = pyplot()

        d = self.series()
        a, h0 = self.a, self.h0
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        T = d["t"] * math.sqrt(2 * self.g / a)
        ax1.plot(T, d["front_x"] / a, "k-", label="wcmps")
        for name, mk, group in ((MM_FRONT, "o", FRONT_MM), (KO_FRONT, "s", FRONT_KO)):
            if self.applies(group):
                r = references.load(name)
                ax1.plot(r.columns["T"], r.columns["Z"], mk, mfc="none", label=name.split("_surge")[0])
        if self.applies(RITTER):  # Z = 1 + sqrt(2 n^2) T
            ax1.plot(T, 1.0 + math.sqrt(2.0 * h0 / a) * T, "k--", lw=0.8, label="Ritter a + 2 sqrt(g H0) t")
            ax1.set_ylim(top=1.05 * (self.x_end - self.x0) / a)
        ax1.set_xlabel("T = t sqrt(2g/a)")
        ax1.set_ylabel("Z = x_front / a")
        ax1.legend()
        ax2.plot(d["t"] * math.sqrt(self.g / a), d["height_at_wall"] / h0, "k-", label="wcmps")
        if self.applies(HEIGHT_MM):
            r = references.load(MM_HEIGHT)
            ax2.plot(r.columns["tau"], r.columns["eta"], "o", mfc="none", label="Martin & Moyce 1952 Table 6")
        ax2.set_xlabel("tau = t sqrt(g/a)")
        ax2.set_ylabel("eta = h / H0")
        ax2.legend()
        fig.suptitle(f"{self.case.name}: dl = {self.dl:g} m, n^2 = H0/a = {h0 / a:.3g}")
        path = save_figure(fig, run_dir / "dam_break_front.png")
        return path


PROBE = DamBreakProbe
