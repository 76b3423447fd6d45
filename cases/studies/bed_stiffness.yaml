# Bed-mobility ladder of the erosional dam break (Fraccarollo & Capart 2002 geometry, dl = 1 cm): the same water
# column released over beds of rising mobility, to see where the front loses its speed.
#   wall_floor     no bed: the water on a wall floor at the bed top (y = 0.05 m)
#   rigid_bed      the paper's bed made unable to yield (cohesion 1e5 Pa) and barely creeping (mu_max = 1e4 Pa s,
#                  implicit)
#   cohesive_creep the same cohesion with mu_max = 100 Pa s (explicit): unyielded grains creep
#   phi70          the paper's bed with a 70 deg friction angle
#   paper          the source paper's bed (regularised Herschel-Bulkley, mu_max = 100 Pa s, explicit)
#   paper_stiff    the same with mu_max = 1e4 Pa s (implicit)
#   paper_static_p the same with the static (buoyant overburden) effective pressure
#   shipped        the case as shipped (elastic bed, pore pressure of the water above)
# Run: wcmps study cases/studies/bed_stiffness.yaml --out runs/bed_stiffness   (~3-5 min on 2 cores)
study: bed_stiffness
description: >
  The erosional dam break at dl = 1 cm over a wall floor, an unyielding bed, a creeping cohesive bed, a bed of
  70 deg friction, the paper's bed, without creep, with the static p', and the shipped elastic bed.
base: ../erosional_dambreak_fraccarollo2002.yaml
# measured before the erosion model (session 5): the shipped bed without materials.pvc_bed.erosion
set: [numerics.dl=0.01, materials.pvc_bed.erosion=null]
variants:
  - name: wall_floor
    set: ["domain.lo=[0.0, 0.05]", "materials={water: {density: 1000.0, rheology: {model: newtonian, viscosity: 1.0e-3}}}",
          "geometry.blocks=[{name: reservoir, material: water, lo: [0.0, 0.05], hi: [1.0, 0.15]}]", analysis.bed_thickness=null]
  - name: rigid_bed
    set: ["materials.pvc_bed.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 27.0}, papanastasiou_m: 50.0, mu_max: 100.0}", materials.pvc_bed.rheology.yield_stress.cohesion=1.0e5, materials.pvc_bed.rheology.mu_max=1.0e4,
          numerics.viscous_integration=implicit]
  - name: cohesive_creep
    set: ["materials.pvc_bed.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 27.0}, papanastasiou_m: 50.0, mu_max: 100.0}", materials.pvc_bed.rheology.yield_stress.cohesion=1.0e5]
  - name: phi70
    set: ["materials.pvc_bed.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 27.0}, papanastasiou_m: 50.0, mu_max: 100.0}", materials.pvc_bed.rheology.yield_stress.friction_angle=70.0]
  - name: paper
    set: ["materials.pvc_bed.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 27.0}, papanastasiou_m: 50.0, mu_max: 100.0}"]
  - name: paper_stiff
    set: ["materials.pvc_bed.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 27.0}, papanastasiou_m: 50.0, mu_max: 100.0}", materials.pvc_bed.rheology.mu_max=1.0e4, numerics.viscous_integration=implicit]
  - name: paper_static_p
    set: ["materials.pvc_bed.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 27.0}, papanastasiou_m: 50.0, mu_max: 100.0}", materials.pvc_bed.rheology.yield_stress.effective_pressure=static]
  - name: shipped
    label: elastic bed, pore pressure of the water above
columns: [front_over_ritter_t0.25, front_over_ritter_t0.5, front_over_ritter_t0.75, front_over_ritter_t1,
          sediment_momentum_share_t0.5, mobile_sediment_m2_t1, scour_at_gate_max_m]
