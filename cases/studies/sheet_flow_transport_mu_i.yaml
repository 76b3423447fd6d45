# The steady-transport channel (cases/sheet_flow_channel.yaml) with the bed's rheology changed to mu(I) (model S2):
# mu_s = tan 27 deg = 0.5095, mu_2 - mu_s = 0.261 and I0 = 0.279 (Jop, Forterre & Pouliquen 2006's increments, not
# fitted here), d = 3.5 mm, grain density 1540 kg/m^3, the static (buoyant overburden) effective pressure, so that the
# strength of the surface grains is that of their own weight and no consistency (1.5 Pa s in the shipped bed) resists
# the sheet's shear.  Option (b) of issue 23, measured side by side with the shipped bed (docs/validation.md 5.9).
# Measured (session 13, H = 0.2 m, with the corrected pressure gradient M12; dl = 5 mm, 4,000 particles, 1 thread,
# 247-272 s each): Phi / Wong-Parker = 170 (Phi 0.0075 where the law gives 4e-5) / 0.36 / 0.39 / 2.19 / 1.52 and
# Phi / MPM = 5.7 / 0.17 / 0.19 / 1.07 / 0.75 at theta = 0.05 / 0.1 / 0.2 / 0.3 / 0.5; the water steady (discharge
# within 1.2 % over the last 1.5 s).  Below theta ~ 0.2 a surface parcel dl deep is too strong to move
# (docs/validation.md 5.9).  Earlier sessions, at H = 5 cm (supercritical at theta >= 0.3): docs/validation.md 5.9.
# Run: wcmps study cases/studies/sheet_flow_transport_mu_i.yaml --workers 2   (~13 min on 2 cores)
study: sheet_flow_transport_mu_i
description: >
  The transport channel of sheet_flow_transport with a mu(I) bed: mu_s = tan 27 deg, Jop et al.'s increments, the
  buoyant overburden as p' (static), no rate-independent consistency.
base: ../sheet_flow_channel.yaml
set: ["materials.pvc_bed.rheology={model: mu_i, mu_s: 0.5095, mu_2: 0.7705, i0: 0.279, grain_diameter: 0.0035,
       grain_density: 1540.0, effective_pressure: static, pore_pressure: water_above, elasticity: {}}"]
variants:
  - name: mu_i_theta_0.05
    set: ["gravity=[0.004635, -9.809999]", "geometry.blocks.1.velocity=[0.397, 0.0]"]
  - name: mu_i_theta_0.1
    set: ["gravity=[0.009270, -9.809996]", "geometry.blocks.1.velocity=[0.561, 0.0]"]
  - name: mu_i_theta_0.2
    set: ["gravity=[0.018541, -9.809982]", "geometry.blocks.1.velocity=[0.794, 0.0]"]
  - name: mu_i_theta_0.3
    set: ["gravity=[0.027811, -9.809961]", "geometry.blocks.1.velocity=[0.972, 0.0]"]
  - name: mu_i_theta_0.5
    set: ["gravity=[0.046352, -9.80989]", "geometry.blocks.1.velocity=[1.255, 0.0]"]
columns: [shields_number, phi, phi_mpm, phi_wong_parker, phi_ratio_mpm, phi_ratio_wong_parker, sheet_thickness_over_d,
          q_w, depth_averaged_velocity, froude_number, q_s_change, q_w_change]
