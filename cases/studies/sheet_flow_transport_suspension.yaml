# The steady-transport channel (cases/sheet_flow_channel.yaml, the grains as particles) with the free grains as a
# dense suspension (model E8, `erosion.mobile_rheology: suspension`): a grain the water has freed (E3) loses the
# bed's Coulomb strength and takes the Krieger-Dougherty viscosity of water at the bed's fraction, 0.044 Pa s.
# Option (b) of issue 23 in the steady-transport check, side by side with sheet_flow_transport.yaml (the shipped
# bed's law on the free grains) and sheet_flow_transport_mu_i.yaml (a mu(I) bed).  The wall function (E5) stays on:
# in the channel it is what carries the water's weight.
# Measured (session 30, dl = 5 mm, 4,000 particles, 1 thread each, 301-370 s a run): Phi / MPM = 20 / 2.8 / 0.52 /
# 0.56 / 0.56 and Phi / Wong-Parker = 609 / 6.1 / 1.08 / 1.15 / 1.13 at theta = 0.05 / 0.1 / 0.2 / 0.3 / 0.5; the
# water steady within 0.1-3.4 %.  With whole rows freed (session 29's E8): 190 / 6.9 / 0.62 / 0.61 / 0.59 of MPM.
# At dl = 1 cm the fluxes differ by factors of 0.13-4.6: not converged (docs/numerics.md, "A mobile layer thinner
# than a spacing").  With --set materials.pvc_bed.erosion.bed_shear=false (no wall function, as the suspension runs
# the dam break) the water stays steady and Phi / MPM = 13.7 / 1.67 / 0.45 / 0.71 / 0.38 (Wong-Parker 0.77-1.44
# from theta = 0.2).
# Run: wcmps study cases/studies/sheet_flow_transport_suspension.yaml --workers 2   (~17 min on 2 cores)
study: sheet_flow_transport_suspension
description: >
  The transport channel of sheet_flow_transport with the free grains as a dense suspension (E8).
base: ../sheet_flow_channel.yaml
set: ["materials.pvc_bed.erosion.mobile_rheology=suspension"]
variants:
  - name: suspension_theta_0.05
    set: ["gravity=[0.004635, -9.809999]", "geometry.blocks.1.velocity=[0.397, 0.0]"]
  - name: suspension_theta_0.1
    set: ["gravity=[0.009270, -9.809996]", "geometry.blocks.1.velocity=[0.561, 0.0]"]
  - name: suspension_theta_0.2
    set: ["gravity=[0.018541, -9.809982]", "geometry.blocks.1.velocity=[0.794, 0.0]"]
  - name: suspension_theta_0.3
    set: ["gravity=[0.027811, -9.809961]", "geometry.blocks.1.velocity=[0.972, 0.0]"]
  - name: suspension_theta_0.5
    set: ["gravity=[0.046352, -9.80989]", "geometry.blocks.1.velocity=[1.255, 0.0]"]
columns: [shields_number, phi, phi_mpm, phi_wong_parker, phi_ratio_mpm, phi_ratio_wong_parker, sheet_thickness_over_d,
          sheet_thickness_over_d_sumer, q_w, depth_averaged_velocity, froude_number, q_s_change, q_w_change]
