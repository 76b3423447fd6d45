# The Lajeunesse collapse (a = 0.6, dl = 2.5 mm) with each representation of the granular material:
#   paper_viscous     Herschel-Bulkley-Papanastasiou, mu0 = 1.5 Pa s, mu_max = 100 Pa s, explicit (the source paper)
#   implicit_mu1e4    the same, mu_max = 1e4 Pa s, implicit viscous step
#   elastic_hb        Herschel-Bulkley with an elastic solid below yield (model S1), mu0 = 1.5 Pa s
#   elastic_hb_mu0_0  the same without the consistency (mu0 = 0): friction alone
#   viscous_mu_i      regularised mu(I), Jop et al. (2006) glass beads, d = 1.15 mm, mu_max = 100 Pa s
#   elastic_mu_i      mu(I) with an elastic solid below yield (the case as shipped); then with the walls'
#                     no-slip line on the wall face (no_slip_face) and with free-slip walls
# Reference: R = 1.8 a = 1.08 (Lajeunesse 2005), 1.2 a = 0.72 (Lube 2005), H_f = H_i for a < 0.7.
# Run: wcmps study cases/studies/collapse_models.yaml --out runs/collapse_models   (~4-6 min on 2 cores)
study: collapse_models
description: >
  The Lajeunesse collapse at the shipped resolution with six representations of the beads: runout, final height,
  runout at T = 1, 2, 3 and the stopping time against the scaling laws.
# Pinned to the spacing and the p' smoothing its figures were measured with (session 19 moved the case to
# dl = 1.25 mm and dry scenes to the hydrostatic smoothing of Eq. 20).
set: [numerics.dl=0.0025, numerics.effective_pressure_smoothing=kernel]
base: ../granular_collapse_lajeunesse2005.yaml
variants:
  - name: paper_viscous
    set: ["materials.beads.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 22.0},
           papanastasiou_m: 50.0, mu_max: 100.0}"]
  - name: implicit_mu1e4
    set: ["materials.beads.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 22.0},
           papanastasiou_m: 50.0, mu_max: 1.0e4}", numerics.viscous_integration=implicit]
  - name: elastic_hb
    set: ["materials.beads.rheology={model: herschel_bulkley, consistency: 1.5, yield_stress: {friction_angle: 22.0},
           elasticity: {}}"]
  - name: elastic_hb_mu0_0
    set: ["materials.beads.rheology={model: herschel_bulkley, consistency: 0.0, yield_stress: {friction_angle: 22.0},
           elasticity: {}}"]
  - name: viscous_mu_i
    set: ["materials.beads.rheology={model: mu_i, grain_diameter: 0.00115, grain_density: 2500.0, mu_max: 100.0}"]
  - name: elastic_mu_i
    label: the case as shipped
  - name: elastic_mu_i_face
    label: shipped, no-slip on the wall face (M2)
    set: [geometry.walls.slip=no_slip_face]
  - name: elastic_mu_i_free_slip
    label: shipped, free-slip walls and floor
    set: [geometry.walls.slip=free_slip]
columns: [runout_R, runout_error_lajeunesse, runout_error_lube, final_height_over_Hi, runout_R_T1, runout_R_T2,
          runout_R_T3, stop_time_over_Tc, energy_growth]
