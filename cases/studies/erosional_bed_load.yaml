# How the eroded sediment is carried, Fraccarollo & Capart at dl = 5 mm (session 20, issue 23): the case as shipped
# (the sub-grid bed load, model E7, with the two-layer model's equilibrium sheet), the same with two bed-load laws
# (Meyer-Peter & Mueller, Wong & Parker), the grains moving as particles (E3, the default before session 20), and the
# bed held (no erosion, the bed-shear law still on the water).  docs/numerics.md, "A sub-grid bed load that moves
# whole columns".
# Run: wcmps study cases/studies/erosional_bed_load.yaml --workers 2   (~4 min on 2 cores)
study: erosional_bed_load
description: >
  Fraccarollo & Capart at dl = 5 mm: the sediment carried as a sub-grid bed load (the equilibrium sheet, two
  bed-load laws), as particles, or held.
base: ../erosional_dambreak_fraccarollo2002.yaml
variants:
  - name: sheet
    label: the case as shipped (bed load, the equilibrium sheet)
  - name: wong_parker
    set: [materials.pvc_bed.erosion.bed_load=wong_parker]
  - name: meyer_peter_mueller
    set: [materials.pvc_bed.erosion.bed_load=meyer_peter_mueller]
  - name: particles
    label: grains as particles (E3)
    set: [materials.pvc_bed.erosion.bed_load=none]
  - name: held
    label: bed held (no erosion)
    set: [materials.pvc_bed.erosion.bed_load=none, materials.pvc_bed.erosion.critical_shields=1000.0]
columns: [front_over_ritter_t0.25, front_over_ritter_t0.5, front_over_ritter_t0.75, front_over_ritter_t1,
          front_over_ritter_outside_log_law_reference_t1, front_over_log_law_fixed_bed_reference_t1, scour_at_gate_m_t0.5, scour_at_gate_m_t1, bed_rises_m_t1,
          surface_at_gate_m_t1, ahead_sediment_max_displacement_over_dl, mass_change_sediment]
