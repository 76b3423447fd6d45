# Water at rest in a tank: the pressure must settle to rho g (H - y).
# Reference: the hydrostatic solution (docs/validation.md section 2).
# Run: wcmps run cases/hydrostatic_tank.yaml   (dl = 5 mm: 800 water particles, ~20 s on 2 cores)
# Measured (session 16): pressure L2 0.0080 at dl = 5 mm (0.0246 / 0.0029 at 10 / 2.5 mm), largest spurious speed
# 0.0067 m/s, with the surface rows carrying the half layer above them (numerics.free_surface_pressure: auto, M10).
name: hydrostatic_tank
description: Hydrostatic water column, 0.1 m wide and 0.2 m deep
domain: {lo: [0.0, 0.0], hi: [0.1, 0.3]}
materials:
  water:
    density: 1000.0
    rheology: {model: newtonian, viscosity: 1.0e-3}
geometry:
  blocks:
    - {name: water, material: water, lo: [0.0, 0.0], hi: [0.1, 0.2]}
numerics:
  dl: 0.005
  gravity_ramp: 0.2   # settle: load the lattice gradually (4 acoustic periods 4H/c0)
  end_time: 1.0
output:
  folder: runs/hydrostatic_tank
  frame_interval: 0.05
  sample_interval: 0.005
analysis: {kind: hydrostatic, settle_time: 0.6}
