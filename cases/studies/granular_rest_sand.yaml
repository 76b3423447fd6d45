# Issue 22's second material: a sand at 32 deg (mu_s = tan 32 deg = 0.625, mu_2 = 0.90, d = 0.5 mm; density, grain
# density, I0 and the elastic solid below yield as the beads of the shipped heaps), at rest below its friction angle
# (a 15 deg heap: no grain should move more than dl over 1 s) and relaxing from above it (a 45 deg wedge, 0.1 m high
# against the back wall: it should stop within 3 deg of 32 deg).  The two spacings of the beads' checks.
# Measured (session 14, 1 thread, 2-20 s each): docs/numerics.md, "Weighted by how much of the motion is noise".
# Session 19 (the hydrostatic p' smoothing, now the dry default; 1 thread, 3-43 s each): heaps 0.24 / 0.24 dl at
# most at 2.5 / 5 mm, the wedge +0.9 / +0.2 deg from 32 deg (with the kernel form: 0.69 / 0.76 dl, -5.2 / -4.1 deg);
# docs/numerics.md, "The surface grains' pressure".
# Run: wcmps study cases/studies/granular_rest_sand.yaml --workers 2   (~1 min on 2 cores)
study: granular_rest_sand
description: >
  The heaps at rest and relaxing of a sand at 32 deg (mu_s 0.625, mu_2 0.90, d 0.5 mm): a 15 deg heap and a
  45 deg wedge at dl = 2.5 and 5 mm.
set: [materials.beads.rheology.mu_s=0.625, materials.beads.rheology.mu_2=0.90,
      materials.beads.rheology.grain_diameter=0.0005]
variants:
  - name: heap_15deg_2.5mm
    base: ../granular_heap_at_rest.yaml
  - name: heap_15deg_5mm
    base: ../granular_heap_at_rest.yaml
    set: [numerics.dl=0.005]
  - name: wedge_45deg_2.5mm
    base: ../granular_heap_steep.yaml
    set: ["geometry.blocks.0.polygon=[[0.0, 0.0], [0.1, 0.0], [0.0, 0.1]]", "domain.hi=[0.25, 0.11]"]
  - name: wedge_45deg_5mm
    base: ../granular_heap_steep.yaml
    set: ["geometry.blocks.0.polygon=[[0.0, 0.0], [0.1, 0.0], [0.0, 0.1]]", "domain.hi=[0.25, 0.11]",
          numerics.dl=0.005]
columns: [displacement_median_over_dl, displacement_max_over_dl, slope_deg_final, slope_minus_friction_deg,
          max_speed_final_over_sqrt_gH]
