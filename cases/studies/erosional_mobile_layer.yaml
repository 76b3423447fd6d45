# The mobile layer's rheology and damping: the shipped Fraccarollo & Capart case at dl = 5 mm (its Herschel-Bulkley
# bed with the corrected artificial viscosity, alpha 0.05), the same bed undamped (materials.pvc_bed.
# artificial_viscosity = 0: its grains at rest are held by the bed-mobility term, E4, not damped), and a mu(I) bed
# (mu_s = tan 27 deg, Jop et al.'s increments mu_2 - mu_s = 0.261 and I0 = 0.279, the static p': the surface grains
# have the strength of their own immersed weight, issue 23's option b) damped and undamped
# (docs/numerics.md, "Against a reference with the same friction").
# Run: wcmps study cases/studies/erosional_mobile_layer.yaml --workers 2   (~3 min on 2 cores)
study: erosional_mobile_layer
description: >
  Fraccarollo & Capart at dl = 5 mm: the shipped Herschel-Bulkley bed and a mu(I) bed, each with and without the
  grains' artificial viscosity.
base: ../erosional_dambreak_fraccarollo2002.yaml
# measured with the grains as particles (E3): the case's bed load (E7, session 20) would hold every grain
set: [materials.pvc_bed.erosion.bed_load=none]
variants:
  - name: shipped
    label: the case as shipped
  - name: undamped
    set: [materials.pvc_bed.artificial_viscosity=0.0]
  - name: mu_i
    set: ["materials.pvc_bed.rheology={model: mu_i, mu_s: 0.5095, mu_2: 0.7705, i0: 0.279, grain_diameter: 0.0035,
           grain_density: 1540.0, effective_pressure: static, pore_pressure: water_above, elasticity: {}}"]
  - name: mu_i_undamped
    set: ["materials.pvc_bed.rheology={model: mu_i, mu_s: 0.5095, mu_2: 0.7705, i0: 0.279, grain_diameter: 0.0035,
           grain_density: 1540.0, effective_pressure: static, pore_pressure: water_above, elasticity: {}}",
          materials.pvc_bed.artificial_viscosity=0.0]
columns: [front_over_ritter_t0.25, front_over_ritter_t0.5, front_over_ritter_t0.75, front_over_ritter_t1,
          front_over_ritter_outside_log_law_reference_t1, front_over_log_law_fixed_bed_reference_t1, scour_at_gate_m_t1, scour_at_gate_max_m,
          sediment_momentum_share_t1, ahead_sediment_max_displacement_over_dl, mass_change_sediment]
