# Which of the mobile-bed terms does what (erosional dam break of Fraccarollo & Capart 2002, dl = 1 cm):
#   wall_floor            no bed: the water released on a wall floor at the bed top (the fixed-bed front)
#   paper                 the source paper's bed: regularised Herschel-Bulkley, mu_max = 100 Pa s, pore pressure
#                         of the material column above (the case before the mobile-bed work)
#   water_above           the same with the pore pressure of the water above the bed
#   elastic               the paper's bed as an elastic solid below yield (model S1)
#   elastic_water_above   both (the case as shipped)
#   elastic_water_above_no_collisions   the shipped case without the collision model
# Metrics: front / Ritter at the profile times, the grains' share of the x-momentum, the mobilised area, the
# scour at the gate and the largest displacement of sediment the water had not reached yet (bound 0.5 dl).
# Run: wcmps study cases/studies/erosional_ablation.yaml --out runs/erosional_ablation   (~5-8 min, 2 cores)
study: erosional_ablation
description: >
  The erosional dam break at dl = 1 cm with the new mobile-bed terms switched on one at a time.
base: ../erosional_dambreak_fraccarollo2002.yaml
# measured before the erosion model (session 5): the shipped bed without materials.pvc_bed.erosion
set: [numerics.dl=0.01, materials.pvc_bed.erosion=null]
variants:
  - name: wall_floor
    set: ["domain.lo=[0.0, 0.05]", "materials={water: {density: 1000.0, rheology: {model: newtonian, viscosity: 1.0e-3}}}",
          "geometry.blocks=[{name: reservoir, material: water, lo: [0.0, 0.05], hi: [1.0, 0.15]}]", analysis.bed_thickness=null]
  - name: paper
    set: ["materials.pvc_bed.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 27.0}, papanastasiou_m: 50.0, mu_max: 100.0}"]
  - name: water_above
    set: ["materials.pvc_bed.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 27.0}, papanastasiou_m: 50.0, mu_max: 100.0}", materials.pvc_bed.rheology.yield_stress.pore_pressure=water_above]
  - name: elastic
    set: ["materials.pvc_bed.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 27.0}, papanastasiou_m: 50.0, mu_max: 100.0}", "materials.pvc_bed.rheology.elasticity={}"]
  - name: elastic_water_above
    set: ["materials.pvc_bed.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 27.0}, papanastasiou_m: 50.0, mu_max: 100.0}", "materials.pvc_bed.rheology.elasticity={}", materials.pvc_bed.rheology.yield_stress.pore_pressure=water_above]
  - name: elastic_water_above_no_collisions
    set: ["materials.pvc_bed.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 27.0}, papanastasiou_m: 50.0, mu_max: 100.0}", "materials.pvc_bed.rheology.elasticity={}", materials.pvc_bed.rheology.yield_stress.pore_pressure=water_above,
          numerics.collision.enabled=false]
columns: [front_over_ritter_t0.25, front_over_ritter_t0.5, front_over_ritter_t0.75, front_over_ritter_t1,
          sediment_momentum_share_t0.5, mobile_sediment_m2_t1, scour_at_gate_max_m, ahead_sediment_max_displacement_over_dl,
          ahead_sediment_moved_fraction]
