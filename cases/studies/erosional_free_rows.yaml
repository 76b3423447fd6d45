# How many free rows the mobile layer has, and what that costs the front: the shipped Fraccarollo & Capart case at
# dl = 5 mm with its bed held (erosion.critical_shields = 1000: nothing erodes), a mobile layer one and two rows deep
# (erosion.mobile_depth = dl, 2 dl), the Coulomb depth theta d / (phi_s tan phi) (mobile_depth: coulomb) and the
# shipped sheet-flow layer 10 theta d (Sumer et al. 1996).  Measured in session 16 (docs/numerics.md, "The mobile
# layer's depth and the spacing"): 0.475 / 0.473 / 0.437 / 0.451 / 0.434 of Ritter at 1 s, 53-55 s each on 1 thread;
# at dl = 2.5 mm (--set numerics.dl=0.0025 with mobile_depth 0.0025 / 0.005 for one / two rows) 0.490 / 0.493 /
# 0.418 / 0.393 / 0.397.
# Run: wcmps study cases/studies/erosional_free_rows.yaml --workers 2   (~3 min on 2 cores)
study: erosional_free_rows
description: >
  Fraccarollo & Capart at dl = 5 mm: the bed held, a mobile layer of one and two free rows, the Coulomb depth and
  the shipped sheet-flow layer.
base: ../erosional_dambreak_fraccarollo2002.yaml
# measured with the grains as particles (E3): the case's bed load (E7, session 20) would hold every grain
set: [materials.pvc_bed.erosion.bed_load=none]
variants:
  - name: held
    set: [materials.pvc_bed.erosion.critical_shields=1000.0]
  - name: one_row
    set: [materials.pvc_bed.erosion.mobile_depth=0.005]
  - name: two_rows
    set: [materials.pvc_bed.erosion.mobile_depth=0.01]
  - name: coulomb
    set: [materials.pvc_bed.erosion.mobile_depth=coulomb]
  - name: shipped
    label: the case as shipped
columns: [front_over_ritter_t0.25, front_over_ritter_t0.5, front_over_ritter_t0.75, front_over_ritter_t1,
          front_over_ritter_outside_log_law_reference_t1, front_over_log_law_fixed_bed_reference_t1, scour_at_gate_m_t1, scour_at_gate_max_m,
          sediment_momentum_share_t1, bed_rises_m_t1, ahead_sediment_max_displacement_over_dl, mass_change_sediment]
