# The source paper's three comparisons on the dry collapse (Jafari Nodoushan et al. 2016, model section 8):
# dynamic against static effective pressure, harmonic against own interaction viscosity, direct against
# indirect stress divergence, each one change away from the paper's model (regularised Herschel-Bulkley,
# mu0 = 1.5 Pa s, m = 50 s, mu_max = 100 Pa s), and the first two again on the shipped model (mu(I) with an
# elastic solid below yield, model S1-S2; its stress divergence is the elastic stress, so direct/indirect
# only concerns the small rate-dependent part).
# No digitised Lajeunesse profiles exist in our reference data: the comparison is against the scaling laws
# (R = 1.8 a Lajeunesse 2005, 1.2 a Lube 2005; H_f = H_i for a < 0.7).
# Run: wcmps study cases/studies/collapse_variants.yaml --out runs/collapse_variants   (~4-6 min on 2 cores)
study: collapse_variants
description: >
  The Lajeunesse collapse (a = 0.6, dl = 2.5 mm) with the paper's model and one of its choices changed at a time,
  then the effective pressure and the viscosity mean changed on the shipped mu(I) elastic model.
# Pinned to the spacing and the p' smoothing its figures were measured with (session 19 moved the case to
# dl = 1.25 mm and dry scenes to the hydrostatic smoothing of Eq. 20).
set: [numerics.dl=0.0025, numerics.effective_pressure_smoothing=kernel]
base: ../granular_collapse_lajeunesse2005.yaml
variants:
  - name: paper
    label: paper model, dynamic p', harmonic mu_ij, direct div(tau)
    set: ["materials.beads.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 22.0}, papanastasiou_m: 50.0, mu_max: 100.0}"]
  - name: paper_static_p
    set: ["materials.beads.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 22.0}, papanastasiou_m: 50.0, mu_max: 100.0}", materials.beads.rheology.yield_stress.effective_pressure=static]
  - name: paper_own_mu
    set: ["materials.beads.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 22.0}, papanastasiou_m: 50.0, mu_max: 100.0}", numerics.viscosity_mean=own]
  - name: paper_indirect
    set: ["materials.beads.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 22.0}, papanastasiou_m: 50.0, mu_max: 100.0}", numerics.stress_divergence=indirect]
  - name: shipped
    label: mu(I) elastic, dynamic p', harmonic mu_ij
  - name: shipped_static_p
    set: [materials.beads.rheology.effective_pressure=static]
  - name: shipped_own_mu
    set: [numerics.viscosity_mean=own]
columns: [runout_R, runout_error_lajeunesse, runout_error_lube, final_height_over_Hi, runout_R_T1, runout_R_T2,
          runout_R_T3, stop_time_over_Tc]
