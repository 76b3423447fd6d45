# Which term of the erosion model (model E1-E5) does what to the erosional dam break of Fraccarollo & Capart (2002),
# dl = 1 cm:
#   wall_floor            no bed: the water released on a wall floor at the bed top (the fixed-bed front)
#   no_erosion            the bed of session 4 (elastic-viscoplastic, pore pressure of the water above), no erosion
#   held_everywhere       every grain held (critical Shields number 1000): a rigid sediment bed
#   held_everywhere_shear the same with the log-law bed shear (E5): the wall function's friction alone
#   erosion               Shields criterion and sheet-flow layer (E1-E4), no bed shear
#   erosion_one_row       the same with a mobile layer of one row (mobile_depth = dl)
#   shipped               E1-E5: erosion with the bed shear (the case as shipped)
# The wall function takes its log law over the water depth (the default); with `--set` of
# materials.pvc_bed.erosion.shear_velocity=first_particle on the variants that have the bed, the ladder of session 5
# (docs/numerics.md has both).
# Metrics: front / Ritter at the profile times, the grains' share of the x-momentum, the mobilised area, the
# scour at the gate and the largest displacement of sediment the water had not reached yet (bound 0.5 dl).
# Run: wcmps study cases/studies/erosion_terms.yaml --out runs/erosion_terms --workers 2   (~5 min, 2 cores)
study: erosion_terms
description: >
  The erosional dam break at dl = 1 cm with the terms of the erosion model switched on one at a time.
base: ../erosional_dambreak_fraccarollo2002.yaml
# measured with the grains as particles (E3): the case's bed load (E7, session 20) would hold every grain
set: [numerics.dl=0.01, materials.pvc_bed.erosion.bed_load=none]
variants:
  - name: wall_floor
    set: ["domain.lo=[0.0, 0.05]", "materials={water: {density: 1000.0, rheology: {model: newtonian, viscosity: 1.0e-3}}}",
          "geometry.blocks=[{name: reservoir, material: water, lo: [0.0, 0.05], hi: [1.0, 0.15]}]", analysis.bed_thickness=null]
  - name: no_erosion
    set: [materials.pvc_bed.erosion=null]
  - name: held_everywhere
    set: [materials.pvc_bed.erosion.critical_shields=1000.0, materials.pvc_bed.erosion.bed_shear=false]
  - name: held_everywhere_shear
    set: [materials.pvc_bed.erosion.critical_shields=1000.0]
  - name: erosion
    set: [materials.pvc_bed.erosion.bed_shear=false]
  - name: erosion_one_row
    set: [materials.pvc_bed.erosion.bed_shear=false, materials.pvc_bed.erosion.mobile_depth=0.01]
  - name: shipped
columns: [front_over_ritter_t0.25, front_over_ritter_t0.5, front_over_ritter_t0.75, front_over_ritter_t1,
          sediment_momentum_share_t0.5, mobile_sediment_m2_t1, scour_at_gate_max_m, ahead_sediment_max_displacement_over_dl,
          ahead_sediment_moved_fraction]
