# Where the wall function of the erosion model (E2, E5) takes the water's speed, on the erosional dam break of
# Fraccarollo & Capart (2002) at dl = 10, 5, 2.5 mm:
#   first_particle   u* = kappa du / ln(30 z / k_s) at the lowest water particle, z ~ dl/2: the friction factor
#                    grows as dl falls (0.024 / 0.043 / 0.10 at 10 / 5 / 2.5 mm)
#   depth_averaged   u* = kappa du / ln(11 h / k_s) over the water depth h above the bed (Keulegan 1938): the same
#                    friction at every dl where the water moves as a plug
# Metrics: front / Ritter at the profile times, the mobilised area, the scour at the gate and the largest
# displacement of the sediment the water had not reached yet; the study adds the self-convergence of the bed and
# surface profiles against the finest spacing.
# Run: wcmps study cases/studies/shear_velocity.yaml --out runs/shear_velocity --workers 2
#      (~35 min on 2 cores: the 2.5 mm runs are ~15 min each on one core)
study: shear_velocity
description: >
  The erosional dam break with the wall function's log law at the first water particle or over the water depth.
base: ../erosional_dambreak_fraccarollo2002.yaml
# measured with the grains as particles (E3): the case's bed load (E7, session 20) would hold every grain
set: [materials.pvc_bed.erosion.bed_load=none]
variants:
  - name: first_particle
    set: [materials.pvc_bed.erosion.shear_velocity=first_particle]
  - name: depth_averaged
    set: [materials.pvc_bed.erosion.shear_velocity=depth_averaged]
resolutions: [0.01, 0.005, 0.0025]
columns: [front_over_ritter_t0.25, front_over_ritter_t0.5, front_over_ritter_t0.75, front_over_ritter_t1,
          mobile_sediment_m2_t1, scour_at_gate_max_m, ahead_sediment_max_displacement_over_dl]
