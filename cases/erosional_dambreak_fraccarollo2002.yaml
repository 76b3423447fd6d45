# Erosional dam break over a mobile bed, Fraccarollo & Capart (2002) as run by the source paper
# (model section 8): water 0.10 m deep over a saturated bed 0.05 m thick in a 1.0 m reservoir, the same
# bed 0.05 m thick over 1.5 m downstream; the gate stands on the bed at x = 1.0 m and is lifted fast.
# Bed: PVC pellets, d = 3.5 mm, grain density 1540 kg/m^3, grain volume fraction phi_s = 0.58 (our
# choice: random close packing of near-uniform pellets), saturated bulk density
# 0.58 x 1540 + 0.42 x 1000 = 1313.2 kg/m^3; friction angle 27 deg, no cohesion; Herschel-Bulkley-
# Papanastasiou with the collapse case's mu0 = 1.5 Pa s, m = 50 s, flow index 1 and mu_max = 100 Pa s
# (uncertain, model section 5); Drucker-Prager yield with the dynamic effective pressure minus the pore
# pressure of the water above the bed (pore_pressure: water_above), and an elastic solid below yield
# (model S1).  Both chosen by measurement (cases/studies/erosional_ablation.yaml): with them the front at
# 0.5 s is at 0.48 of Ritter's distance against 0.36 for the paper's bed, the grains' share of the
# momentum drops from 0.22 to 0.12 and the sediment ahead of the water moves 1.0 dl at most against 3.0.
# Erosion (model E1-E5, session 5): the bed is rigid except where the water's Shields number on its surface
# exceeds the critical one of the pellets (0.043, van Rijn's curve, D* = 61), in a sheet-flow layer 10 theta d
# deep, and the log-law bed shear drags the surface grains (cases/studies/erosion_terms.yaml): nothing
# moves ahead of the water (0.9 -> 0.0-0.2 dl at dl = 1 cm) and the front keeps advancing to 1 s.  The log law
# is taken over the water depth (Keulegan; session 7, cases/studies/shear_velocity.yaml): its friction does
# not change with dl, and the profiles converge within 3 % between dl = 5 and 2.5 mm.
# Gate: lifted at 5 m/s (our choice for "fast": it clears the 0.1 m water column in 0.02 s).
# Reference: Ritter front 2 sqrt(g h0) t = 1.98 m/s x t as an upper bound (docs/validation.md section 1);
# profiles at t = 0.25, 0.5, 0.75, 1.0 s are written for comparison with the experiment (no digitised
# data in reference/ yet).
# Run: wcmps run cases/erosional_dambreak_fraccarollo2002.yaml  (dl = 5 mm: 11,512 particles, ~18,100 steps,
#      50 s of stepping on 2 threads in session 10); resolution study: wcmps study ... --dl 0.01,0.005,0.0025 (16 s + 102 s + 12 min
#      on 2 threads in a slow hour).
# Reference: the two-layer (sheet-flow) model of Fraccarollo & Capart (2002), analysis/mobile_bed_riemann.py, as a
# band over m (C_f 0.005-0.02): front/Ritter 0.54-0.63, scour at the gate 4.0-7.3 mm, surface 41.5-43.6 mm; and the
# same model resisted by this bed's own bed-shear law (log law over the depth, k_s = 3 d; metrics *_log_law_reference_*):
# front/Ritter 0.54-0.58 / 0.52-0.54 / 0.50-0.51 / 0.49 at 0.25-1 s, scour 3.3-7.1 mm (docs/validation.md 1.1, 5.6).
# Bed load (model E7, session 20): the bed is held whole and the equilibrium sheet of the two-layer model, carried
# between strips (an Exner balance), moves each strip's column of grains below the particle scale, so the eroded bed
# stays smooth.  Against the grains moving as particles (E3, bed_load: none) at dl = 1 cm / 5 mm / 2.5 mm, front /
# Ritter at 1 s 0.468 / 0.476 / 0.488 against 0.469 / 0.434 / 0.397, scour at the gate 6.3 / 6.3 / 6.9 mm against
# 1.3-2.5 mm, no one-particle mounds (docs/numerics.md, "A sub-grid bed load that moves whole columns").
name: erosional_dambreak_fraccarollo2002
description: Dam break over a saturated PVC bed, Fraccarollo & Capart (2002) / Jafari Nodoushan et al. (2016)
domain: {lo: [0.0, 0.0], hi: [2.5, 0.3]}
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
    - {name: bed, material: pvc_bed, lo: [0.0, 0.0], hi: [2.5, 0.05]}
    - {name: reservoir, material: water, lo: [0.0, 0.05], hi: [1.0, 0.15]}
  gate: {x: 1.0, bottom: 0.05, height: 0.15, lift_speed: 5.0, start_time: 0.0}
numerics:
  dl: 0.005
  re_over_dl: 3.1
  c0: auto               # 10 sqrt(2 g 0.15 m) = 17.2 m/s
  cfl: 0.2
  viscous_cfl: 0.125
  viscosity_mean: harmonic
  stress_divergence: direct
  end_time: 1.0
output:
  folder: runs/erosional_dambreak_fraccarollo2002
  frame_interval: null
  sample_interval: 0.005
analysis: {kind: erosional_dam_break, gate_x: 1.0, water_depth: 0.1, bed_thickness: 0.05, profile_times: [0.25, 0.5, 0.75, 1.0]}
