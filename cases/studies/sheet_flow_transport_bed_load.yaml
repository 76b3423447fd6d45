# Steady sediment transport under the sub-grid bed load (model E7, the erosional dam breaks' default), in the
# periodic channel of cases/sheet_flow_channel.yaml at the five Shields numbers of
# cases/studies/sheet_flow_transport.yaml (theta = H S / ((s - 1) d) = 0.05-0.5, Froude number 0.28-0.90).
# Every bed grain is held; the load carries the flux of its law at the Shields number the wall function (E2)
# gives each strip.  In uniform flow the load's divergence vanishes, so the bed does not move and the flux does
# not act back on the water: what the table tests is whether the wall function's Shields number
# (shields_number_bed_shear) is the momentum balance's theta, and the law's flux against Meyer-Peter & Mueller
# (1948) and Wong & Parker (2006) at that theta; the sheet depth h_s against Sumer et al. (1996) at theta = 0.5.
# The last variant runs Meyer-Peter & Mueller's law itself at theta = 0.3, to show that the chain (E2, E7, the
# analysis) returns a law's own flux where the wall function carries the weight.
# Run: wcmps study cases/studies/sheet_flow_transport_bed_load.yaml --workers 2 --out runs/sheet_flow_bed_load
# (six runs of the 4,000-particle channel to 4 s; docs/validation.md 5.9 gives the figures)
study: sheet_flow_transport_bed_load
description: >
  Uniform open-channel flow over a held PVC bed with the sub-grid bed load (E7), periodic in x, theta 0.05-0.5.
base: ../sheet_flow_channel.yaml
set: ["materials.pvc_bed.erosion.bed_load=sheet"]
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
  - name: theta_0.3_mpm
    set: ["gravity=[0.027811, -9.809961]", "geometry.blocks.1.velocity=[0.972, 0.0]",
          "materials.pvc_bed.erosion.bed_load=meyer_peter_mueller"]
columns: [shields_number, shields_number_bed_shear, phi, phi_mpm, phi_wong_parker, phi_ratio_mpm,
          phi_ratio_wong_parker, sheet_thickness_over_d, sheet_thickness_over_d_sumer, q_w, depth_averaged_velocity,
          froude_number, q_s_change, q_w_change]
