"""Force and power budget of a region of one material: which neighbours push or hold it, through which term.

The forces are those of the solver's own term functions
(:func:`~wcmps_cli.integrator.stepper.pressure_gradient_term`,
:func:`~wcmps_cli.integrator.stepper.viscous_term`) evaluated on the neighbour rows
restricted to one kind of neighbour (water, sediment, boundary), so the split is
exact for the sums that are linear in the pairs:

- pressure, per neighbour kind: the plain-form pair sum (model Eq. 9; pair density of
  section 6 in a water-sediment scene); Koshizuka's p_min shift (p_i - p_hat_i)/rho_i, which
  depends on all neighbours at once, is one more line, the difference between the
  run's min form and the plain form over all neighbours (with the gradient correction of model M12, which
  depends on all neighbours too, that line holds it as well);
- pressure over all neighbours at once, plain form: the sum the per-kind lines make up, except at a smooth phase
  interface, whose rows renormalise their same-phase pairs along the interface by a moment of the whole row
  (:func:`~wcmps_cli.physics.multiphase.pressure_pair_sums`): there the per-kind lines do not add up to it
  (Fraccarollo & Capart at 5 mm, the water at 0.5 s: 50.8 N/m in the lines, 44.5 N/m over all neighbours);
- viscous, per neighbour kind: the explicit direct (Eq. 21) or uniform term with the
  rheology's mu_eff (the implicit step's own force is the same operator at u*);
- elastic, per neighbour kind (elastic materials, model S1): the MPS divergence of the stress;
- the interphase drag (model E6, with ``erosion.drag``), over all neighbours (a grain's drag rate is that of its
  whole row);
- the bed-shear wall function (model E5, with ``erosion.bed_shear``): -tau_b dl on the water particle and +tau_b dl
  on the free surface grain of each strip's pair, for those in the region (the run's own stresses of its last
  step).  Before this line (session 17) a region's budget left it out, and with it the largest force on the water
  over an eroding bed; the run's own momentum budget (summary.json ``momentum``) has every term.

Each is summed as m_i a_i over the region [N per metre of width], and as its power m_i a_i . u_i [W/m]: where
the region's kinetic energy goes, term by term and neighbour by neighbour (a term's power summed over every
neighbour kind, for the pressure its all-neighbours line plus the shift line, is its share of dKE/dt at the
checkpoint, up to the step's splitting).  The viscous power of a
material's own pairs over the whole material is <= 0 (a Laplacian or symmetric stress pair only dissipates).
"""

from __future__ import annotations

import numpy as np

from ..codes import N_MATERIAL_KINDS, Kind, PressureGradient, ViscousTerm
from ..integrator import stepper
from ..physics.elasticity import add_elastic_stress_acceleration

GROUPS = ("water", "sediment", "boundary")


def _rows_of(wk, kind: np.ndarray, group: str):
    """A workspace whose neighbour rows hold only the neighbours of ``group``."""
    nbr, count = wk.nbr, wk.nbr_count
    out = np.zeros_like(nbr)
    cnt = np.zeros_like(count)
    want = {
        "water": lambda k: k == Kind.FLUID,
        "sediment": lambda k: k == Kind.SEDIMENT,
        "boundary": lambda k: k >= N_MATERIAL_KINDS,
    }[group]
    for i in range(nbr.shape[0]):
        row = nbr[i, : count[i]]
        keep = row[want(kind[row])]
        out[i, : keep.size] = keep
        cnt[i] = keep.size
    return wk._replace(nbr=out, nbr_count=cnt, acc=np.zeros_like(wk.acc))


def force_budget(sim, region: np.ndarray) -> dict[tuple[str, str], np.ndarray]:
    """{(term, neighbour kind): (Fx [N/m], Fy [N/m], power [W/m])} on the material particles ``region`` (indices)
    of ``sim`` now.

    ``sim`` must have taken a step since its rows were built (its pressure, mu_eff and rows are used).
    """
    s, prm, plan = sim.state, sim.prm, sim.plan
    n_mat, n_press = s.n_material, s.n_pressure
    mass = prm.eos.rho0[s.phase[region]] * prm.lattice.dl**2
    visc_plan = plan._replace(elastic=False)  # the elastic stress is its own line, and is not evolved here
    if plan.viscous == ViscousTerm.IMPLICIT:
        visc_plan = visc_plan._replace(viscous=ViscousTerm.DIRECT)
    plain = plan._replace(pressure_gradient=int(PressureGradient.PLAIN), gradient_correction=False)
    g = prm.forces

    def total(term_plan, wk, term):
        if term == "pressure":
            stepper.pressure_gradient_term(term_plan, s.p, s.x, s.kind, s.phase, n_mat, False, prm, wk)
        elif term == "drag":
            wk.acc[:] = 0.0
            stepper.drag_term(s.x, s.v, s.kind, s.phase, n_mat, prm, wk)
        elif term == "viscous":
            stepper.viscous_term(
                term_plan, s.v, s.x, s.stress, s.kind, s.phase, n_mat, n_press, sim.clock.dt, g.gx, g.gy, prm, wk
            )
        else:  # the divergence of the elastic stress as it stands (not evolved)
            rh, lat = prm.rheology, prm.lattice
            add_elastic_stress_acceleration(
                s.stress, s.x, s.kind, s.phase, rh.shear_modulus, prm.eos.rho0, wk.nbr, wk.nbr_count, n_mat,
                lat.re, lat.kernel, prm.grid.period, lat.n0, lat.dim, wk.corr, wk.acc,
            )  # fmt: skip
        ma = mass[:, None] * wk.acc[region]
        return np.array([*ma.sum(axis=0), (ma * s.v[region]).sum()])

    out = {}
    for group in GROUPS:
        wk = _rows_of(sim.wk, s.kind, group)
        out["pressure", group] = total(plain, wk, "pressure")
        out["viscous", group] = total(visc_plan, wk, "viscous")
        if plan.elastic:
            out["elastic", group] = total(plan, wk._replace(acc=np.zeros_like(wk.acc)), "elastic")
    full = sim.wk._replace(acc=np.zeros_like(sim.wk.acc))  # the pressure terms overwrite acc: one copy serves both
    out["pressure", "all (plain)"] = total(plain, full, "pressure")
    shift = "p_min shift+corr." if plan.gradient_correction else "p_min shift"
    out["pressure", shift] = total(plan, full, "pressure") - out["pressure", "all (plain)"]
    if plan.interphase_drag:
        out["drag", "all"] = total(plan, full, "drag")
    if plan.erosion and plan.bed_shear:
        out["bed shear", "wall function"] = _bed_shear(sim, region)
    return out


def _bed_shear(sim, region: np.ndarray) -> np.ndarray:
    """(Fx, Fy, power) of the wall function E5 on the particles ``region``: each strip's pair (water, surface grain)
    takes -tau_b dl and +tau_b dl (the grain's only if it is free) [N/m, W/m]."""
    wk, v, dl = sim.wk, sim.state.v, sim.prm.lattice.dl
    inside = np.zeros(sim.state.n, bool)
    inside[region] = True
    f = np.zeros(3)
    for (jw, jb), tau in zip(wk.strip_pair, wk.strip_shear):
        if jw < 0:
            continue
        for j, sign in ((jw, -1.0), (jb, 1.0)):
            if inside[j] and not (sign > 0 and wk.held[j]):
                fx, fy = sign * tau[0] * dl, sign * tau[1] * dl
                f += (fx, fy, fx * v[j, 0] + fy * v[j, 1])
    return f
