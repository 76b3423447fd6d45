# Erosional dam break over a sand bed, Spinewine & Zech (2007, J. Hydraul. Res. 45 suppl.): 0.35 m of water over a
# saturated bed 0.1 m thick, dam at mid-flume (3 m of reservoir, 3 m downstream), gate lifted fast.
# Bed: sand, d = 1.89 mm, grain density 2683 kg/m^3, porosity 0.47 (grain volume fraction 0.53), friction angle
# 30 deg (material values as tabulated by Ghaitanellis et al. 2018); saturated bulk density
# 0.53 x 2683 + 0.47 x 1000 = 1892 kg/m^3.  The PVC variant (1580 kg/m^3, 3.9 mm, porosity 0.42, 38 deg) is a
# variant of cases/studies/spinewine_beds.yaml.
# Bed model: the elastic-viscoplastic sediment of the Fraccarollo case (model S1, pore pressure of the water above),
# rigid except where the water erodes it (model E1-E5; critical Shields number of this sand 0.040 from van Rijn's
# curve, D* = 48).
# Reference: Ritter front 2 sqrt(g h0) t = 3.71 m/s x t as an upper bound; profiles at t = 0.25 ... 1.25 s are
# written for comparison with the experiment (no digitised profiles were found).
# Run: wcmps run cases/erosional_dambreak_spinewine2007.yaml  (dl = 1 cm: ~17,000 particles)
name: erosional_dambreak_spinewine2007
description: Dam break over a saturated sand bed, Spinewine & Zech (2007)
domain: {lo: [0.0, 0.0], hi: [6.0, 0.6]}
gravity: [0.0, -9.81]
materials:
  water:
    density: 1000.0
    rheology: {model: newtonian, viscosity: 1.0e-3}
  sand:
    kind: sediment
    grain_density: 2683.0
    volume_fraction: 0.53
    rheology:
      model: herschel_bulkley
      consistency: 1.5
      flow_index: 1.0
      yield_stress: {cohesion: 0.0, friction_angle: 30.0, effective_pressure: dynamic, pore_pressure: water_above}
      regularisation: papanastasiou
      papanastasiou_m: 50.0
      mu_max: 100.0
      elasticity: {shear_modulus: auto}
    erosion: {grain_diameter: 0.00189, bed_shear: true, bed_load: sheet}  # model E7, as Fraccarollo & Capart's
geometry:
  walls: {left: true, right: true, bottom: true, top: false, slip: no_slip}
  blocks:
    - {name: bed, material: sand, lo: [0.0, 0.0], hi: [6.0, 0.1]}
    - {name: reservoir, material: water, lo: [0.0, 0.1], hi: [3.0, 0.45]}
  gate: {x: 3.0, bottom: 0.1, height: 0.4, lift_speed: 5.0, start_time: 0.0}
numerics:
  dl: 0.01
  re_over_dl: 3.1
  c0: auto
  cfl: 0.2
  end_time: 1.25
output:
  folder: runs/erosional_dambreak_spinewine2007
  frame_interval: 0.05
  sample_interval: 0.005
analysis: {kind: erosional_dam_break, gate_x: 3.0, water_depth: 0.35, bed_thickness: 0.1,
           profile_times: [0.25, 0.5, 0.75, 1.0, 1.25]}
