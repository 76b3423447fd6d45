"""The erosional dam break in the two-layer (sheet-flow) shallow-water model of Fraccarollo & Capart (2002).

Reference of the ``erosional_dam_break`` benchmark (docs/validation.md section 1.1), beside Ritter's
fixed-bed solution (section 1).  SI units throughout; x is horizontal, heights are measured from the
rigid floor under the erodible bed.

Model
-----
Fraccarollo & Capart (2002, J. Fluid Mech. 461:183-228) describe the flow released over an erodible
bed by a clear-water layer of depth ``h_w`` over a sheet-flow transport layer of thickness ``h_s`` in
which the grains are at the bed concentration ``c_b``; both move with one depth-averaged velocity ``u``
over a bed of elevation ``z_b`` at the same concentration (the closure of Capart & Young 1998,
J. Fluid Mech. 372:165-187; Spinewine 2005, thesis, UCLouvain; Zech et al. 2008, J. Hydraul. Res.
46(2)).  The papers' own equation numbers could not be read here; the numbers below are this
module's, and the statement is the one of issue 23:

- (1) water, conserved:            d/dt h_w + d/dx (h_w u) = 0
- (2) sediment, bed plus sheet:    d/dt (z_b + h_s) + d/dx (h_s u) = 0
  (bed and sheet exchange grains, with their pore water, at the one concentration c_b, so erosion and
  deposition move no water in or out of the clear layer)
- (3) momentum of the column above the bed, with the hydrostatic pressure of both layers
  (the sheet heavier, rho_m = rho_w (1 + (s - 1) c_b)), the eroded grains entering at rest:

      d/dt (M u) + d/dx (M u^2 + P) = -g M d/dx z_b - rho_w C_f u |u|,
      M = rho_w h_w + rho_m h_s,   P = g (rho_w h_w^2/2 + rho_w h_w h_s + rho_m h_s^2/2)

  (g M is the pressure on the bed; the friction term is optional: ``c_f = 0`` gives the
  frictionless flow, which depends on x/t only, as the Riemann problem of F&C 2002 does; C_f may
  also be the rough-wall log law over the flow depth h = h_w + h_s, Keulegan's (1938)
  C_f(h) = (kappa / max(ln(11 h / k_s), 1))^2, the bed-shear law of wcmps's mobile bed (docs/model.md
  E2, E5), so that the reference resists the flow as the simulated bed does)
- (4) the sheet at equilibrium: the water's shear rho_w C_f u^2 on the sheet equals the Coulomb
  strength of its immersed weight, (rho_s - rho_w) c_b g h_s tan(phi), so

      h_s = m u^2 / g,   m = C_f / (c_b (s - 1) tan(phi)),   s = rho_s / rho_w.

With (4), ``U = (h_w, z_b + h_s, M u)`` is the state of a hyperbolic 3 x 3 system; in the primitive
variables ``(h_w, z_b, u)`` its characteristic speeds are the roots of

- (5) A l^3 - (u A + B) l^2 - (C - u B + g rho_w h_w (h_w + h_s)) l + u C = 0,
      A = M + 2 rho_m h_s,  B = u (M + 3 rho_m h_s),  C = 3 g M h_s

  (*derived* here from (1)-(4); for m = 0 they are 0 and u +- sqrt(g h_w), for u = 0 they are 0 and
  +- sqrt(g h_w)).

Numerics
--------
A finite-volume solution on a uniform grid between two walls: the HLL flux (Harten, Lax & van Leer
1983) with Davis's (1988) wave speeds from (5) and the dry-front speed u + 2 sqrt(g h_w) of
Fraccarollo & Toro (1995); the non-conservative term g M dz_b/dx of (3) by the path-conservative
form of Pares (2006, SIAM J. Numer. Anal. 44:300-321) along a straight path, split between the
neighbours of an interface as the HLL solver splits the jump (Castro & Fernandez-Nieto 2012, SIAM J.
Sci. Comput. 34:A2173-A2196); a MUSCL reconstruction of ``(h_w, z_b, u)`` with the minmod limiter and
Heun's (SSP-RK2) step; the friction of (3) implicitly after each step.  The wall fluxes of both
masses are exactly zero, so the water and sediment volumes are conserved to round-off.  The velocity
follows from ``M u = rho_w h_w u + rho_m m u^3 / g`` (Cardano, one real root; for m = 0,
the desingularised u = q/(rho_w h_w) of Kurganov & Petrova 2007).

Public API: :class:`MobileBed` (the bed material), :func:`sheet_coefficient` (Eq. 4's m),
:func:`log_law_friction` (the depth-dependent C_f),
:func:`solve` (profiles at given times), :class:`Profile`, :func:`front`, :func:`scour_at`,
:func:`surface_at`, and Ritter's fixed-bed solution :func:`ritter_depth` / :func:`ritter_front`
for the checks.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from ..physics.bed_mobility import KARMAN

G = 9.81  # default |g| [m/s^2]
FRONT_THRESHOLD = 1e-3  # the front: where the flow depth h_w + h_s falls to this fraction of h0
_DRY = 1e-9  # a cell whose column mass per area M [kg/m^2] is below this is dry (no waves)


@dataclass(frozen=True)
class MobileBed:
    """The erodible bed: its thickness and grains, and the water over it (Eq. 2-4)."""

    thickness: float  # initial bed thickness b0 above the rigid floor [m]
    grain_density: float  # rho_s [kg/m^3]
    volume_fraction: float  # bed (and sheet) concentration c_b [-]
    friction_angle: float  # phi [deg]
    water_density: float = 1000.0  # rho_w [kg/m^3]

    @property
    def relative_density(self) -> float:
        """s = rho_s / rho_w [-]."""
        return self.grain_density / self.water_density

    @property
    def sheet_density(self) -> float:
        """rho_m = rho_w (1 + (s - 1) c_b), the saturated sheet's (and bed's) density [kg/m^3]."""
        return self.water_density * (1.0 + (self.relative_density - 1.0) * self.volume_fraction)


def sheet_coefficient(c_f: float, bed: MobileBed) -> float:
    """m = C_f / (c_b (s - 1) tan(phi)) of Eq. (4) for the friction coefficient C_f [-]."""
    return c_f / (bed.volume_fraction * (bed.relative_density - 1.0) * math.tan(math.radians(bed.friction_angle)))


@dataclass(frozen=True)
class Profile:
    """The solution at time t on the cell centres x [m]: depths and bed [m], velocity [m/s]."""

    t: float  # time since the release [s]
    x: np.ndarray  # cell centres [m]
    h_w: np.ndarray  # clear-water depth [m]
    z_b: np.ndarray  # bed elevation above the floor [m]
    u: np.ndarray  # depth-averaged velocity [m/s]
    h_s: np.ndarray  # sheet-flow layer thickness m u^2/g [m]

    @property
    def sediment_top(self) -> np.ndarray:
        """z_b + h_s [m]: the top of the sediment, bed and sheet (the volume-equivalent bed of a particle count)."""
        return self.z_b + self.h_s

    @property
    def surface(self) -> np.ndarray:
        """eta = z_b + h_s + h_w [m]: the water surface (the bed's top where dry)."""
        return self.z_b + self.h_s + self.h_w

    @property
    def depth(self) -> np.ndarray:
        """h_w + h_s [m]: the flow depth above the bed."""
        return self.h_w + self.h_s


@dataclass(frozen=True)
class _Physics:
    """The constants of Eq. (1)-(5) for one run."""

    g: float
    m: float
    rho_w: float
    rho_m: float
    h_eps: float  # depth below which the m = 0 velocity is desingularised [m]

    def velocity(self, h_w: np.ndarray, q: np.ndarray) -> np.ndarray:
        """u from the momentum q = M u = rho_w h_w u + rho_m m u^3/g [m/s] (the one real root, Cardano)."""
        b = self.rho_w * h_w
        if self.m == 0.0:
            b_eps = np.maximum(b, self.rho_w * self.h_eps)
            return 2.0 * b * q / (b * b + b_eps * b_eps)
        a = self.rho_m * self.m / self.g
        r, p3 = q / a, b / (3.0 * a)  # u^3 + 3 p3 u = r
        w = np.cbrt(0.5 * np.abs(r) + np.sqrt(0.25 * r * r + p3**3))
        # u = w - p3/w, written without the cancellation: (w^3 - (p3/w)^3) / (w^2 + p3 + (p3/w)^2) = r / (...)
        w2 = np.where(w > 0.0, w * w, 1.0)
        den = np.where(w > 0.0, w2 + p3 + p3 * p3 / w2, 1.0)
        return np.where(w > 0.0, r / den, 0.0)

    def sheet(self, u: np.ndarray) -> np.ndarray:
        """h_s = m u^2 / g, Eq. (4) [m]."""
        return self.m * u * u / self.g

    def column_mass(self, h_w: np.ndarray, h_s: np.ndarray) -> np.ndarray:
        """M = rho_w h_w + rho_m h_s [kg/m^2]."""
        return self.rho_w * h_w + self.rho_m * h_s

    def flux(self, h_w, h_s, M, u) -> np.ndarray:
        """The conservative fluxes of Eq. (1)-(3): (h_w u, h_s u, M u^2 + P), shape (3, n)."""
        P = self.g * (0.5 * self.rho_w * h_w * h_w + self.rho_w * h_w * h_s + 0.5 * self.rho_m * h_s * h_s)
        return np.array([h_w * u, h_s * u, M * u * u + P])

    def wave_speeds(self, h_w: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(slowest, fastest) characteristic speed [m/s]: the outer real roots of the cubic Eq. (5); 0 where dry."""
        h_w = np.maximum(h_w, 0.0)
        h_s = self.sheet(u)
        M = self.column_mass(h_w, h_s)
        A = M + 2.0 * self.rho_m * h_s
        B = u * (M + 3.0 * self.rho_m * h_s)
        C = 3.0 * self.g * M * h_s
        wet = M > _DRY
        A = np.where(wet, A, 1.0)
        # l^3 + a2 l^2 + a1 l + a0 = 0, then l = t - a2/3 with t^3 + p t + q = 0 (three real roots)
        a2 = -(u * A + B) / A
        a1 = -(C - u * B + self.g * self.rho_w * h_w * (h_w + h_s)) / A
        a0 = u * C / A
        p = np.minimum(a1 - a2 * a2 / 3.0, 0.0)
        q = 2.0 * a2**3 / 27.0 - a2 * a1 / 3.0 + a0
        radius = 2.0 * np.sqrt(-p / 3.0)
        distinct = radius**3 > 0.0
        # the roots t_k = radius cos(theta + 2 pi k/3) with cos(3 theta) = -4 q / radius^3 (Viete)
        cos3 = np.where(distinct, -4.0 * q / np.where(distinct, radius**3, 1.0), 1.0)
        theta = np.arccos(np.clip(cos3, -1.0, 1.0)) / 3.0
        centre = -a2 / 3.0
        fast = centre + radius * np.cos(theta)
        slow = centre + radius * np.cos(theta + 2.0 * math.pi / 3.0)
        return np.where(wet, slow, 0.0), np.where(wet, fast, 0.0)


def _minmod(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.where(a * b > 0.0, np.sign(a) * np.minimum(np.abs(a), np.abs(b)), 0.0)


def _with_walls(U: np.ndarray) -> np.ndarray:
    """The state with two mirrored ghost cells at each wall (momentum reversed), shape (3, n + 4)."""
    ghost = np.concatenate([U[:, 1::-1], U, U[:, :-3:-1]], axis=1)
    ghost[2, :2] *= -1.0
    ghost[2, -2:] *= -1.0
    return ghost


def _rate(U: np.ndarray, ph: _Physics, dx: float) -> tuple[np.ndarray, float]:
    """dU/dt of the semi-discrete scheme and the fastest wave speed [m/s] (module docstring, Numerics)."""
    Ug = _with_walls(U)
    u = ph.velocity(Ug[0], Ug[2])
    prim = (Ug[0], Ug[1] - ph.sheet(u), u)  # (h_w, z_b, u) on the cells with ghosts
    right, left = [], []  # each cell's value at its right and left face (cells 1 .. n + 2 of the ghosted row)
    for w in prim:
        s = _minmod(w[1:-1] - w[:-2], w[2:] - w[1:-1])
        right.append(w[1:-1] + 0.5 * s)
        left.append(w[1:-1] - 0.5 * s)
    # the n + 1 interfaces: L = the right face of the cell before, R = the left face of the cell after
    hL, zL, uL = (f[:-1] for f in right)
    hR, zR, uR = (f[1:] for f in left)
    hsL, hsR = ph.sheet(uL), ph.sheet(uR)
    ML, MR = ph.column_mass(hL, hsL), ph.column_mass(hR, hsR)
    UL = np.array([hL, zL + hsL, ML * uL])
    UR = np.array([hR, zR + hsR, MR * uR])
    FL, FR = ph.flux(hL, hsL, ML, uL), ph.flux(hR, hsR, MR, uR)
    # Davis's speeds from the cells either side (with ghosts: cells 1 .. n + 2 of the ghosted row)
    slow, fast = ph.wave_speeds(prim[0][1:-1], u[1:-1])
    SL, SR = np.minimum(slow[:-1], slow[1:]), np.maximum(fast[:-1], fast[1:])
    # a dry neighbour: the front of a rarefaction onto a dry bed runs at u + 2 sqrt(g h_w) (Fraccarollo & Toro 1995)
    SR = np.where(MR <= _DRY, np.maximum(SR, uL + 2.0 * np.sqrt(ph.g * np.maximum(hL, 0.0))), SR)
    SL = np.where(ML <= _DRY, np.minimum(SL, uR - 2.0 * np.sqrt(ph.g * np.maximum(hR, 0.0))), SL)
    SL, SR = np.minimum(SL, 0.0), np.maximum(SR, 0.0)
    spread = SR - SL
    open_ = spread > 0.0
    spread = np.where(open_, spread, 1.0)
    a0 = np.where(open_, (SR * np.abs(SL) - SL * np.abs(SR)) / spread, 0.0)
    a1 = np.where(open_, (np.abs(SR) - np.abs(SL)) / spread, 0.0)
    flux = 0.5 * (FL + FR) - 0.5 * (a0 * (UR - UL) + a1 * (FR - FL))  # HLL
    flux[:2, 0] = flux[:2, -1] = 0.0  # no mass through the walls
    # g M dz_b/dx: across each interface (straight path, split as HLL splits the jump) and inside each cell
    jump = ph.g * 0.5 * (ML + MR) * (zR - zL)
    M_right = ph.column_mass(right[0], ph.sheet(right[2]))
    M_left = ph.column_mass(left[0], ph.sheet(left[2]))
    inside = (ph.g * 0.5 * (M_right + M_left) * (right[1] - left[1]))[1:-1]
    rate = -(flux[:, 1:] - flux[:, :-1]) / dx
    rate[2] -= (0.5 * (1.0 + a1[:-1]) * jump[:-1] + 0.5 * (1.0 - a1[1:]) * jump[1:] + inside) / dx
    if ph.m == 0.0:  # a fixed bed: its shape stays (HLL's numerical flux would smear the steps of a bumpy bed)
        rate[1] = 0.0
    return rate, float(max(-SL.min(), SR.max()))


def log_law_friction(depth: np.ndarray, roughness: float) -> np.ndarray:
    """C_f = tau_b / (rho_w u^2) = (kappa / max(ln(11 h / k_s), 1))^2 [-] of the rough-wall log law over the depth.

    Keulegan (1938): u* = kappa u / ln(11 h / k_s) for the depth-averaged speed u over a bed of Nikuradse
    roughness k_s [m] under a flow h [m] deep; the logarithm is held at 1 or more (h < e k_s / 11, where the
    law has no meaning), as in wcmps's bed-shear law (physics/bed_mobility.py), so C_f <= kappa^2.
    """
    h = np.maximum(np.asarray(depth, float), 1e-300)
    return (KARMAN / np.maximum(np.log(11.0 * h / roughness), 1.0)) ** 2


def _friction(U: np.ndarray, ph: _Physics, c_f: float, roughness: float | None, dt: float) -> None:
    """The bed friction -rho_w C_f u|u| of Eq. (3) over dt, implicitly: q <- q / (1 + dt rho_w C_f |u| / M).

    C_f is ``c_f``, or the log law over the flow depth (:func:`log_law_friction`) where ``roughness`` is given.
    """
    u = ph.velocity(U[0], U[2])
    h_s = ph.sheet(u)
    M = ph.column_mass(U[0], h_s)
    wet = M > _DRY
    if roughness is not None:
        c_f = log_law_friction(U[0] + h_s, roughness)
    U[2] = np.where(wet, U[2] / (1.0 + dt * ph.rho_w * c_f * np.abs(u) / np.where(wet, M, 1.0)), 0.0)


def _profile(t: float, x: np.ndarray, U: np.ndarray, ph: _Physics) -> Profile:
    u = ph.velocity(U[0], U[2])
    h_s = ph.sheet(u)
    return Profile(t=t, x=x, h_w=U[0].copy(), z_b=U[1] - h_s, u=u, h_s=h_s)


def solve(
    h0: float,
    bed: MobileBed,
    m: float,
    times: Iterable[float],
    *,
    x_gate: float,
    domain: tuple[float, float],
    reservoir_start: float | None = None,
    c_f: float = 0.0,
    roughness: float | None = None,
    g: float = G,
    n_cells: int = 1000,
    cfl: float = 0.4,
    bed_offset: Callable[[np.ndarray], np.ndarray] | None = None,
) -> list[Profile]:
    """The dam break of Eq. (1)-(4) between walls at ``domain`` = (x_lo, x_hi) [m], at each of ``times`` [s].

    At t = 0 water h0 [m] deep stands on the bed (thickness ``bed.thickness``) between
    ``reservoir_start`` (default: the left wall) and the dam at ``x_gate``, removed at once; the bed
    downstream is dry (saturated up to its top), everything at rest.  ``m``: Eq. (4)'s sheet
    coefficient (0: a fixed bed, the shallow-water equations, Ritter's problem); ``c_f``: the bed
    friction of Eq. (3) (0: frictionless, self-similar until a wave meets a wall); ``roughness``: k_s [m] of
    the log-law friction :func:`log_law_friction` instead of a constant ``c_f``.  Returns one
    :class:`Profile` per time, in increasing time.  ``bed_offset``: the bed's initial departure from its
    thickness, a function of the cell centres x [m] returning heights [m] (e.g. the bumps of a bed that an
    eroding run left behind, held fixed with ``m = 0``; docs/numerics.md, "What the eroded bed's shape costs
    the front"); None: flat.  Raises ValueError if the bed is scoured down to the floor (the model assumes a bed
    deep enough).
    """
    if h0 <= 0.0 or bed.thickness < 0.0 or m < 0.0 or c_f < 0.0 or n_cells < 4:
        raise ValueError("solve: h0 > 0, bed thickness >= 0, m >= 0, c_f >= 0 and n_cells >= 4 required")
    if roughness is not None and (c_f > 0.0 or not roughness > 0.0):
        raise ValueError("solve: give the friction as c_f or as the log law's roughness > 0, not both")
    x_lo, x_hi = domain
    start = x_lo if reservoir_start is None else reservoir_start
    if not x_lo <= start < x_gate < x_hi:
        raise ValueError(f"solve: need x_lo <= reservoir_start < x_gate < x_hi, got {x_lo}, {start}, {x_gate}, {x_hi}")
    ph = _Physics(g=g, m=m, rho_w=bed.water_density, rho_m=bed.sheet_density, h_eps=1e-6 * h0)
    dx = (x_hi - x_lo) / n_cells
    x = x_lo + (np.arange(n_cells) + 0.5) * dx
    z_b = np.full(n_cells, bed.thickness) + (0.0 if bed_offset is None else np.asarray(bed_offset(x), float))
    U = np.array([np.where((x > start) & (x < x_gate), h0, 0.0), z_b, np.zeros(n_cells)])
    t, out = 0.0, []
    for target in sorted(float(s) for s in times):
        while t < target * (1.0 - 1e-12):
            rate, speed = _rate(U, ph, dx)
            dt = min(cfl * dx / max(speed, 1e-12), target - t)
            U1 = U + dt * rate
            U = 0.5 * (U + U1 + dt * _rate(U1, ph, dx)[0])  # Heun (SSP-RK2)
            if c_f > 0.0 or roughness is not None:
                _friction(U, ph, c_f, roughness, dt)
            t += dt
        p = _profile(target, x, U, ph)
        if p.z_b.min() < 0.0:
            raise ValueError(f"solve: the bed is scoured down to the floor by t = {target:g} s (thicker bed needed)")
        out.append(p)
    return out


def front(p: Profile, x_gate: float, h0: float, threshold: float = FRONT_THRESHOLD) -> float:
    """Distance of the front beyond the dam [m]: the last x where the flow depth h_w + h_s is threshold h0.

    Interpolated linearly between cells.  Over a mobile bed the front is a saturated bore (a shock), and
    its position hardly depends on ``threshold``; over a fixed bed (m = 0) Ritter's depth falls to 0 at
    2 sqrt(g h0) t, and the depth threshold h0 is reached at (2 - 3 sqrt(threshold)) sqrt(g h0) t.
    """
    d, level = p.depth, threshold * h0
    wet = np.flatnonzero(d > level)
    if wet.size == 0:
        return 0.0
    i = wet[-1]
    if i + 1 == d.size:
        return float(p.x[i] - x_gate)
    f = (d[i] - level) / (d[i] - d[i + 1])
    return float(p.x[i] + f * (p.x[i + 1] - p.x[i]) - x_gate)


def _window_mean(p: Profile, values: np.ndarray, x: float, half_width: float) -> float:
    """Mean of ``values`` over [x - half_width, x + half_width] (cells by overlap); the value at x if 0 wide."""
    if half_width <= 0.0:
        return float(np.interp(x, p.x, values))
    dx = p.x[1] - p.x[0]
    overlap = np.clip(np.minimum(p.x + 0.5 * dx, x + half_width) - np.maximum(p.x - 0.5 * dx, x - half_width), 0, None)
    return float(np.sum(overlap * values) / np.sum(overlap))


def scour_at(p: Profile, x: float, bed_thickness: float, half_width: float = 0.0, static_bed: bool = False) -> float:
    """Lowering of the bed at x [m] (mean over x +- half_width): b0 - (z_b + h_s), or b0 - z_b if ``static_bed``.

    The default counts the sheet's grains as bed, as the volume-equivalent bed of a particle count does.
    """
    return bed_thickness - _window_mean(p, p.z_b if static_bed else p.sediment_top, x, half_width)


def surface_at(p: Profile, x: float, bed_thickness: float, half_width: float = 0.0) -> float:
    """Height of the water surface above the initial bed top at x [m] (mean over x +- half_width)."""
    return _window_mean(p, p.surface, x, half_width) - bed_thickness


def ritter_front(t: float, h0: float, g: float = G) -> float:
    """Ritter's front beyond the dam, 2 sqrt(g h0) t [m] (docs/validation.md section 1)."""
    return 2.0 * math.sqrt(g * h0) * t


def ritter_depth(x: np.ndarray, t: float, h0: float, x_gate: float, g: float = G) -> np.ndarray:
    """Ritter's depth (2 c0 - xi)^2 / (9 g) with xi = (x - x_gate)/t, h0 behind the rarefaction, 0 beyond the front."""
    c0 = math.sqrt(g * h0)
    xi = (np.asarray(x, float) - x_gate) / t
    return np.where(xi <= -c0, h0, np.where(xi >= 2.0 * c0, 0.0, (2.0 * c0 - xi) ** 2 / (9.0 * g)))
