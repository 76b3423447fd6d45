# Granular collapse at aspect ratios a = H_i/L_i = 0.5-8 (L_i = 0.05 m) of a second material: the mu(I) friction
# parameters that Lagree, Staron & Popinet (2011, JFM 686) fitted to their discrete-grain simulations (mu_s = 0.32,
# mu_2 = mu_s + 0.28 = 0.60, I0 = 0.40) on the glass beads' grains (d = 1.15 mm, 2500 kg/m^3, bulk 1550 kg/m^3).
# The scenes are those of aspect_ratio_sweep.yaml.  References (granular_collapse_scaling_laws.csv): the
# quasi-2-D experiments (Lajeunesse 2005: 1.8 a, 2.3 a^(2/3); Lube 2005: 1.2 a, 1.9 a^(2/3)), Lagree et al.'s
# 2-D mu(I) continuum (R = 2.2 a below a = 7, 3.9 a^0.7 above; secondary) and the true 2-D rods of Man (2015:
# 3.25 a^0.96 for 0.65 < a < 1.5, 3.80 a^0.73 above).
# Run: wcmps study cases/studies/aspect_ratio_sweep_lagree.yaml --out runs/aspect_ratio_sweep_lagree --workers 2
study: aspect_ratio_sweep_lagree
description: >
  Dry granular collapse at a = 0.5, 1, 2, 4, 6, 8 (L_i = 0.05 m, dl = 2.5 mm) of a material with the mu(I)
  parameters of Lagree et al. (2011): runout and final height against the laws; power-law fit of R for a > 3.
base: ../granular_collapse_lajeunesse2005.yaml
set: [numerics.dl=0.0025, materials.beads.rheology.mu_s=0.32, materials.beads.rheology.mu_2=0.60, materials.beads.rheology.i0=0.40]
variants:
  - name: a0.5
    set: ["domain.hi=[0.1942, 0.0500]", "geometry.blocks.0.hi=[0.05, 0.025]", geometry.gate.x=0.05, geometry.gate.height=0.0450, geometry.gate.lift_speed=0.9905, numerics.end_time=0.4039, analysis.column_length=0.05, analysis.column_height=0.025]
  - name: a1
    set: ["domain.hi=[0.2495, 0.0800]", "geometry.blocks.0.hi=[0.05, 0.05]", geometry.gate.x=0.05, geometry.gate.height=0.0700, geometry.gate.lift_speed=1.4007, numerics.end_time=0.5711, analysis.column_length=0.05, analysis.column_height=0.05]
  - name: a2
    set: ["domain.hi=[0.3373, 0.1400]", "geometry.blocks.0.hi=[0.05, 0.1]", geometry.gate.x=0.05, geometry.gate.height=0.1200, geometry.gate.lift_speed=1.9809, numerics.end_time=0.8077, analysis.column_length=0.05, analysis.column_height=0.1]
  - name: a4
    set: ["domain.hi=[0.5680, 0.2600]", "geometry.blocks.0.hi=[0.05, 0.2]", geometry.gate.x=0.05, geometry.gate.height=0.2200, geometry.gate.lift_speed=2.8014, numerics.end_time=1.1423, analysis.column_length=0.05, analysis.column_height=0.2]
  - name: a6
    set: ["domain.hi=[0.8020, 0.3800]", "geometry.blocks.0.hi=[0.05, 0.3]", geometry.gate.x=0.05, geometry.gate.height=0.3200, geometry.gate.lift_speed=3.4310, numerics.end_time=1.3990, analysis.column_length=0.05, analysis.column_height=0.3]
  - name: a8
    set: ["domain.hi=[1.0360, 0.5000]", "geometry.blocks.0.hi=[0.05, 0.4]", geometry.gate.x=0.05, geometry.gate.height=0.4200, geometry.gate.lift_speed=3.9618, numerics.end_time=1.6154, analysis.column_length=0.05, analysis.column_height=0.4]
columns: [aspect_ratio, runout_R, runout_R_lajeunesse_1.8a, final_height_over_Li, final_height_over_Hi, stop_time_over_Tc]
fits:
  - {x: aspect_ratio, y: runout_R, x_min: 3.0}
  - {x: aspect_ratio, y: final_height_over_Li, x_min: 3.0}
