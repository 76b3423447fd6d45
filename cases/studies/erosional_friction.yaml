# Friction or erosion?  The shipped Fraccarollo & Capart case at dl = 5 mm with its bed held (no grain moves:
# critical_shields = 1000), with and without the bed-shear wall function (model E5) and with a smoother log law
# (k_s = d instead of 3 d), next to the shipped eroding bed.  It splits the front's loss against the frictionless
# held bed into the wall function's friction and the erosion (docs/numerics.md, "Where the 5 mm wave loses its
# speed").  Measured (session 14, 1 thread each, two at a time, 53-56 s), front/Ritter at 0.25 / 0.5 / 0.75 /
# 1 s: held, no law 0.595 / 0.706 / 0.747 / 0.757; held, law 0.527 / 0.535 / 0.494 / 0.475; held, law, k_s = d
# 0.556 / 0.587 / 0.541 / 0.515; eroding (shipped) 0.529 / 0.523 / 0.463 / 0.423.
# Run: wcmps study cases/studies/erosional_friction.yaml --workers 2   (~3 min on 2 cores)
study: erosional_friction
description: >
  Fraccarollo & Capart at dl = 5 mm: the bed held with and without the bed-shear law, and with k_s = d, against
  the shipped eroding bed.
base: ../erosional_dambreak_fraccarollo2002.yaml
# measured with the grains as particles (E3): the case's bed load (E7, session 20) would hold every grain
set: [materials.pvc_bed.erosion.bed_load=none]
variants:
  - name: held_no_bed_shear
    set: [materials.pvc_bed.erosion.critical_shields=1000, materials.pvc_bed.erosion.bed_shear=false]
  - name: held_bed_shear
    set: [materials.pvc_bed.erosion.critical_shields=1000]
  - name: held_bed_shear_ks_d
    set: [materials.pvc_bed.erosion.critical_shields=1000, materials.pvc_bed.erosion.roughness=0.0035]
  - name: eroding
    label: the case as shipped
columns: [front_over_ritter_t0.25, front_over_ritter_t0.5, front_over_ritter_t0.75, front_over_ritter_t1,
          scour_at_gate_max_m, sediment_momentum_share_t1]
