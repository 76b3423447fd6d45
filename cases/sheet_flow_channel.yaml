# Uniform open-channel flow over a mobile bed, periodic in x: steady sediment transport against the bed-load laws.
# Scene: a bed of the Fraccarollo & Capart (2002) PVC pellets (the material and erosion block of
# cases/erosional_dambreak_fraccarollo2002.yaml: d = 3.5 mm, grain density 1540 kg/m^3, phi_s = 0.58) 3 cm thick
# under water H = 0.2 m deep, in a channel 0.4 m long, periodic in x (geometry.periodic_x), on a floor.  The slope
# S = sin(beta) tilts gravity, g = 9.81 (sin beta, -cos beta) m/s^2, so that in steady uniform flow the bed carries
# tau_b = rho g H S and the Shields number is theta = H S / ((s - 1) d), s = 1.54.  Here theta = 0.5:
# S = 0.5 x 0.54 x 0.0035 / 0.2 = 0.004725 (cases/studies/sheet_flow_transport.yaml sweeps theta = 0.05-0.5).
# Why 0.2 m of water: the laws are fits to subcritical flume flows; at H = 5 cm (sessions 9-12) theta = 0.5 needs
# Fr = 1.3, and there the bed's surface broke up and the water slowed by two thirds in 4 s.  At 0.2 m, Fr = 0.90
# (0.28 at theta = 0.05); the analysis leaves the laws out above Fr = 1 (docs/validation.md 5.9).
# Reference (analysis kind sheet_flow_transport, docs/validation.md "Steady sediment transport"): the sediment
# flux Phi = q_s / sqrt((s - 1) g d^3) against Meyer-Peter & Mueller (1948), Phi = 8 (theta - 0.047)^1.5, and
# Wong & Parker (2006), Phi = 3.97 (theta - 0.0495)^1.5; the sheet thickness against Sumer et al. (1996),
# delta_s / d = 10 theta (theta >= 0.5); the water discharge, the depth-averaged velocity and its Froude number.
# Time averages over the last 1.5 s (t >= 2.5 s).  The water starts at the speed at which the bed's wall function
# (log law over the depth, model E5) carries its weight: u0 = u* ln(11 H / k_s) / kappa = 1.255 m/s,
# u* = sqrt(g H S), k_s = 3 d.
# Run: wcmps run cases/sheet_flow_channel.yaml  (dl = 5 mm: 3,680 material particles, 4,000 in all, ~90,000 steps
# to 4 s, about 4 min on one core; see docs/validation.md).
# Known limit: the shipped bed's Herschel-Bulkley consistency (1.5 Pa s, the dry beads' value) caps the speed of a
# freed surface row at (tau_b - tau_y) dl / mu0, a few cm/s, so the flux is 0.27 of Wong & Parker's here; a mu(I) bed
# (cases/studies/sheet_flow_transport_mu_i.yaml) carries 1.5 times it (0.75 of MPM) at theta = 0.5, but little below
# theta ~ 0.2, where a surface parcel dl deep is too strong for the water (docs/validation.md 5.9, issue 23).
name: sheet_flow_channel
description: Steady uniform flow over a PVC bed in a periodic channel, theta = 0.5
domain: {lo: [0.0, 0.0], hi: [0.4, 0.26]}
gravity: [0.046352, -9.80989]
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
    erosion: {grain_diameter: 0.0035, bed_shear: true}
geometry:
  periodic_x: true
  walls: {left: false, right: false, bottom: true, top: false, slip: no_slip}
  blocks:
    - {name: bed, material: pvc_bed, lo: [0.0, 0.0], hi: [0.4, 0.03]}
    - {name: water, material: water, lo: [0.0, 0.03], hi: [0.4, 0.23], velocity: [1.255, 0.0]}
numerics:
  dl: 0.005
  re_over_dl: 3.1
  c0: auto               # 10 sqrt(2 g 0.23 m) = 21.2 m/s
  viscosity_mean: harmonic
  stress_divergence: direct
  end_time: 4.0
output:
  folder: runs/sheet_flow_channel
  frame_interval: null
  sample_interval: 0.01
analysis: {kind: sheet_flow_transport, average_from: 2.5}
