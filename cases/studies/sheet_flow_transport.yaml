# Steady sediment transport over the mobile PVC bed of cases/sheet_flow_channel.yaml at five Shields numbers,
# theta = H S / ((s - 1) d) = 0.05, 0.1, 0.2, 0.3, 0.5 (the slope S = sin(beta) tilts gravity; H = 0.2 m,
# d = 3.5 mm, s = 1.54, so S = 0.00945 theta; Froude number 0.28-0.90).  Per variant: the dimensionless flux Phi against Meyer-Peter &
# Mueller (1948) and Wong & Parker (2006), the sheet thickness against Sumer et al. (1996) (theta = 0.5 only),
# the water discharge and the depth-averaged velocity, with how steady the fluxes were over the last 1.5 s.
# The water starts at the speed at which the bed's wall function (log law over the depth, model E5) carries its
# weight, u0 = u* ln(11 H / k_s) / kappa with u* = sqrt(g H S), k_s = 3 d (cases/sheet_flow_channel.yaml).
# Run: wcmps study cases/studies/sheet_flow_transport.yaml --workers 2 --out runs/sheet_flow_transport   (five runs
# of the 4,000-particle channel to 4 s, about 15 min on 2 cores; docs/validation.md 5.9 gives the figures)
study: sheet_flow_transport
description: >
  Uniform open-channel flow over a PVC bed, periodic in x, at Shields numbers 0.05-0.5.
base: ../sheet_flow_channel.yaml
variants:
  - name: theta_0.05
    set: ["gravity=[0.004635, -9.809999]", "geometry.blocks.1.velocity=[0.397, 0.0]"]
  - name: theta_0.1
    set: ["gravity=[0.009270, -9.809996]", "geometry.blocks.1.velocity=[0.561, 0.0]"]
  - name: theta_0.2
    set: ["gravity=[0.018541, -9.809982]", "geometry.blocks.1.velocity=[0.794, 0.0]"]
  - name: theta_0.3
    set: ["gravity=[0.027811, -9.809961]", "geometry.blocks.1.velocity=[0.972, 0.0]"]
  - name: theta_0.5
    set: ["gravity=[0.046352, -9.80989]", "geometry.blocks.1.velocity=[1.255, 0.0]"]
columns: [shields_number, phi, phi_mpm, phi_wong_parker, phi_ratio_mpm, phi_ratio_wong_parker, sheet_thickness_over_d,
          sheet_thickness_over_d_sumer, q_w, depth_averaged_velocity, froude_number, q_s_change, q_w_change]
