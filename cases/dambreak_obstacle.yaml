# A user's scene, written from the README section "Writing your own case": a water column of 0.3 m x 0.6 m
# released against a square obstacle (0.12 m x 0.12 m, 0.8 m downstream) in a 1.6 m tank, with gauges for
# the water level in front of and behind the obstacle, the pressure on its face, the velocity above it, the
# front, and the force on the right wall.  No reference data: the gauges are written, not compared.
# Run: wcmps run cases/dambreak_obstacle.yaml   (dl = 10 mm: ~2,000 water particles, ~1 min on 2 cores)
name: dambreak_obstacle
description: Water column released against a square obstacle, with gauges
# The tank is 1.2 m high: the jet runs up the far wall above 0.8 m at t ~ 0.8-0.9 s, and with walls 0.8 m high
# a particle went over the right wall and the run stopped on the escape guard (session 16; 1.2 m: nothing escapes).
domain: {lo: [0.0, 0.0], hi: [1.6, 1.2]}
materials:
  water:
    density: 1000.0
    rheology: {model: newtonian, viscosity: 1.0e-3}
geometry:
  blocks:
    - {name: column, material: water, lo: [0.0, 0.0], hi: [0.3, 0.6]}
  obstacles:
    - {name: block, lo: [0.8, 0.0], hi: [0.92, 0.12]}
numerics:
  dl: 0.01
  end_time: 2.0
output:
  folder: runs/dambreak_obstacle
  frame_interval: 0.02
  sample_interval: 0.005
gauges:
  - {name: level_before, kind: surface_elevation, x: 0.6}
  - {name: level_behind, kind: surface_elevation, x: 1.2}
  - {name: p_obstacle, kind: pressure, segment: [[0.795, 0.02], [0.795, 0.1]]}
  - {name: u_above, kind: velocity, point: [0.86, 0.18]}
  - {name: front, kind: front, material: water}
  - {name: f_right, kind: force, wall: right}
