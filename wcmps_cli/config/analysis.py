"""Pydantic models of a case's ``analysis`` section: one per benchmark, chosen by ``kind``.

Each model's ``kind`` literal names the probe that analyses the run (the ``kind`` class
attribute of the probe in ``wcmps_cli/analysis/benchmarks/``).  A new benchmark adds its
model here and to the :data:`Analysis` union.  Like every case model, these forbid
unknown keys and are frozen; units are SI and stated in each field's description.

A field that describes the scene (a column's size, a water depth, the gate's position) may be
left out: the probe reads it from the geometry.  Given, it is checked against the geometry:
where they differ (beyond 1 % or dl/2) ``wcmps validate`` warns and the run uses the
geometry's value (``wcmps_cli/analysis/applicability.py``).
"""

from __future__ import annotations

import typing
from typing import Annotated, Literal

from pydantic import Field, field_validator

from .base import Strict, Vec2


class HydrostaticAnalysis(Strict):
    """Water at rest: pressure against rho g (H - y), spurious velocity (docs/validation.md section 2)."""

    kind: Literal["hydrostatic"] = "hydrostatic"
    settle_time: float = Field(gt=0.0, description="metrics are averaged over samples with t >= settle_time [s]")


class DamBreakAnalysis(Strict):
    """Water column collapse: surge front and residual height against Martin & Moyce (1952) and Koshizuka & Oka
    (1996) for a column with n^2 = H0/a = 2, the front against Ritter's for any column."""

    kind: Literal["dam_break"] = "dam_break"
    column_width: float | None = Field(
        None, gt=0.0, description="initial column width a [m] (Martin & Moyce's a); default: the water block's width"
    )
    column_height: float | None = Field(
        None, gt=0.0, description="initial column height H0 = n^2 a [m]; default: the water block's height"
    )


class BinghamPoiseuilleAnalysis(Strict):
    """Steady plane Poiseuille flow of a Bingham material: u(y) and plug width against docs/validation.md section 2.

    The channel walls are the domain's bottom and top faces (y = lo, hi), so h is half the
    domain height; the driving force per unit mass is gravity[0]. Only particles with
    ``x_lo <= x <= x_hi`` (the middle of a long channel) are compared.
    """

    kind: Literal["bingham_poiseuille"] = "bingham_poiseuille"
    x_lo: float = Field(description="left end of the analysed section [m]")
    x_hi: float = Field(description="right end of the analysed section [m]")


class GranularCollapseAnalysis(Strict):
    """Dry granular column collapse: profiles, front, height, runout vs the scaling laws."""

    kind: Literal["granular_collapse"] = "granular_collapse"
    column_length: float | None = Field(
        None, gt=0.0, description="initial column length L_i from the back wall [m]; default: the block's width"
    )
    column_height: float | None = Field(
        None, gt=0.0, description="initial column height H_i [m]; default: the block's height"
    )
    profile_times: list[float] = Field(
        default_factory=lambda: [1.0, 2.0, 3.0],
        description="times of the h(x) snapshots in units of Tc = sqrt(H_i/g) [-]",
    )


class TwoLayerRestAnalysis(Strict):
    """Saturated sediment under still water: pressure against the two-layer hydrostatic profile, spurious velocity.

    The reference is p(y) = rho_w g (H - y) above the interface y_b and
    rho_w g (H - y_b) + rho_b g (y_b - y) below it (continuous at y_b); H and y_b are the
    tops of the material blocks, rho_w and rho_b the densities of the fluid and sediment.
    """

    kind: Literal["two_layer_rest"] = "two_layer_rest"
    settle_time: float = Field(gt=0.0, description="metrics are taken over samples with t >= settle_time [s]")


class ErosionalDamBreakAnalysis(Strict):
    """Dam break over a mobile bed (Fraccarollo & Capart 2002): water surface and bed profiles, front, scour.

    The reference band is the dam break of Fraccarollo & Capart's two-layer (sheet-flow) shallow-water
    model (``wcmps_cli/analysis/mobile_bed_riemann.py``) for the scene's water depth, bed thickness and bed
    material (grain density, volume fraction, friction angle), at the two sheet coefficients
    m = C_f / (c_b (s - 1) tan(phi)) of ``reference_bed_friction``.
    """

    kind: Literal["erosional_dam_break"] = "erosional_dam_break"
    gate_x: float | None = Field(None, description="x of the dam (gate face) [m]; default: geometry.gate.x")
    water_depth: float | None = Field(
        None,
        gt=0.0,
        description="initial water depth h0 above the bed in the reservoir [m]; default: the reservoir block's top "
        "above the bed's",
    )
    bed_thickness: float | None = Field(
        None,
        gt=0.0,
        description="initial bed thickness [m]; default: the top of the sediment blocks above the floor (0: no bed)",
    )
    profile_times: list[float] = Field(
        default_factory=lambda: [0.25, 0.5, 0.75, 1.0], description="times of the profile snapshots [s]"
    )
    reference_bed_friction: Vec2 = Field(
        default_factory=lambda: [0.005, 0.02],
        description="bed friction coefficients C_f [-] of the two ends of the reference band: each end is the "
        "two-layer model with the sheet coefficient m = C_f / (c_b (s - 1) tan(phi)) (c_b, s = rho_s/rho_w and phi "
        "those of the bed material)",
    )
    reference_friction_in_momentum: bool = Field(
        False,
        description="resist the reference flow by the bed shear rho_w C_f u|u| of each end (the band then changes "
        "in time); false: the frictionless, self-similar solution",
    )
    reference_bed_shear_law: bool = Field(
        True,
        description="also score the run against the two-layer band resisted in its momentum by the bed's own "
        "bed-shear law (erosion.bed_shear with the depth-averaged log law: C_f = (kappa / ln(11 h / k_s))^2 over "
        "the flow depth h, k_s the bed's roughness), the metrics *_log_law_reference_*: the band the case's own "
        "physics should reach, beside the frictionless one the experiment's self-similar wave is compared with",
    )
    reference_cells: int = Field(
        500, ge=50, description="cells of the reference's finite-volume grid over the domain's length [-]"
    )

    @field_validator("reference_bed_friction")
    @classmethod
    def _friction_range(cls, v: list[float]) -> list[float]:
        if not 0.0 < v[0] <= v[1]:
            raise ValueError("reference_bed_friction: need 0 < C_f low <= C_f high")
        return v


class GranularHeapAnalysis(Strict):
    """A granular heap left alone: does it stay at rest (below its friction angle) or relax to it (above)?

    Displacements are measured from the positions at ``settle_time`` (the elastic and acoustic
    settling of a weakly compressible pile under its weight is not creep); the slope is fitted to
    the free surface between ``slope_band`` fractions of the heap's height.
    """

    kind: Literal["granular_heap"] = "granular_heap"
    settle_time: float = Field(0.0, ge=0.0, description="displacements are measured from the state at this time [s]")
    slope_band: Vec2 = Field(
        default_factory=lambda: [0.2, 0.8],
        description="the slope is fitted where the surface height is between these fractions of its maximum [-]",
    )
    friction_angle: float | None = Field(
        None,
        gt=0.0,
        lt=90.0,
        description="reference angle of the material [deg]; default: its friction angle (Herschel-Bulkley) "
        "or atan(mu_s) (mu(I)); a value more than 1 % from the material's own is a warning and the material's is used",
    )


class SheetFlowTransportAnalysis(Strict):
    """Steady transport over a mobile bed in a periodic channel: the sediment flux against Meyer-Peter & Mueller
    (1948) and Wong & Parker (2006), the sheet thickness against Sumer et al. (1996) (docs/validation.md)."""

    kind: Literal["sheet_flow_transport"] = "sheet_flow_transport"
    average_from: float | None = Field(
        None,
        ge=0.0,
        description="fluxes and profiles are averaged over samples with t >= this [s]; default: the "
        "last third of the run",
    )
    mobile_fraction: float = Field(
        0.1,
        gt=0.0,
        lt=1.0,
        description="the sheet (mobile layer) is the sediment whose time-averaged speed exceeds this fraction of the "
        "surface grains' [-]",
    )


Analysis = Annotated[
    HydrostaticAnalysis
    | DamBreakAnalysis
    | BinghamPoiseuilleAnalysis
    | GranularCollapseAnalysis
    | TwoLayerRestAnalysis
    | ErosionalDamBreakAnalysis
    | GranularHeapAnalysis
    | SheetFlowTransportAnalysis,
    Field(discriminator="kind"),
]


# kind -> model, for the probe registry's check that every probe answers a config kind
ANALYSIS_MODELS: dict[str, type[Strict]] = {
    m.model_fields["kind"].default: m for m in typing.get_args(typing.get_args(Analysis)[0])
}
