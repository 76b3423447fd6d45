"""Steady sediment transport in a uniform open-channel flow over a mobile bed, periodic in x.

The scene (``cases/sheet_flow_channel.yaml``): a sediment bed under water of depth H in a channel periodic in
x, driven by gravity tilted by the slope angle beta (g_x = g sin beta, S = sin beta).  In steady uniform flow the
bed carries the streamwise weight of the water above it, tau_b = rho g H S, so the Shields number is

    theta = tau_b / ((rho_s - rho) g d) = H S / ((s - 1) d),   s = rho_s / rho.

Measured once the flow is steady (time averages over ``t >= average_from``, by default the last third of the
run), from the particles:

- the sediment flux per unit width q_s [m^2/s] (grain volume), and its dimensionless form
  Phi = q_s / sqrt((s - 1) g d^3) (Einstein's transport number).  It is the sum of the grains' own motion,
  sum_sediment phi_s dl^2 u_x / L (each sediment particle stands for a dl x dl cell of the mixture at grain
  volume fraction phi_s; L the period), and, under a sub-grid bed load (model E7, ``erosion.bed_load``, which
  holds every grain), of the load's flux phi_s sum_faces f dl / L (the mean over the faces between strips of
  the flux the Exner balance moves, ``q_bed_load``); only one of the two is non-zero in a run;
- the Shields number the bed feels, the mean over the strips with water on their bed of E2's wall-function
  theta (``shields_number_bed_shear``): in steady uniform flow it equals H S / ((s - 1) d) only where the wall
  function carries all of the water's weight, so its ratio to theta says how much of the drag the particles'
  own stresses take on the bed;
- Meyer-Peter & Mueller (1948): Phi = 8 (theta - 0.047)^1.5; Wong & Parker (2006), their re-analysis of the same
  data: Phi = 3.97 (theta - 0.0495)^1.5; the ratios of the simulated Phi to each (only above each law's
  threshold, where the law predicts transport);
- the sheet (mobile layer) thickness delta_s: the height of the rows of the time-averaged profile that hold
  sediment (concentration above 5 % of the bed's, ``SEDIMENT_ROW``) and whose mean grain speed exceeds
  ``mobile_fraction`` of the surface grains' (the fastest row holding any sediment), or, under a bed load, the
  mean depth h_s of the sub-grid sheet over the strips that carry one, against Sumer et al. (1996)
  delta_s / d = 10 theta (their sheet-flow experiments span theta ~ 0.5-3; the comparison is made from
  theta = 0.5, ``SUMER_THETA_MIN``; below it only the thickness is given);
- the water discharge q_w = sum_water dl^2 u_x / L [m^2/s], the depth-averaged velocity U = q_w / H, its Froude
  number Fr = U / sqrt(g cos(beta) H), and the steadiness of both fluxes: the relative change of their means between
  the two halves of the averaging window.

The laws are fits to flume data of uniform flow over a plane or dune-covered bed, which is subcritical.  Above
Fr = 1 a mobile bed forms antidunes and the flow is not uniform (Kennedy 1963); in the channel at H = 5 cm and
theta = 0.5 (Fr 1.3) the bed's surface broke up and the water slowed by two thirds within 4 s.  So the scene's
equilibrium Froude number, from the bed's wall function (model E5, the log law over the depth:
U = u* ln(11 H / k_s) / kappa, u* = sqrt(g H S)), must be below 1 for the laws to be compared (``FROUDE_MAX``).

Series (``sheet_flow_transport_series.csv``): t [s], q_s, q_w, q_bed_load [m^2/s] (q_s includes q_bed_load),
theta_bed [-] and h_sheet [m] (the sub-grid sheet's mean depth, 0 without a bed load); profiles
(``sheet_flow_transport_profiles.csv`` and ``.png``): per row of height dl, the time-averaged water and grain
velocities [m/s] and the grain volume concentration [-].

References
----------
Meyer-Peter, E. & Mueller, R. (1948) Formulas for bed-load transport. Proc. 2nd IAHR Congress, Stockholm, 39-64.
Wong, M. & Parker, G. (2006) Reanalysis and correction of bed-load relation of Meyer-Peter and Mueller using
their own database. J. Hydraul. Eng. 132(11):1159-1168.
Sumer, B. M., Kozakiewicz, A., Fredsoe, J. & Deigaard, R. (1996) Velocity and concentration profiles in
sheet-flow layer of movable bed. J. Hydraul. Eng. 122(10):549-558.
Kennedy, J. F. (1963) The mechanics of dunes and antidunes in erodible-bed channels. J. Fluid Mech. 16(4):521-544.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from ...codes import Kind
from ...config.analysis import SheetFlowTransportAnalysis
from ...config.models import Case
from ...physics.bed_mobility import BED_LOAD_LAWS, KARMAN
from ...state import ParticleState
from ..plotting import pyplot, save_figure
from ..probe import Probe

MPM = BED_LOAD_LAWS["meyer_peter_mueller"]  # Meyer-Peter & Mueller (1948): Phi = a (theta - theta_c)^1.5
WONG_PARKER = BED_LOAD_LAWS["wong_parker"]  # Wong & Parker (2006)
SUMER = 10.0  # sheet thickness delta_s / d = 10 theta (Sumer et al. 1996)
SUMER_THETA_MIN = 0.5  # below it Sumer et al.'s sheet-flow data do not reach
SEDIMENT_ROW = 0.05  # a row holds sediment where its concentration exceeds this fraction of the bed's [-]
FROUDE_MAX = 1.0  # the laws are compared only in subcritical flow (no antidunes) [-]


def equilibrium_froude(depth: float, slope: float, g: float, roughness: float) -> float:
    """Froude number U / sqrt(g cos(beta) H) [-] of uniform flow of depth H [m] down a slope S = sin(beta) [-] over a
    bed of roughness k_s [m], U = u* ln(11 H / k_s) / kappa with u* = sqrt(g H S) (Keulegan 1938; the bed's wall
    function, model E5, with the bed at rest, and its floor of 1 on the logarithm); g [m/s^2]."""
    u = math.sqrt(g * depth * slope) * max(math.log(11.0 * depth / roughness), 1.0) / KARMAN
    return froude_number(u, depth, slope, g)


def froude_number(u: float, depth: float, slope: float, g: float) -> float:
    """U / sqrt(g cos(beta) H) [-] of a depth-averaged velocity U [m/s] in water H [m] deep on a slope S = sin(beta)."""
    return u / math.sqrt(g * math.sqrt(1.0 - slope * slope) * depth)


def transport_law(theta: float, law: tuple[float, float]) -> float:
    """Phi = a (theta - theta_c)^1.5 of a bed-load law (a, theta_c) [-]; 0 below its threshold."""
    a, theta_c = law
    return a * max(theta - theta_c, 0.0) ** 1.5


def sheet_thickness(y: np.ndarray, u_s: np.ndarray, c: np.ndarray, c_bed: float, fraction: float, dl: float) -> float:
    """Height [m] of the rows (centres y [m], each dl high) that hold sediment (c > SEDIMENT_ROW c_bed) and whose
    mean grain speed u_s [m/s] exceeds ``fraction`` of the surface grains' (the fastest row that holds any
    sediment, dilute ones included); 0 when no grain moves."""
    top = np.max(np.where(c > 0.0, u_s, -np.inf)) if (c > 0.0).any() else 0.0
    if not top > 0.0:
        return 0.0
    return float(dl * np.count_nonzero((c > SEDIMENT_ROW * c_bed) & (u_s > fraction * top)))


class SheetFlowTransportProbe(Probe):
    """Steady sediment transport over a mobile bed in a periodic channel: flux against Meyer-Peter & Mueller and
    Wong & Parker, sheet thickness against Sumer et al. (1996)."""

    cfg: SheetFlowTransportAnalysis
    kind = "sheet_flow_transport"
    columns = ("t", "q_s", "q_w", "q_bed_load", "theta_bed", "h_sheet")
    fields = ("bed_load", "strip_theta", "strip_pair")  # E7's faces and sheets, E2's Shields numbers

    def __init__(self, case: Case):
        super().__init__(case)
        sed = [m for m in case.materials.values() if m.kind == "sediment"]
        water = [m for m in case.materials.values() if m.kind == "fluid"]
        if not sed or not water or sed[0].erosion is None:
            raise ValueError("sheet_flow_transport analysis needs a water and an eroding sediment material")
        self.rho = water[0].density
        self.rho_s = sed[0].grain_density
        self.phi_s = sed[0].solid_fraction
        self.d = sed[0].erosion.grain_diameter
        self.L = case.domain.hi[0] - case.domain.lo[0]
        self.slope = case.gravity[0] / case.g_abs  # S = sin(beta)
        blocks = {case.materials[b.material].kind: b for b in case.geometry.blocks}
        self.bed_top = blocks["sediment"].box[1][1] if "sediment" in blocks else case.domain.lo[1]
        self.depth = (blocks["fluid"].box[1][1] if "fluid" in blocks else self.bed_top) - self.bed_top  # H [m]
        self.theta = self.depth * self.slope / ((self.rho_s / self.rho - 1.0) * self.d)
        k_s = sed[0].erosion.nikuradse_roughness
        self.froude = equilibrium_froude(self.depth, self.slope, case.g_abs, k_s) if self.slope > 0.0 else 0.0
        n_rows = int(math.ceil((case.domain.hi[1] - case.domain.lo[1]) / self.dl))
        self.sums = np.zeros((4, n_rows))  # per row: sum u_water, sum u_grain, count water, count grain (samples)
        self.n_avg = 0
        if not case.geometry.periodic_x:
            self.skip("*", "the channel is not periodic in x (geometry.periodic_x): the flow is not uniform")
        elif not self.slope > 0.0:
            self.skip("*", "gravity has no streamwise component: nothing drives the flow")
        for name, law in (("mpm", MPM), ("wong_parker", WONG_PARKER)):
            if self.theta <= law[1]:
                self.skip(f"*_{name}", f"theta = {self.theta:.3g} is below the law's threshold {law[1]}")
            elif self.froude >= FROUDE_MAX:
                self.skip(
                    f"*_{name}",
                    f"the flow is supercritical (equilibrium Froude number {self.froude:.2f}): "
                    "a mobile bed forms antidunes, the law is for subcritical uniform flow",
                )
        if self.froude >= FROUDE_MAX:
            self.skip("*_sumer", f"the flow is supercritical (equilibrium Froude number {self.froude:.2f})")
        elif self.theta < SUMER_THETA_MIN * (1.0 - 1e-3):  # the slope is given to 6 digits
            self.skip(
                "*_sumer", f"theta = {self.theta:.3g} < {SUMER_THETA_MIN}: below the sheet-flow range of Sumer et al."
            )

    @property
    def average_from(self) -> float:
        """Start of the averaging window [s]."""
        t_end = self.case.numerics.end_time
        return self.cfg.average_from if self.cfg.average_from is not None else 2.0 * t_end / 3.0

    def sample(self, t: float, s: ParticleState, fields: dict | None = None) -> None:
        water = s.kind == Kind.FLUID
        sed = s.kind == Kind.SEDIMENT
        area = self.dl * self.dl
        q_w = float(area * s.v[water, 0].sum() / self.L)
        q_b = theta_b = h_sheet = 0.0
        if fields is not None and fields["strip_pair"].size:
            wet = fields["strip_pair"][:, 1] >= 0  # strips with water on their bed
            theta_b = float(fields["strip_theta"][wet].mean()) if wet.any() else 0.0
            load = fields["bed_load"]
            if load.size:
                q_b = float(self.phi_s * load[:, 0].sum() * self.dl / self.L)
                carried = load[:, 1] > 0.0
                h_sheet = float(load[carried, 1].mean()) if carried.any() else 0.0
        q_s = float(self.phi_s * area * s.v[sed, 0].sum() / self.L) + q_b
        self.rows.append((t, q_s, q_w, q_b, theta_b, h_sheet))
        if t < self.average_from - 1e-12:
            return
        row = np.clip(((s.x[:, 1] - self.y0) / self.dl).astype(int), 0, self.sums.shape[1] - 1)
        n = self.sums.shape[1]
        self.sums[0] += np.bincount(row[water], s.v[water, 0], n)
        self.sums[1] += np.bincount(row[sed], s.v[sed, 0], n)
        self.sums[2] += np.bincount(row[water], minlength=n)
        self.sums[3] += np.bincount(row[sed], minlength=n)
        self.n_avg += 1

    def profiles(self) -> dict[str, np.ndarray]:
        """Time-averaged profiles by row: y (row centre) [m], u_water, u_grain [m/s], c (grain concentration) [-]."""
        n_cols = self.L / self.dl
        with np.errstate(invalid="ignore", divide="ignore"):
            u_w = np.where(self.sums[2] > 0, self.sums[0] / self.sums[2], np.nan)
            u_s = np.where(self.sums[3] > 0, self.sums[1] / self.sums[3], np.nan)
        c = self.phi_s * self.sums[3] / max(self.n_avg, 1) / n_cols
        y = self.y0 + (np.arange(self.sums.shape[1]) + 0.5) * self.dl
        return {"y": y, "u_water": u_w, "u_grain": u_s, "c": c}

    def metrics(self) -> dict[str, float]:
        if not self.rows or not self.applies("*"):
            return {}
        a = np.array(self.rows)
        window = a[a[:, 0] >= self.average_from - 1e-12]
        if len(window) < 2:
            return {}
        half = len(window) // 2
        q_s, q_w = float(window[:, 1].mean()), float(window[:, 2].mean())

        def change(col):
            first, second = window[:half, col].mean(), window[half:, col].mean()
            return float(abs(second - first) / max(abs(window[:, col]).mean(), 1e-30))

        scale = math.sqrt((self.rho_s / self.rho - 1.0) * self.g * self.d**3)
        phi = q_s / scale
        pr = self.profiles()
        u_s = np.nan_to_num(pr["u_grain"], nan=0.0)
        delta = sheet_thickness(pr["y"], u_s, pr["c"], self.phi_s, self.cfg.mobile_fraction, self.dl)
        delta += float(window[:, 5].mean())  # the sub-grid sheet (E7), 0 without; then no grain row moves
        out = {
            "shields_number": self.theta,
            "slope": self.slope,
            "water_depth": self.depth,
            "q_s": q_s,
            "q_bed_load": float(window[:, 3].mean()),
            "phi": phi,
            "shields_number_bed_shear": float(window[:, 4].mean()),
            "q_w": q_w,
            "depth_averaged_velocity": q_w / self.depth,
            "froude_number": froude_number(q_w / self.depth, self.depth, self.slope, self.g),
            "froude_number_equilibrium": self.froude,
            "q_s_change": change(1),
            "q_w_change": change(2),
            "sheet_thickness": delta,
            "sheet_thickness_over_d": delta / self.d,
            "averaged_samples": len(window),
        }
        for name, law in (("mpm", MPM), ("wong_parker", WONG_PARKER)):
            if self.applies(f"*_{name}"):
                ref = transport_law(self.theta, law)
                out[f"phi_{name}"] = ref
                out[f"phi_ratio_{name}"] = phi / ref
        if self.applies("*_sumer"):
            out["sheet_thickness_over_d_sumer"] = SUMER * self.theta
            out["sheet_thickness_ratio_sumer"] = delta / self.d / (SUMER * self.theta)
        return out

    def write(self, run_dir: Path) -> list[Path]:
        paths = super().write(run_dir)
        pr = self.profiles()
        path = run_dir / "sheet_flow_transport_profiles.csv"
        with path.open("w", newline="") as f:
            f.write(
                f"# time-averaged profiles over t >= {self.average_from:g} s ({self.n_avg} samples), rows dl high: "
                "y [m], u_water, u_grain [m/s], c grain volume concentration [-]\n"
            )
            w = csv.writer(f)
            w.writerow(("y", "u_water", "u_grain", "c"))
            w.writerows(zip(pr["y"], pr["u_water"], pr["u_grain"], pr["c"]))
        paths.append(path)
        plt = pyplot()
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(8, 4), sharey=True)
        ax.plot(pr["u_water"], pr["y"], "b.-", label="water")
        ax.plot(pr["u_grain"], pr["y"], "r.-", label="grains")
        ax.axhline(self.bed_top, color="k", lw=0.5, ls=":")
        ax.set_xlabel("mean u_x [m/s]")
        ax.set_ylabel("y [m]")
        ax.legend()
        bx.plot(pr["c"], pr["y"], "k.-")
        bx.set_xlabel("grain concentration [-]")
        fig.suptitle(f"{self.case.name}: theta = {self.theta:.3g}, dl = {self.dl:g} m")
        paths.append(save_figure(fig, run_dir / "sheet_flow_transport_profiles.png"))
        return paths

    def state_dict(self) -> dict:
        d = super().state_dict()
        d["profile_sums"] = self.sums.copy()
        d["profile_samples"] = np.array([self.n_avg], float)
        return d

    def load_state_dict(self, d: dict) -> None:
        super().load_state_dict(d)
        width = len(self.columns)  # a checkpoint from before the bed load's columns: they were 0
        self.rows = [tuple(r) + (0.0,) * (width - len(r)) for r in self.rows]
        if "profile_sums" in d:
            self.sums = np.array(d["profile_sums"], float)
            self.n_avg = int(np.asarray(d["profile_samples"]).ravel()[0])


PROBE = SheetFlowTransportProbe
