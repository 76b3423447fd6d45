# The fixed-bed reference of the erosional dam break: the same water column released on a wall floor at the bed's
# top (y = 0.05 m), at the three spacings of the resolution study of the shipped case, so that its front can be
# reported as a fraction of the fixed-bed front at equal dl.
# Run: wcmps study cases/studies/erosional_fixed_bed.yaml --out runs/erosional_fixed_bed   (~5 min on 2 cores)
study: erosional_fixed_bed
description: >
  The Fraccarollo & Capart water column over a wall floor at the bed top, dl = 10, 5, 2.5 mm.
base: ../erosional_dambreak_fraccarollo2002.yaml
variants:
  - name: wall_floor
    set: ["domain.lo=[0.0, 0.05]", "materials={water: {density: 1000.0, rheology: {model: newtonian, viscosity: 1.0e-3}}}",
          "geometry.blocks=[{name: reservoir, material: water, lo: [0.0, 0.05], hi: [1.0, 0.15]}]", analysis.bed_thickness=null]
resolutions: [0.01, 0.005, 0.0025]
columns: [front_over_ritter_t0.25, front_over_ritter_t0.5, front_over_ritter_t0.75, front_over_ritter_t1]
