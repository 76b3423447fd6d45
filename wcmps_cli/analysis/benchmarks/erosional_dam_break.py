"""Erosional dam break: a water reservoir released over a saturated mobile bed (Fraccarollo & Capart 2002).

References: Ritter's dry-bed front, 2 sqrt(g h0) (t - t_release) beyond the gate, as an upper bound
(docs/validation.md section 1); and the dam break of Fraccarollo & Capart's two-layer (sheet-flow)
shallow-water model (:mod:`wcmps_cli.analysis.mobile_bed_riemann`, docs/validation.md section 1.1) with
the scene's h0, bed thickness, dam, tank and bed material (grain density, volume fraction, friction
angle), as a band between the sheet coefficients m = C_f / (c_b (s - 1) tan(phi)) of the two
``analysis.reference_bed_friction`` values (frictionless, self-similar, unless
``reference_friction_in_momentum``).  The bed and water-surface profiles at ``profile_times`` are written
for comparison with the experiment.

The dam (the gate, or the reservoir's face without one), the water depth h0 (the reservoir block's top
above the bed's) and the bed thickness (the sediment blocks' top above the floor, 0 without a bed) are
the scene's; ``analysis.gate_x``, ``water_depth`` and ``bed_thickness``, where given, are checked against
it.  Ritter's front takes the scene's own h0; it is left out (``metrics_skipped``) where the scene is not
a dam break on a dry, flat bed (water downstream of the dam, a bed that is not flat, an obstacle, gravity
not vertical, no water block upstream of the dam), and the scour where there is no flat bed.

Series (``erosional_dam_break_series.csv``): t [s], front_x (front beyond the gate [m], the
3rd-largest water x), ritter_x [m], scour_at_gate (bed lowering in the two strips either side of
the dam [m]), n_water, n_sediment, px_water, px_sediment (x-momentum per unit width [kg/s]) and
mobile_sediment (area of sediment faster than MOBILE sqrt(g h0) [m^2]); profiles z_b(x), eta(x)
(``erosional_dam_break_profiles.csv``, volume-equivalent layer depths; with a sub-grid bed load, model E7, the bed
from its columns' tops, :func:`~wcmps_cli.analysis.metrics.column_bed_depths`) and figures.  Metrics: at
each profile time the front, front/Ritter, scour, sediment momentum share and mobilised area;
``front_minus_ritter_max_m``, ``front_speed_over_ritter`` (fit over the last 3/4 of the run),
``mass_change_water``, ``mass_change_sediment`` and ``scour_at_gate_max_m``; and, for the sediment
more than 2 dl beyond the leading water edge, its largest displacement before the water reached it
(``ahead_sediment_max_displacement_over_dl``; nothing should move there: bound 0.5) and the fraction
of the bed that moved more than dl/2 while still ahead of the water (``ahead_sediment_moved_fraction``).
At each profile time also ``surface_at_gate_m_t<T>`` (the water surface above the initial bed's top in the
two strips either side of the dam), ``bed_rises_m_t<T>`` (:func:`bed_rises` of the bed profile from the dam to
the front, steps of dl/2 or more: 0 for the reference's monotone scour) and, against the two-layer band
(``*reference*``):
``<figure>_reference_lo/hi[_m]_t<T>`` (the band's edges) and ``<figure>_outside_reference[_m]_t<T>`` (the
run's distance outside the band: 0 inside, negative below its low edge, positive above its high edge)
for the figures ``front_over_ritter``, ``scour_at_gate`` and ``surface_at_gate`` (scour and level taken
over the same strips as the run's, the scour counting the sheet's grains as bed like the particle count
does); ``scour_at_gate_static_bed_reference_lo/hi_m_t<T>`` (the lowering of the bed under the sheet);
``reference_sheet_coefficient_lo/hi``; what the erosion costs the band's front, against the same model over a
bed that cannot erode (m = 0) with each end's friction: ``mobile_over_fixed_bed_front_reference_lo/hi_t<T>``, and
the run's front over that fixed-bed front, ``front_over_fixed_bed_reference_t<T>`` (both left out once the
fixed-bed wave has reached the domain's end).  The band is left out with Ritter's front, and where the bed is
not of one material with grains and a friction angle.  Where the bed has a bed-shear law over the flow
depth (``erosion.bed_shear``, model E5) and ``analysis.reference_bed_shear_law`` (default), the same figures
against the two-layer band resisted in its momentum by that law, with the bed's k_s
(``<figure>_log_law_reference_lo/hi[_m]_t<T>``, ``<figure>_outside_log_law_reference[_m]_t<T>``,
``mobile_over_fixed_bed_front_log_law_reference_lo/hi_t<T>``, ``front_over_log_law_fixed_bed_reference_t<T>``): the band
the case's own physics should reach, where the frictionless band is the experiment's self-similar wave.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ...config.analysis import ErosionalDamBreakAnalysis
from ...config.models import Case
from ...state import Kind, ParticleState
from .. import mobile_bed_riemann as two_layer
from ..applicability import (
    Column,
    SceneValue,
    blocks_of,
    gravity_problem,
    label,
    length_tolerance,
    matches,
)
from ..metrics import STRAYS, column_bed_depths, kth_largest, layer_depths
from ..plotting import pyplot, save_figure
from ..probe import Probe, phase_density

# the metric groups a scene may leave without a reference
RITTER, SCOUR, SURFACE = "front_*ritter*", "scour_at_gate_*", "surface_at_gate_*"
REFERENCE = "*reference*"  # the band of the two-layer model (Fraccarollo & Capart 2002)
LOG_LAW = "*log_law_reference*"  # the same band resisted by the bed's own bed-shear law


def bed_rises(zb: np.ndarray, step: float) -> float:
    """The summed height [m] of the rises of ``step`` or more between consecutive profile strips of the bed ``zb``
    (in the flow's direction), beyond one climb from its lowest point to its last strip.

    0 for a bed that falls and then rises monotonically, as the two-layer reference's scour does behind its front; the
    height of the mounds (and of the far walls of further pits) otherwise: the steps that face the flow and brake
    it by form drag (docs/numerics.md, "What the eroded bed's shape costs the front").  A mound narrower than a
    profile strip, or split between two, is read low."""
    if zb.size < 2:
        return 0.0
    dz = np.diff(zb)
    return max(0.0, float(dz[dz >= step].sum()) - max(0.0, float(zb[-1] - zb.min())))


def reservoir(case: Case) -> Column | None:
    """The reservoir: the first rectangular water block upstream of the gate (the first one if there is no gate)."""
    gate, tol = case.geometry.gate, 0.5 * case.numerics.dl
    for k, b in blocks_of(case, "fluid"):
        if b.polygon is None and (gate is None or b.hi[0] <= gate.x + tol):
            return Column(k, b)
    return None


def bed_top(case: Case) -> float:
    """y of the bed's top: the highest sediment block's top (the floor, domain.lo[1], without sediment) [m]."""
    return max((b.box[1][1] for _, b in blocks_of(case, "sediment")), default=case.domain.lo[1])


def mobile_bed(case: Case, thickness: float) -> tuple[two_layer.MobileBed | None, str | None]:
    """The bed of the two-layer model from the sediment blocks' material, or None and why it cannot be had."""
    names = {b.material for _, b in blocks_of(case, "sediment")}
    if not names:
        return None, "the scene has no sediment bed"
    if len(names) > 1:
        return None, f"the bed is made of {len(names)} materials ({', '.join(sorted(names))}), the model of one"
    name = names.pop()
    mat = case.materials[name]
    phi = mat.friction_angle
    water = phase_density(case, "fluid")
    if mat.grain_density is None or mat.volume_fraction is None:
        return None, f"materials.{name} gives no grain_density and volume_fraction (the sheet's concentration)"
    if phi is None:
        return None, f"materials.{name} has no friction angle (the sheet's Coulomb strength)"
    if mat.grain_density <= water:
        return None, f"the grains of materials.{name} are not heavier than the water"
    return two_layer.MobileBed(thickness, mat.grain_density, mat.volume_fraction, phi, water), None


def bed_shear_roughness(case: Case) -> tuple[float | None, str | None]:
    """k_s [m] of the bed's depth-averaged bed-shear law (model E2, E5), or None and why the bed has no such law."""
    names = sorted({b.material for _, b in blocks_of(case, "sediment")})
    where = f"materials.{names[0]}.erosion" if len(names) == 1 else "the bed's erosion"
    erosion = case.materials[names[0]].erosion if len(names) == 1 else None
    if erosion is None or not erosion.bed_shear:
        return None, f"the bed has no bed-shear law ({where}.bed_shear)"
    if erosion.shear_velocity == "first_particle":
        return None, f"{where}.shear_velocity is {erosion.shear_velocity}, not the log law over the flow depth"
    return erosion.nikuradse_roughness, None


@dataclass(frozen=True)
class ReferenceBand:
    """The two-layer model at the two ends of the band: m (and the momentum's friction C_f) low and high."""

    m: tuple[float, float]  # sheet coefficients [-]
    c_f: tuple[float, float]  # bed friction in the momentum balance [-] (0, 0: frictionless)
    t: np.ndarray  # times since the release [s]
    ends: tuple[list[two_layer.Profile], list[two_layer.Profile]]  # the profiles of each end at t
    # the same model over a fixed bed (m = 0) with each end's friction: what a bed that cannot erode would give
    fixed: tuple[list[two_layer.Profile], list[two_layer.Profile]]
    roughness: float | None = None  # k_s [m] of the log-law friction in the momentum balance (then c_f is 0, 0)

    def at(self, t: float, fixed: bool = False) -> tuple[two_layer.Profile, two_layer.Profile]:
        """The profiles of both ends at the band's time nearest t [s]; with ``fixed``, those over the fixed bed."""
        k = int(np.argmin(np.abs(self.t - t)))
        lo, hi = self.fixed if fixed else self.ends
        return lo[k], hi[k]

    def range(self, of: Callable[[two_layer.Profile], float], t: float) -> tuple[float, float]:
        """(low, high) of a figure of the profile over both ends, at time t [s]."""
        values = [float(of(p)) for p in self.at(t)]
        return min(values), max(values)


def outside(value: float, lo: float, hi: float) -> float:
    """How far ``value`` lies outside [lo, hi]: value - hi above it, value - lo (negative) below, 0 inside."""
    return value - hi if value > hi else value - lo if value < lo else 0.0


class ErosionalDamBreakProbe(Probe):
    """Dam break over a mobile bed: water surface and bed interface profiles, wave front, mass, scour at the gate."""

    cfg: ErosionalDamBreakAnalysis
    kind = "erosional_dam_break"
    columns = (
        "t",
        "front_x",
        "ritter_x",
        "scour_at_gate",
        "n_water",
        "n_sediment",
        "px_water",
        "px_sediment",
        "mobile_sediment",
    )
    STRIP = 4  # profile strips are STRIP dl wide
    AHEAD = 2  # sediment more than AHEAD dl beyond the leading water edge must not move (by more than dl/2)
    MOBILE = 0.05  # sediment moving faster than MOBILE sqrt(g h0) counts as mobilised (~5 cm/s here)

    def __init__(self, case: Case):
        super().__init__(case)
        scene = self.scene_values(case)
        self.gate_x, self.h0 = scene["gate_x"].value, scene["water_depth"].value
        self.bed_thickness = scene["bed_thickness"].value
        self.sub_grid_bed = any(m.erosion is not None and m.erosion.bed_load != "none" for m in case.materials.values())
        if self.gate_x is None or self.h0 is None:
            raise ValueError(
                "erosional_dam_break analysis: the scene has no rectangular water block upstream of the dam to take "
                "the dam and the water depth from; give analysis.gate_x and analysis.water_depth"
            )
        self._check_references(case)
        # strips a whole number of spacings wide, so each holds the same lattice columns at t = 0;
        # a remainder narrower than one strip at the far end is left out
        self.width = self.STRIP * self.dl
        self.n_strips = max(1, int((case.domain.hi[0] - self.x0) / self.width + 1e-9))
        self.xc = self.x0 + (np.arange(self.n_strips) + 0.5) * self.width
        self.ritter_speed = two_layer.ritter_front(1.0, self.h0, self.g)  # 2 sqrt(g h0) [m/s]
        self.at_gate = np.abs(self.xc - self.gate_x) < self.width  # the two strips either side of the dam
        self.profiles: dict[float, tuple[float, np.ndarray, np.ndarray]] = {}
        gate = case.geometry.gate
        self.t_release = gate.start_time if gate is not None else 0.0  # Ritter's front starts when the lift does
        # particle masses per unit width [kg/m]: rho0 dl^2 (2-D)
        self.m_water = phase_density(case, "fluid") * self.dl**2
        self.m_sediment = phase_density(case, "sediment", default=0.0) * self.dl**2  # 0: a rigid-floor control run
        self.u_mobile = self.MOBILE * math.sqrt(self.g * self.h0)
        # sediment ahead of the water: start positions (by pid) and the largest displacement before the water came
        self.sed_start: np.ndarray | None = None  # (n_sediment, 2) [m], in pid order
        self.ahead_disp = np.zeros(0)  # (n_sediment,) largest displacement while ahead of the water [m]
        self.reached = np.zeros(0, bool)  # the water's leading edge has come within AHEAD dl
        self._bands: dict[bool, ReferenceBand] = {}  # the two-layer model's bands (key: log law), computed when asked

    @classmethod
    def scene_values(cls, case: Case) -> dict[str, SceneValue]:
        """The dam's x, the water depth over the bed in the reservoir and the bed's thickness, from the geometry."""
        dl, cfg, gate = case.numerics.dl, case.analysis, case.geometry.gate
        res, top = reservoir(case), bed_top(case)
        if gate is not None:
            dam, dam_where = gate.x, "geometry.gate.x"
        else:
            dam, dam_where = (
                (res.block.hi[0], f"the right face of {res.where}") if res is not None else (None, "the dam")
            )
        depth = res.block.hi[1] - top if res is not None and res.block.hi[1] > top else None
        thick = top - case.domain.lo[1]
        depth_where = f"the top of {res.where} above the bed's" if res is not None else "the water depth"
        bed_where = "the sediment blocks' top above the floor" if thick > 0 else "the bed (the scene has no sediment)"
        return {
            "gate_x": SceneValue("gate_x", dam, cfg.gate_x, 0.5 * dl, dam_where),
            "water_depth": SceneValue(
                "water_depth", depth, cfg.water_depth, length_tolerance(depth or 0.0, dl), depth_where
            ),
            "bed_thickness": SceneValue(
                "bed_thickness", thick, cfg.bed_thickness, length_tolerance(thick, dl), bed_where
            ),
        }

    def _check_references(self, case: Case) -> None:
        """Skip Ritter's front where the scene is not a dam break on a dry flat bed, the scour where there is no bed."""
        tol = 0.5 * self.dl
        ritter, flat = [], []
        if reservoir(case) is None:
            ritter.append("the scene has no rectangular water block upstream of the dam")
        wet = [label(k, b) for k, b in blocks_of(case, "fluid") if b.box[1][0] > self.gate_x + tol]
        if wet:
            ritter.append(f"water lies downstream of the dam ({', '.join(wet)}): the bed there is not dry")
        beds = blocks_of(case, "sediment")
        if beds:
            (x_lo, _), (x_hi, _) = case.domain.lo, case.domain.hi
            tops = [b.box[1][1] for _, b in beds]
            if (
                any(b.polygon is not None for _, b in beds)
                or max(tops) - min(tops) > tol
                or not matches(min(b.box[0][0] for _, b in beds), x_lo, tol)
                or not matches(max(b.box[1][0] for _, b in beds), x_hi, tol)
            ):
                flat.append("the bed is not flat (its blocks are not rectangles of one top across the tank)")
        if case.geometry.particles:
            flat.append("material is read from a file (geometry.particles)")
        if case.geometry.obstacles:
            ritter.append("an obstacle stands in the tank (" + ", ".join(o.name for o in case.geometry.obstacles) + ")")
        if (g := gravity_problem(case)) is not None:
            flat.append(g)
        if ritter or flat:
            self.skip(
                RITTER, "; ".join(ritter + flat) + " (Ritter's front is that of water released on a dry flat bed)"
            )
        if not self.bed_thickness or self.bed_thickness <= 0.0:
            self.skip(SCOUR, "the scene has no sediment bed")
        elif flat:
            self.skip(SCOUR, "; ".join(flat) + " (the scour is measured from a flat bed's top)")
        if flat:
            self.skip(SURFACE, "; ".join(flat) + " (the water level is measured from a flat bed's top)")
        self.bed_model, no_bed = mobile_bed(case, self.bed_thickness or 0.0)
        model = ritter + flat + ([no_bed] if no_bed else [])
        if model:
            self.skip(
                REFERENCE,
                "; ".join(model) + " (the two-layer model's dam break is that of water released on a dry, flat, "
                "erodible bed of one material with grains, a volume fraction and a friction angle)",
            )
        self.roughness = None
        if not model and self.cfg.reference_bed_shear_law:
            self.roughness, no_law = bed_shear_roughness(case)
            if no_law:
                self.skip(LOG_LAW, no_law + " (the band resisted by the bed's own law needs one)")

    def sample(self, t: float, s: ParticleState) -> None:
        water = s.kind == Kind.FLUID
        xw = s.x[water, 0]
        front = kth_largest(xw, STRAYS) + 0.5 * self.dl - self.gate_x
        bed, depth = layer_depths(s.x, s.kind, self.x0, self.n_strips, self.width, self.dl)
        if self.sub_grid_bed:  # the bed load moves whole columns below the particle scale (E7)
            bed = column_bed_depths(s.x, s.kind, self.x0, self.y0, self.n_strips, self.width, self.dl)
        scour = (self.bed_thickness or 0.0) - float(bed[self.at_gate].mean())
        sed = s.kind == Kind.SEDIMENT
        mobile = np.hypot(s.v[sed, 0], s.v[sed, 1]) > self.u_mobile
        self.rows.append(
            (
                t,
                front,
                self.ritter_speed * max(t - self.t_release, 0.0),
                scour,
                int(water.sum()),
                int(sed.sum()),
                self.m_water * float(s.v[water, 0].sum()),
                self.m_sediment * float(s.v[sed, 0].sum()),
                self.dl**2 * float(mobile.sum()),
            )
        )
        for target in self.cfg.profile_times:
            if target not in self.profiles and t >= target * (1 - 1e-9):
                self.profiles[target] = (t, self.y0 + bed, self.y0 + bed + depth)
        self._track_ahead(s, front + self.gate_x)

    def _track_ahead(self, s: ParticleState, water_edge: float) -> None:
        """Largest displacement of each sediment particle while it lies more than AHEAD dl beyond the water."""
        sed = s.kind == Kind.SEDIMENT
        order = np.argsort(s.pid[sed])
        x = s.x[sed][order]
        if self.sed_start is None:
            self.sed_start = x.copy()
            self.ahead_disp = np.zeros(len(x))
            self.reached = np.zeros(len(x), bool)
        if len(x) != len(self.sed_start):
            return
        self.reached |= self.sed_start[:, 0] <= water_edge + self.AHEAD * self.dl
        d = np.hypot(*(x - self.sed_start).T)
        ahead = ~self.reached
        self.ahead_disp[ahead] = np.maximum(self.ahead_disp[ahead], d[ahead])

    def state_dict(self) -> dict:
        snaps = {
            f"profile_t{k!r}": np.vstack([np.full_like(zb, t), zb, eta]) for k, (t, zb, eta) in self.profiles.items()
        }
        ahead = {}
        if self.sed_start is not None:
            ahead = {
                "ahead_start": self.sed_start,
                "ahead_disp": self.ahead_disp,
                "ahead_reached": self.reached.astype(float),
            }
        return {**super().state_dict(), **snaps, **ahead}

    def load_state_dict(self, d: dict) -> None:
        super().load_state_dict(d)
        self.profiles = {
            float(k[len("profile_t") :]): (float(a[0, 0]), a[1], a[2])
            for k, a in ((k, np.asarray(v)) for k, v in d.items() if k.startswith("profile_t"))
        }
        if "ahead_start" in d:
            self.sed_start = np.asarray(d["ahead_start"])
            self.ahead_disp = np.asarray(d["ahead_disp"]).copy()
            self.reached = np.asarray(d["ahead_reached"]) > 0.5

    def metrics(self) -> dict[str, float]:
        d = self.series()
        if len(d["t"]) < 2:
            return {}
        out: dict[str, float] = {}
        ritter, scour = self.applies(RITTER), self.applies(SCOUR)
        for target in self.cfg.profile_times:
            k = int(np.searchsorted(d["t"], target * (1 - 1e-9)))
            if k < len(d["t"]):
                out[f"front_m_t{target:g}"] = float(d["front_x"][k])
                if ritter:
                    out[f"front_over_ritter_t{target:g}"] = float(d["front_x"][k] / d["ritter_x"][k])
                if scour:
                    out[f"scour_at_gate_m_t{target:g}"] = float(d["scour_at_gate"][k])
                # share of the material's x-momentum carried by the grains, and the mobilised bed area
                out[f"sediment_momentum_share_t{target:g}"] = float(
                    d["px_sediment"][k] / max(d["px_water"][k] + d["px_sediment"][k], 1e-30)
                )
                out[f"mobile_sediment_m2_t{target:g}"] = float(d["mobile_sediment"][k])
                if self.applies(SURFACE) and target in self.profiles:
                    out[f"surface_at_gate_m_t{target:g}"] = self.surface_at_gate(target)
                if target in self.profiles:
                    _, zb, _ = self.profiles[target]
                    reach = (self.xc > self.gate_x) & (self.xc < self.gate_x + d["front_x"][k])
                    out[f"bed_rises_m_t{target:g}"] = bed_rises(zb[reach], 0.5 * self.dl)
        moving = d["t"] > 0.0
        late = d["t"] >= 0.25 * d["t"][-1]
        if ritter:
            out["front_minus_ritter_max_m"] = float((d["front_x"] - d["ritter_x"])[moving].max())
            if late.sum() >= 2:
                out["front_speed_over_ritter"] = float(
                    np.polyfit(d["t"][late], d["front_x"][late], 1)[0] / self.ritter_speed
                )
        # particles carry a fixed mass (rho0 dl^2 per unit width), so mass is the particle count of each phase
        out["mass_change_water"] = float(d["n_water"][-1] / d["n_water"][0] - 1.0)
        if d["n_sediment"][0] > 0:  # a wall-floor control run has no bed
            out["mass_change_sediment"] = float(d["n_sediment"][-1] / d["n_sediment"][0] - 1.0)
        if scour:
            out["scour_at_gate_max_m"] = float(d["scour_at_gate"].max())
        if self.ahead_disp.size:
            # sediment the water had not reached: its largest displacement before it came [dl]; issue bound 0.5
            out["ahead_sediment_max_displacement_over_dl"] = float(self.ahead_disp.max() / self.dl)
            out["ahead_sediment_moved_fraction"] = float((self.ahead_disp > 0.5 * self.dl).mean())
        out.update(self.reference_metrics(d))
        return out

    def surface_at_gate(self, target: float) -> float:
        """The water surface above the initial bed's top in the strips either side of the dam, at a profile time [m]."""
        eta = self.profiles[target][2]
        return float(eta[self.at_gate].mean() - self.y0 - (self.bed_thickness or 0.0))

    def gate_window(self) -> tuple[float, float]:
        """(centre, half-width) of the strips either side of the dam where the scour and the water level are taken."""
        xs = self.xc[self.at_gate]
        lo, hi = xs.min() - 0.5 * self.width, xs.max() + 0.5 * self.width
        return 0.5 * (lo + hi), 0.5 * (hi - lo)

    def _reference_times(self) -> np.ndarray:
        """Times since the release [s] for the band: those of the profile metrics, and 40 up to the last sample."""
        t = self.series()["t"]
        ks = (int(np.searchsorted(t, x * (1 - 1e-9))) for x in self.cfg.profile_times)
        at_targets = np.array([t[k] for k in ks if k < len(t)])
        grid = np.linspace(0.0, t[-1] - self.t_release, 41)[1:]
        times = np.unique(np.concatenate([at_targets - self.t_release, grid]))
        return times[times > 0.0]

    def reference(self, log_law: bool = False) -> ReferenceBand | None:
        """The two-layer model at both ends of the band, at :meth:`_reference_times` (None where it does not apply).

        ``log_law``: the band resisted in its momentum by the bed's own bed-shear law (the log law over the flow
        depth with the bed's k_s) instead of ``analysis.reference_friction_in_momentum``'s choice.
        """
        if not self.applies(REFERENCE) or len(self.rows) < 2:
            return None
        if log_law and (self.roughness is None or not self.applies(LOG_LAW)):
            return None
        times = self._reference_times()
        if times.size == 0:  # the dam has not opened yet
            return None
        band = self._bands.get(log_law)
        if band is not None and np.array_equal(band.t, times):
            return band
        cfg, bed = self.cfg, self.bed_model
        c_f = tuple(float(c) for c in cfg.reference_bed_friction)
        m = tuple(two_layer.sheet_coefficient(c, bed) for c in c_f)
        resist = c_f if cfg.reference_friction_in_momentum and not log_law else (0.0, 0.0)
        roughness = self.roughness if log_law else None
        res = reservoir(self.case)

        def solve(mk: float, ck: float) -> list[two_layer.Profile]:
            return two_layer.solve(
                self.h0,
                bed,
                mk,
                times,
                x_gate=self.gate_x,
                domain=(self.case.domain.lo[0], self.case.domain.hi[0]),
                reservoir_start=res.block.lo[0],
                c_f=ck,
                roughness=roughness,
                g=self.g,
                n_cells=cfg.reference_cells,
            )

        try:
            ends = tuple(solve(mk, ck) for mk, ck in zip(m, resist))
            fixed_lo = solve(0.0, resist[0])
            fixed = (fixed_lo, fixed_lo if resist[1] == resist[0] else solve(0.0, resist[1]))
        except ValueError as exc:
            self.skip(LOG_LAW if log_law else REFERENCE, f"the two-layer model has no solution for the scene: {exc}")
            return None
        self._bands[log_law] = ReferenceBand(m=m, c_f=resist, t=times, ends=ends, roughness=roughness, fixed=fixed)
        return self._bands[log_law]

    def reference_metrics(self, d: dict[str, np.ndarray]) -> dict[str, float]:
        """At each profile time: the band's edges of front/Ritter, scour and water level at the dam, and how far the
        run lies outside it (0 inside; negative: below the band's low edge, positive: above its high edge); the
        same against the band resisted by the bed's own law (``*_log_law_reference_*``) where it applies."""
        band = self.reference()
        if band is None:
            return {}
        out = {"reference_sheet_coefficient_lo": band.m[0], "reference_sheet_coefficient_hi": band.m[1]}
        out.update(self._band_metrics(d, band, ""))
        law = self.reference(log_law=True)
        if law is not None:
            out.update(self._band_metrics(d, law, "log_law_"))
        return out

    def _band_metrics(self, d: dict[str, np.ndarray], band: ReferenceBand, which: str) -> dict[str, float]:
        """The metrics of :meth:`reference_metrics` against one band; ``which`` is put before ``reference``."""
        out: dict[str, float] = {}
        centre, half = self.gate_window()
        b0 = self.bed_thickness
        for target in self.cfg.profile_times:
            k = int(np.searchsorted(d["t"], target * (1 - 1e-9)))
            if k >= len(d["t"]) or d["t"][k] <= self.t_release:
                continue
            t_ref, tag = d["t"][k] - self.t_release, f"t{target:g}"
            ritter = two_layer.ritter_front(t_ref, self.h0, self.g)
            figures = {
                "front_over_ritter": (
                    float(d["front_x"][k] / d["ritter_x"][k]),
                    lambda p: two_layer.front(p, self.gate_x, self.h0) / ritter,
                    "",
                ),
                "scour_at_gate": (
                    float(d["scour_at_gate"][k]),
                    lambda p: two_layer.scour_at(p, centre, b0, half),
                    "m_",
                ),
                "surface_at_gate": (
                    self.surface_at_gate(target) if target in self.profiles else None,
                    lambda p: two_layer.surface_at(p, centre, b0, half),
                    "m_",
                ),
            }
            for name, (sim, of, unit) in figures.items():
                lo, hi = band.range(of, t_ref)
                ref = f"{name}_{which}reference"
                out[f"{ref}_lo_{unit}{tag}"], out[f"{ref}_hi_{unit}{tag}"] = lo, hi
                if sim is not None:
                    out[f"{name}_outside_{which}reference_{unit}{tag}"] = outside(sim, lo, hi)
            # the band's own mobile/fixed-bed front ratio (each end against the fixed bed of its friction), and the
            # run's front against the fixed-bed model's; not once the fixed-bed wave has reached the domain's end
            mobile = [two_layer.front(p, self.gate_x, self.h0) for p in band.at(t_ref)]
            fixed = [two_layer.front(p, self.gate_x, self.h0) for p in band.at(t_ref, fixed=True)]
            cell = (self.case.domain.hi[0] - self.case.domain.lo[0]) / self.cfg.reference_cells
            if max(fixed) < self.case.domain.hi[0] - self.gate_x - 2.0 * cell:
                ratios = [a / b for a, b in zip(mobile, fixed)]
                out[f"mobile_over_fixed_bed_front_{which}reference_lo_{tag}"] = min(ratios)
                out[f"mobile_over_fixed_bed_front_{which}reference_hi_{tag}"] = max(ratios)
                out[f"front_over_{which}fixed_bed_reference_{tag}"] = float(d["front_x"][k]) / max(fixed)
            if which:
                continue  # the bed under the sheet: of the main band only
            lo, hi = band.range(lambda p: two_layer.scour_at(p, centre, b0, half, static_bed=True), t_ref)
            out[f"scour_at_gate_static_bed_reference_lo_m_{tag}"] = lo
            out[f"scour_at_gate_static_bed_reference_hi_m_{tag}"] = hi
        return out

    def convergence_series(self):
        """Front and scour in time, and the bed and surface profiles z_b(x), eta(x) at each profile time.

        Profiles are series over the strip centres x (scaled by the bed thickness and the water
        depth), so the study compares them between spacings like the time series.
        """
        d = self.series()
        bed = self.applies(SCOUR)  # a flat bed to scale the scour and the bed profiles by
        out = {"front": (d["t"], d["front_x"], max(float(d["ritter_x"].max()), 1e-12))}
        if bed:
            out["scour_at_gate"] = (d["t"], d["scour_at_gate"], self.bed_thickness)
        for target, (_, zb, eta) in sorted(self.profiles.items()):
            if bed:
                out[f"bed_t{target:g}"] = (self.xc, zb, self.bed_thickness)
            out[f"surface_t{target:g}"] = (self.xc, eta, self.h0)
        return out

    def write(self, run_dir: Path) -> list[Path]:
        paths = super().write(run_dir)
        path = run_dir / "erosional_dam_break_profiles.csv"
        keys = sorted(self.profiles)
        with path.open("w", newline="") as f:
            f.write(
                f"# bed interface z_b(x) and water surface eta(x) [m] above y = {self.y0:g} m, "
                f"on strips {self.width:g} m wide "
                "(volume-equivalent: dl^2 x particle count / strip width; with a bed load the bed from its "
                "columns' tops); x = strip centre [m];\n"
                "# zb_t<T>, eta_t<T>: first sample with t >= T s, sampled at "
                + ", ".join(f"{self.profiles[k][0]:.6g}" for k in keys)
                + " s\n"
            )
            w = csv.writer(f)
            w.writerow(("x", *[c for k in keys for c in (f"zb_t{k:g}", f"eta_t{k:g}")]))
            w.writerows(zip(self.xc, *[a for k in keys for a in self.profiles[k][1:]]))
        paths.append(path)
        plt = pyplot()
        fig, axes = plt.subplots(len(keys) + 1, 1, figsize=(9, 2.0 * (len(keys) + 1)))
        axes = np.atleast_1d(axes)
        for ax, k in zip(axes, keys):
            t, zb, eta = self.profiles[k]
            ax.fill_between(self.xc, self.y0, zb, color="tan", label="bed")
            ax.fill_between(self.xc, zb, eta, color="lightblue", label="water")
            ax.axvline(self.gate_x, ls=":", color="grey")
            self.draw_reference_profiles(ax, t)
            ax.set_ylim(*self._profile_heights())
            ax.set_ylabel("y [m]")
            ax.set_title(f"t = {t:.3g} s", fontsize=8)
        if keys:  # else no profile was taken yet (a run shorter than the first profile time)
            axes[0].legend(fontsize=7, ncol=2, loc="upper right")  # the air above the downstream bed
        d = self.series()
        ax = axes[-1]
        ax.plot(d["t"], d["front_x"], "k-", label="front - x_gate")
        if self.applies(RITTER):
            ax.plot(d["t"], d["ritter_x"], "k--", label="Ritter 2 sqrt(g h0) t")
        if self.applies(SCOUR):
            ax.plot(d["t"], 10 * d["scour_at_gate"], "r-", label="10 x scour at gate")
        self.draw_reference_front(ax, scour=self.applies(SCOUR))
        ax.set_xlabel("t [s]")
        ax.set_ylabel("[m]")
        ax.legend(fontsize=7)
        fig.suptitle(f"{self.case.name}: dl = {self.dl:g} m")
        png = save_figure(fig, run_dir / "erosional_dam_break.png", dpi=110)
        paths.append(png)
        return paths

    def _profile_heights(self) -> tuple[float, float]:
        """y-limits of the profile plots: from 0.4 h0 below the bed's top (or the floor) to 0.1 h0 above the water."""
        top = self.y0 + (self.bed_thickness or 0.0)
        return max(self.y0, top - 0.4 * self.h0), top + 1.1 * self.h0

    def _band_label(self, band: ReferenceBand) -> str:
        friction = "" if band.c_f == (0.0, 0.0) else f", C_f = {band.c_f[0]:g}-{band.c_f[1]:g} in momentum"
        if band.roughness is not None:
            friction = f", the bed's log law (k_s = {1e3 * band.roughness:.3g} mm) in momentum"
        return f"two-layer model, m = {band.m[0]:.3g} (solid) - {band.m[1]:.3g} (dashed){friction}"

    def draw_reference_profiles(self, ax, t: float) -> None:
        """The band of the two-layer model's sediment top (bed and sheet) and water surface at time t [s]."""
        band = self.reference()
        if band is None or t <= self.t_release:
            return
        ends = band.at(t - self.t_release)
        for of, colour, what in (
            (lambda p: p.sediment_top, "darkred", "bed + sheet"),
            (lambda p: p.surface, "navy", "surface"),
        ):
            lo, hi = (self.y0 + of(p) for p in ends)
            x = ends[0].x
            label = f"two-layer model: {what}"
            ax.fill_between(x, np.minimum(lo, hi), np.maximum(lo, hi), color=colour, alpha=0.3, lw=0, label=label)
            ax.plot(x, lo, "-", color=colour, lw=0.8)
            ax.plot(x, hi, "--", color=colour, lw=0.8)

    def draw_reference_front(self, ax, scour: bool) -> None:
        """The band of the two-layer model's front (and 10 x its scour at the dam) in time."""
        band = self.reference()
        if band is None:
            return
        centre, half = self.gate_window()
        t = band.t + self.t_release
        fronts = [[two_layer.front(p, self.gate_x, self.h0) for p in end] for end in band.ends]
        ax.fill_between(t, *fronts, color="grey", alpha=0.35, lw=0, label=self._band_label(band) + ": front")
        law = self.reference(log_law=True)
        if law is not None:
            fronts = [[two_layer.front(p, self.gate_x, self.h0) for p in end] for end in law.ends]
            ax.fill_between(t, *fronts, color="olive", alpha=0.35, lw=0, label=self._band_label(law) + ": front")
        if scour:
            scours = [[10 * two_layer.scour_at(p, centre, self.bed_thickness, half) for p in end] for end in band.ends]
            ax.fill_between(t, *scours, color="red", alpha=0.25, lw=0, label="two-layer model: 10 x scour at gate")

    @staticmethod
    def study_figure(probes: list[ErosionalDamBreakProbe], out_dir: Path) -> list[Path]:
        """``erosional_dam_break_study.png``: bed and surface profiles of every spacing at each profile time; fronts."""
        keys = sorted(probes[-1].profiles)
        plt = pyplot()
        fig, axes = plt.subplots(len(keys) + 1, 1, figsize=(9, 2.2 * (len(keys) + 1)))
        axes = np.atleast_1d(axes)
        colours = plt.cm.viridis(np.linspace(0.0, 0.85, len(probes)))
        for pr, c in zip(probes, colours):
            label = f"dl = {pr.dl:g} m"
            for ax, k in zip(axes, keys):
                if k in pr.profiles:
                    _, zb, eta = pr.profiles[k]
                    ax.plot(pr.xc, zb, "-", color=c, lw=1.2, label=label)
                    ax.plot(pr.xc, eta, "--", color=c, lw=1.0)
            d = pr.series()
            axes[-1].plot(d["t"], d["front_x"], "-", color=c, label=label)
        for ax, k in zip(axes, keys):
            ax.axvline(probes[-1].gate_x, ls=":", color="grey")
            probes[-1].draw_reference_profiles(ax, probes[-1].profiles[k][0])
            ax.set_ylabel("y [m]")
            ax.set_title(f"t = {k:g} s: bed z_b (solid), water surface (dashed)", fontsize=8)
        d = probes[-1].series()
        if probes[-1].applies(RITTER):
            axes[-1].plot(d["t"], d["ritter_x"], "k:", label="Ritter 2 sqrt(g h0) t")
        probes[-1].draw_reference_front(axes[-1], scour=False)
        axes[-1].set_xlabel("t [s]")
        axes[-1].set_ylabel("front - x_gate [m]")
        axes[0].legend(fontsize=7)
        axes[-1].legend(fontsize=7)
        fig.suptitle(f"{probes[-1].case.name}: resolution study")
        return [save_figure(fig, out_dir / "erosional_dam_break_study.png", dpi=110)]


PROBE = ErosionalDamBreakProbe
