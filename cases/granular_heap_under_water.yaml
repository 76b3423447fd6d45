# A heap under still water must stay at rest (issue 23): the Fraccarollo & Capart (2002) PVC bed (the material and
# erosion block of cases/erosional_dambreak_fraccarollo2002.yaml: d = 3.5 mm, grain density 1540 kg/m^3,
# phi_s = 0.58, friction angle 27 deg, the sub-grid bed load of model E7) as a wedge against the back wall sloping at
# 15 deg, under water 0.1 m deep, left alone for 1.1 s.
# Reference: the infinite-slope stability of a cohesionless material, tan(15 deg) < tan(27 deg), and no water
# motion to shear the bed; the bed's Shields number stays below its critical one, so neither the bed load (E7) nor
# the particle bed (E3, --set materials.pvc_bed.erosion.bed_load=none) may move a grain.
# Metrics (analysis kind granular_heap, docs/validation.md): median and largest displacement of the grains over 1 s
# after a 0.1 s settling, in particle spacings (the dry heap's bounds: 0.25 and 1 dl); the slope and stress metrics
# are for one dry material and are left out.
# Run: wcmps run cases/granular_heap_under_water.yaml   (dl = 2.5 mm: 856 grains, 3,144 water, 4,816 particles in
# all; 31,300 steps, about 70 s on one core).  Measured (session 21, one thread): grains from t = 0, median 0 and
# largest 0.010 dl with the bed load, 0.19 dl with the particle bed.
name: granular_heap_under_water
description: The Fraccarollo & Capart PVC bed as a 15 deg wedge (friction 27 deg) under still water, left alone for 1.1 s
domain: {lo: [0.0, 0.0], hi: [0.25, 0.12]}
gravity: [0.0, -9.81]
materials:
  water:
    density: 1000.0
    rheology: {model: newtonian, viscosity: 1.0e-3}
  pvc_bed:
    kind: sediment
    grain_density: 1540.0
    volume_fraction: 0.58
    rheology:
      model: herschel_bulkley
      consistency: 1.5
      flow_index: 1.0
      yield_stress: {cohesion: 0.0, friction_angle: 27.0, effective_pressure: dynamic, pore_pressure: water_above}
      regularisation: papanastasiou
      papanastasiou_m: 50.0
      mu_max: 100.0
      elasticity: {shear_modulus: auto}
    erosion: {grain_diameter: 0.0035, bed_shear: true, bed_load: sheet}
geometry:
  walls: {left: true, right: true, bottom: true, top: false, slip: no_slip}
  blocks:
    - {name: wedge, material: pvc_bed, polygon: [[0.0, 0.0], [0.2, 0.0], [0.0, 0.05359]]}
    - {name: water, material: water, polygon: [[0.2, 0.0], [0.25, 0.0], [0.25, 0.1], [0.0, 0.1], [0.0, 0.05359]]}
numerics:
  dl: 0.0025
  re_over_dl: 3.1
  c0: auto
  cfl: 0.2
  viscous_cfl: 0.125
  viscosity_mean: harmonic
  stress_divergence: direct
  end_time: 1.1
output:
  folder: runs/granular_heap_under_water
  frame_interval: null
  sample_interval: 0.01
analysis: {kind: granular_heap, settle_time: 0.1}
