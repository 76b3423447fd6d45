"""The step plan: which terms a WC-MPS step runs, and in which form, decided once from the case.

:func:`build_plan` reads the case (and the scene, for the gate) and returns a
:class:`StepPlan` of integer codes (:mod:`~wcmps_cli.codes`).  The compiled step
(:func:`~wcmps_cli.integrator.stepper.advance`) is the fixed list of terms of
model section 7; each term reads its entry of the plan to pick its kernel, so
a scene runs only the physics it needs.  :func:`describe` is the same plan in
words: it is logged at the start of a run and stored in ``summary.json``.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..codes import (
    ArtificialViscosity,
    EffectivePressure,
    Kind,
    PorePressure,
    PressureGradient,
    ViscousTerm,
    WallVelocity,
    from_name,
)
from ..config.models import Case, HerschelBulkley, MuI
from ..params import (
    Params,
    artificial_viscosity_alpha,
    artificial_viscosity_form,
    asks_grain_share,
    from_case,
    has_newtonian_fluid,
    hydrostatic_smoothing,
    is_viscoplastic,
    surface_pressure_phases,
)
from ..state import ParticleState

# viscous_integration: auto picks the implicit step when the explicit viscous limit would be this many
# times below the CFL step.  Measured on the dry collapse (dl = 5 mm, paper's beads; docs/numerics.md):
# at a ratio of 1.9 the explicit run is as fast (1.32 against 1.44 s), at 19 the implicit one is 6 times
# faster, at 3.9 (dl = 2.5 mm) twice as fast; the pipe flow and the erosional case are in the same section.
AUTO_IMPLICIT_RATIO = 3.0


class StepPlan(NamedTuple):
    """Terms of a step and their forms (ints of the enums in :mod:`~wcmps_cli.codes`)."""

    gate: bool  # the gate rows move (until the gate has cleared the material)
    wall_velocity: int  # WallVelocity seen by the viscous terms
    rheology: bool  # strain rate, effective pressure and mu_eff every step (model section 7 steps 2-3)
    effective_pressure: int  # EffectivePressure in the yield stress
    pore_pressure: int  # PorePressure removed from the dynamic p' of submerged grains
    viscous: int  # ViscousTerm
    elastic: bool  # some material is an elastic solid below yield: its stress evolves and acts (model S1)
    grain_share: bool  # an elastic sediment's skeleton takes only the grains' share p'/p of the compression (S1d)
    multiphase: bool  # several reference densities: smoothed EOS density, pair-density gradient, pore split
    pressure_gradient: int  # PressureGradient form
    collisions: bool  # inelastic collisions of close particles
    erosion: bool  # a rigid bed eroded at its surface: resting bed grains are held (model section 6, E1-E4)
    bed_shear: bool  # the log-law bed shear stress acts between the water and the bed surface (E5)
    artificial_viscosity: int  # ArtificialViscosity: where alpha c0 dl acts
    smooth_interface: bool = False  # pressure and collisions across phases along the interface normal only
    shifting: bool = False  # Fickian particle shifting of the Newtonian fluids (model M8)
    continuity_density: bool = False  # the material rows' number density carried by its rate, with diffusion (M9)
    surface_pressure: bool = False  # free-surface particles carry the weight of the layer above them (M10)
    wall_pressure_from_material: bool = False  # wall rows' pressure from the material next to them (M11)
    gradient_correction: bool = False  # the pressure gradient corrected by the kernel's second moment (M12)
    interphase_drag: bool = False  # the water drags the grains in suspension (E6)
    bed_load: bool = False  # the bed carries a sub-grid bed load between its strips (E7)
    suspension: bool = False  # the grains the water sets free flow as a dense suspension (E8)


def build_plan(case: Case, state: ParticleState | None = None, prm: Params | None = None) -> StepPlan:
    """The plan of ``case``; the gate term runs only while ``state`` (if given) still holds gate particles.

    ``prm``: the case's params, if already derived (``viscous_integration: auto`` needs them).
    """
    num = case.numerics
    mats = list(case.materials.values())
    alpha = artificial_viscosity_alpha(case)
    art = from_name(ArtificialViscosity, artificial_viscosity_form(case)) if alpha > 0 else 0
    if viscous_integration(case, prm)[0] == "implicit":
        viscous = ViscousTerm.IMPLICIT
    elif is_viscoplastic(case) or art == ArtificialViscosity.CORRECTED:  # the corrected form needs grad(u)
        viscous = ViscousTerm.INDIRECT if num.stress_divergence == "indirect" else ViscousTerm.DIRECT
    elif mats[0].rheology.viscosity > 0 or art == ArtificialViscosity.LAPLACIAN:
        viscous = ViscousTerm.UNIFORM
    else:
        viscous = ViscousTerm.NONE
    return StepPlan(
        gate=case.geometry.gate is not None
        and (state is None or bool(np.isin(state.kind, (Kind.GATE, Kind.GATE_GHOST)).any())),
        wall_velocity=int(from_name(WallVelocity, case.geometry.walls.slip)),
        rheology=viscous >= ViscousTerm.DIRECT,
        effective_pressure=int(_effective_pressure(mats)),
        pore_pressure=int(_pore_pressure(mats)),
        viscous=int(viscous),
        elastic=any(getattr(m.rheology, "elasticity", None) is not None for m in mats),
        multiphase=len({m.density for m in mats}) > 1,
        grain_share=_grain_share_applies(mats),
        pressure_gradient=int(from_name(PressureGradient, num.pressure_gradient)),
        collisions=num.collision.enabled,
        erosion=bool(_eroding(mats)),
        bed_shear=any(m.erosion.bed_shear for m in _eroding(mats)),
        artificial_viscosity=int(art),
        smooth_interface=len({m.density for m in mats}) > 1
        and (num.phase_interface == "smooth" or (num.phase_interface == "auto" and bool(_eroding(mats)))),
        shifting=num.particle_shifting.enabled and any(m.rheology.model == "newtonian" for m in mats),
        continuity_density=num.density == "continuity",
        surface_pressure=bool(surface_pressure_phases(case).any()),
        wall_pressure_from_material=num.wall_pressure == "material",
        gradient_correction=gradient_correction(case),
        interphase_drag=any(m.erosion.drag != "none" for m in _eroding(mats)),
        bed_load=any(m.erosion.bed_load != "none" for m in _eroding(mats)),
        suspension=any(m.erosion.mobile_rheology == "suspension" for m in _eroding(mats)),
    )


def gradient_correction(case: Case) -> bool:
    """``numerics.gradient_correction`` with ``auto`` resolved: on in a scene with a Newtonian fluid (model M12).

    Measured in docs/numerics.md ("The pressure gradient in a sheared arrangement"): with water it takes the
    hydrostatic push out of sheared water (the transport channel's water steady instead of braked by 35 % in 4 s,
    the Martin & Moyce front and height closer); in the granular cases it lets the steep heaps run 1-1.3 deg further
    past their angle (the beads' at dl = 5 mm 3.8 deg, outside the 3 deg bound), so they keep the plain MPS form.
    """
    flag = case.numerics.gradient_correction
    if flag != "auto":
        return bool(flag)
    return has_newtonian_fluid(case)


def viscous_limit_ratio(prm: Params) -> float:
    """How far below the CFL step C dl/c the explicit viscous limit C_v dl^2/nu_max of the materials at rest
    falls [-] (nu_max: :func:`~wcmps_cli.params.rest_viscosity_bound`)."""
    ts, dl = prm.time_step, prm.lattice.dl
    return (ts.cfl * dl / ts.wave_speed) / (ts.viscous_cfl * dl * dl / prm.viscosity.nu_max)


def _stiffness(case: Case, prm: Params | None) -> float:
    """:func:`viscous_limit_ratio` of a viscoplastic case, 0 for one Newtonian viscosity (its limit rarely binds)."""
    return viscous_limit_ratio(prm or from_case(case)) if is_viscoplastic(case) else 0.0


def viscous_integration(case: Case, prm: Params | None = None) -> tuple[str, str]:
    """("explicit" | "implicit", why): ``numerics.viscous_integration`` with ``auto`` resolved.

    ``auto`` takes the implicit step when :func:`viscous_limit_ratio` exceeds :data:`AUTO_IMPLICIT_RATIO`
    and the viscous operator is symmetric (``Numerics.implicit_form_ok``), as the implicit step needs.
    ``prm``: the case's params, if already derived.
    """
    num = case.numerics
    if num.viscous_integration != "auto":
        return num.viscous_integration, "as set"
    if not is_viscoplastic(case):
        return "explicit", "auto: one Newtonian viscosity (its limit is known and rarely binds)"
    if _eroding(case.materials.values()):
        return "explicit", "auto: the resting bed is held out of the viscous limit (erosion)"
    ratio = _stiffness(case, prm)
    limit = f"the explicit viscous limit at rest is {ratio:.3g} times below the CFL step"
    if ratio <= AUTO_IMPLICIT_RATIO:
        return "explicit", f"auto: {limit} (implicit above {AUTO_IMPLICIT_RATIO:g})"
    if not num.implicit_form_ok:
        return "explicit", f"auto: {limit}, but the implicit step needs stress_divergence: direct and a symmetric mean"
    return "implicit", f"auto: {limit}"


def _eroding(mats) -> list:
    """The materials with an eroding bed (``Material.erosion``, model E1-E5)."""
    return [m for m in mats if m.erosion is not None]


def _grain_share_applies(mats) -> bool:
    """Some elastic material asks for the grains' share (model S1d) and the pore water is taken out of a dynamic
    p' (several phases, dynamic effective pressure); otherwise p' is the mixture's pressure and the share is 1."""
    return (
        any(asks_grain_share(m) for m in mats)
        and len({m.density for m in mats}) > 1
        and _effective_pressure(mats) == EffectivePressure.DYNAMIC
    )


def _effective_pressure(mats) -> EffectivePressure:
    """NONE without frictional materials, else the (single) p' model they name (model Eq. 19-20)."""
    modes = set()
    for m in mats:
        r = m.rheology
        if isinstance(r, HerschelBulkley) and r.yield_stress.friction_angle > 0.0:
            modes.add(r.yield_stress.effective_pressure)
        elif isinstance(r, MuI):
            modes.add(r.effective_pressure)
    if len(modes) > 1:
        raise ValueError("materials: frictional materials must share one yield_stress.effective_pressure model")
    if not modes:
        return EffectivePressure.NONE
    return from_name(EffectivePressure, modes.pop())


def _pore_pressure(mats) -> PorePressure:
    """The pore-pressure model of the sediments (one for all; MATERIAL_COLUMN without one)."""
    modes = {
        m.rheology.pore_pressure if isinstance(m.rheology, MuI) else m.rheology.yield_stress.pore_pressure
        for m in mats
        if isinstance(m.rheology, (HerschelBulkley, MuI)) and m.kind == "sediment"
    }
    if len(modes) > 1:
        raise ValueError("materials: sediments must share one pore_pressure model")
    return from_name(PorePressure, modes.pop()) if modes else PorePressure.MATERIAL_COLUMN


def _theta_method(theta: float) -> str:
    if theta == 1.0:
        return "backward Euler"
    if theta == 0.5:
        return "Crank-Nicolson"
    return f"theta method (theta = {theta:g})"


def describe(plan: StepPlan, theta: float = 1.0) -> list[dict[str, str]]:
    """The step as the ordered list of its terms: ``[{"term": ..., "form": ...}, ...]`` (model section 7).

    ``theta``: the implicit viscous step's weight of the new velocity (``Params.implicit.theta``).
    """
    wall = WallVelocity(plan.wall_velocity).name.lower()
    steps = [("neighbours", "cell-list Verlet rows, rebuilt when a particle has moved half the skin")]
    if plan.erosion:
        steps.append(
            (
                "bed mobility",
                "Shields number of each strip's bed surface (log law); grains below the mobile layer or under a "
                "sub-critical flow rest once slow: held, out of the viscous limit (E1-E4)",
            )
        )
    if plan.bed_shear:
        steps.append(
            (
                "bed shear",
                "log-law tau_b between each strip's lowest water particle and surface grain, the water's whole shear "
                "on the held bed (E5)",
            )
        )
    if plan.interphase_drag:
        steps.append(
            (
                "interphase drag",
                "Di Felice's beta (u_w - u_s) on the grains in suspension, between water-grain pairs (E6)",
            )
        )
    if plan.bed_load:
        steps.append(
            (
                "bed load",
                "Exner balance of a transport law's flux between strips, which moves each strip's column of held "
                "grains up or down as a whole (E7)",
            )
        )
    if plan.suspension:
        steps.append(
            (
                "suspension",
                "the free grains: their row's share f in the mobile layer flows, no yield stress, "
                "Krieger-Dougherty viscosity / f^2 (E8)",
            )
        )
    if plan.gate:
        steps.append(("gate", "lifted at its speed; removed once it clears the material"))
    if plan.wall_velocity == WallVelocity.NO_SLIP_FACE:
        steps.append(("wall velocity", "no-slip on the wall face (boundary rows continue u through 0)"))
    if plan.rheology:
        peff = EffectivePressure(plan.effective_pressure).name.lower()
        pore = (
            "the water above the bed"
            if plan.pore_pressure == PorePressure.WATER_ABOVE
            else "the hydrostatic column of material above"
        )
        split = f", minus the pore water ({pore})" if plan.multiphase and peff == "dynamic" else ""
        steps.append(("rheology", f"strain rate; effective pressure {peff}{split}; yield stress; mu_eff"))
    steps.append(
        (
            "time step",
            "CFL"
            + (
                " and viscous limit"
                if plan.viscous in (ViscousTerm.UNIFORM, ViscousTerm.DIRECT, ViscousTerm.INDIRECT)
                else ""
            ),
        )
    )
    laplacian_av = " + artificial viscosity" if plan.artificial_viscosity == ArtificialViscosity.LAPLACIAN else ""
    viscous = {
        ViscousTerm.NONE: None,
        ViscousTerm.UNIFORM: "uniform Newtonian Laplacian" + laplacian_av,
        ViscousTerm.DIRECT: "direct div(tau) with mu_ij (Eq. 21), explicit",
        ViscousTerm.INDIRECT: "indirect div(2 mu E) (Eq. 22-23), explicit",
        ViscousTerm.IMPLICIT: f"direct div(tau) with mu_ij (Eq. 21), {_theta_method(theta)}, PCG",
    }[ViscousTerm(plan.viscous)]
    if viscous:
        mixed = plan.artificial_viscosity == ArtificialViscosity.MIXED
        fluids = " + artificial viscosity in the fluids" if mixed else ""
        steps.append(("viscous", f"{viscous}{fluids}; walls {wall}"))
    if plan.artificial_viscosity >= ArtificialViscosity.CORRECTED:
        where = " in the non-Newtonian materials" if plan.artificial_viscosity == ArtificialViscosity.MIXED else ""
        steps.append(
            (
                "artificial viscosity",
                f"alpha c0 dl Laplacian of u minus its quadratic reconstruction (damps noise only){where}",
            )
        )
    if plan.elastic:
        share = "; the skeleton's G scaled by the grains' share p'/p (S1d)" if plan.grain_share else ""
        steps.append(("elastic stress", f"Jaumann-rate Hooke update, radial return onto tau_y; MPS div(s){share}"))
    steps.append(("prediction", "u* = u + dt (a_visc + g), r* = r + dt u*"))
    density = "n* and Tait pressure" + (" with smoothed reference density <rho>" if plan.multiphase else "")
    if plan.continuity_density:
        density = "n* = n + dt Dn/Dt with density diffusion (wall rows: summation), Tait pressure"
    if plan.surface_pressure:
        density += "; free-surface rows: the weight of the layer dl/2 above them (M10)"
    steps.append(("density and EOS", density))
    if plan.wall_pressure_from_material:
        steps.append(("wall pressure", "kernel mean of the material's pressure, carried hydrostatically (M11)"))
    steps.append(("ghost pressure", "wall pressure continued hydrostatically"))
    if plan.artificial_viscosity == ArtificialViscosity.BULK:
        steps.append(
            ("bulk viscosity", "q = -alpha rho c0 dl div u* at r*, its force the adjoint of div u (dissipative)")
        )
    grad = PressureGradient(plan.pressure_gradient).name.lower()
    pair = ", pair density rho_ij" if plan.multiphase else ""
    normal = ", along the interface normal across phases" if plan.smooth_interface else ""
    corrected = ", corrected by the kernel's second moment (M12)" if plan.gradient_correction else ""
    steps.append(("pressure gradient", f"{grad} form{pair}{normal}{corrected}"))
    steps.append(("correction", "u += dt a_p, r += dt^2 a_p"))
    if plan.continuity_density:
        steps.append(("density update", "n += dt Dn/Dt of the correction's displacement; p = Tait(n)"))
    if plan.collisions:
        normal = "; across phases along the interface normal" if plan.smooth_interface else ""
        steps.append(("collisions", f"inelastic, between particles closer than the collision distance{normal}"))
    if plan.shifting:
        steps.append(
            ("particle shifting", "Newtonian fluids: r -= A re (c0/10) dt grad C, along the free surface there")
        )
    return [{"term": t, "form": f} for t, f in steps]


def as_codes(plan: StepPlan) -> dict[str, str | bool]:
    """The plan with each code spelt as its enum member's name (for summary.json)."""
    names = {
        "pore_pressure": PorePressure,
        "wall_velocity": WallVelocity,
        "effective_pressure": EffectivePressure,
        "viscous": ViscousTerm,
        "pressure_gradient": PressureGradient,
        "artificial_viscosity": ArtificialViscosity,
    }
    return {k: (names[k](v).name.lower() if k in names else bool(v)) for k, v in plan._asdict().items()}


def model_notes(case: Case, prm: Params | None = None) -> list[str]:
    """Warnings about model choices a user may not have meant (logged at the start of a run).

    ``prm``: the case's params, if already derived.
    """
    notes = []
    num = case.numerics
    if num.viscous_integration == "auto":
        choice, why = viscous_integration(case, prm)
        notes.append(f"numerics.viscous_integration: {choice} ({why})")
    elif num.viscous_integration == "explicit" and num.implicit_form_ok:
        ratio = _stiffness(case, prm)
        if ratio > AUTO_IMPLICIT_RATIO:
            notes.append(
                f"numerics.viscous_integration: explicit, and the viscous limit at rest is {ratio:.3g} times below "
                "the CFL step; implicit (or auto) takes up to that many times fewer steps (model M5)"
            )
    dynamic = _effective_pressure(case.materials.values()) == EffectivePressure.DYNAMIC
    if num.effective_pressure_smoothing == "auto" and dynamic and hydrostatic_smoothing(case):
        notes.append(
            "numerics.effective_pressure_smoothing: hydrostatic (auto, a scene without a Newtonian fluid): the dynamic "
            "p' of Eq. 20 over material neighbours carried along rho g; kernel is the paper's form"
        )
    for name, m in case.materials.items():
        r = m.rheology
        frictional = (isinstance(r, HerschelBulkley) and r.yield_stress.friction_angle > 0) or isinstance(r, MuI)
        if frictional and r.elasticity is None:
            notes.append(
                f"materials.{name}: below yield it is a viscous fluid of viscosity up to mu_max = {r.mu_max:g} Pa s "
                "and creeps at tau/mu_max; add rheology.elasticity: {} to make it an elastic solid that holds "
                "still (model S1)"
            )
        cohesion = r.yield_stress.cohesion if isinstance(r, HerschelBulkley) else getattr(r, "cohesion", 0.0)
        if frictional and r.elasticity is not None and cohesion > 0:
            notes.append(
                f"materials.{name}: an elastic solid with cohesion ({cohesion:g} Pa) can carry tension, and the "
                "particle method then clumps (tensile instability; no artificial stress is applied): a dam break "
                "on such a bed with cohesion 1e5 Pa stops on the density guard within 0.04 s at dl = 12.5 mm"
            )
    return notes
