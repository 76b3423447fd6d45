# The dynamic effective pressure (model Eq. 20) smoothed over every neighbour (kernel, the default) or over material
# neighbours carried along the hydrostatic gradient (hydrostatic, docs/model.md), on the dry granular cases at their
# shipped spacing (dl = 2.5 mm): the heap at rest, the steep heap, the layer at rest and the Lajeunesse collapse.
# Measured (2-core machine, 2 Dask workers, 18-43 s each): heap at rest max displacement 0.88 -> 0.35 dl; steep heap
# final slope 20.7 -> 22.8 deg (friction angle 20.9); layer p' L2 0.171 -> 0.152, vertical stress L2 0.082 -> 0.119;
# collapse R 0.867 -> 0.931 (experiment 1.08), H_f/H_i 0.959 -> 0.967.  docs/numerics.md, "A bed that should rest".
# Session 19 (corrected damping, M11; 1 thread): heap at rest 0.86 -> 0.24 dl, steep heap 19.3 -> 22.2 deg, layer
# vertical stress L2 0.038 -> 0.050 and p' L2 0.227 -> 0.206, collapse R 1.030 -> 0.966; the hydrostatic form is now
# the default of dry scenes (docs/numerics.md, "The surface grains' pressure").
# Run: wcmps study cases/studies/pressure_smoothing.yaml --workers 2   (~3 min)
study: pressure_smoothing
description: >
  Kernel against hydrostatic smoothing of the dynamic effective pressure on the dry granular cases.
base: ../granular_heap_at_rest.yaml
variants:
  - {name: heap_rest_kernel, base: ../granular_heap_at_rest.yaml, set: [numerics.effective_pressure_smoothing=kernel]}
  - {name: heap_rest_hydrostatic, base: ../granular_heap_at_rest.yaml, set: [numerics.effective_pressure_smoothing=hydrostatic]}
  - {name: heap_steep_kernel, base: ../granular_heap_steep.yaml, set: [numerics.effective_pressure_smoothing=kernel]}
  - {name: heap_steep_hydrostatic, base: ../granular_heap_steep.yaml, set: [numerics.effective_pressure_smoothing=hydrostatic]}
  - {name: layer_kernel, base: ../granular_layer_at_rest.yaml, set: [numerics.effective_pressure_smoothing=kernel]}
  - {name: layer_hydrostatic, base: ../granular_layer_at_rest.yaml, set: [numerics.effective_pressure_smoothing=hydrostatic]}
  - {name: collapse_kernel, base: ../granular_collapse_lajeunesse2005.yaml, set: [numerics.dl=0.0025, numerics.effective_pressure_smoothing=kernel]}
  - {name: collapse_hydrostatic, base: ../granular_collapse_lajeunesse2005.yaml, set: [numerics.dl=0.0025, numerics.effective_pressure_smoothing=hydrostatic]}
columns: [displacement_median_over_dl, displacement_max_over_dl, slope_deg_final, vertical_stress_l2_rel, p_eff_l2_rel,
          runout_R, final_height_over_Hi]
