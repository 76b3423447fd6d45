# What the shape an eroding bed takes costs the Fraccarollo & Capart front (session 17, issue 23): the bed held
# everywhere (no grain moves), flat or with one or three bumps one particle high (5 mm) and 1.5-2 cm long, where the
# shipped 5 mm run's bed stands one grain higher at t = 1 s (its grains per strip averaged over 9 strips, rounded);
# with and without the bed-shear wall function.  The shallow-water model with the same friction and the same bumps
# (analysis/mobile_bed_riemann.solve(bed_offset=...), fixed bed) moves its front at 1 s by 0.2 %.  The bed is not flat,
# so Ritter's front is not scored: compare front_m (the front's distance past the gate), and the water's momentum
# budget (summary.json momentum).  The bumpy variants name the analysis's bed thickness and water depth as the scene
# gives them (the top of the bumps), which front_m does not use.  docs/numerics.md, "What the eroded bed's shape
# costs the front".
# Run: wcmps study cases/studies/erosional_bed_bumps.yaml --workers 2   (6 runs of 11,512-11,523 particles,
#      about 3 min on 2 cores)
study: erosional_bed_bumps
description: >
  Fraccarollo & Capart at dl = 5 mm over a held bed: flat, one bump, the three bumps of the eroded bed; each with and
  without the bed shear.
base: ../erosional_dambreak_fraccarollo2002.yaml
# measured with the grains as particles (E3): the case's bed load (E7, session 20) would hold every grain
set: [materials.pvc_bed.erosion.critical_shields=1000.0, materials.pvc_bed.erosion.bed_load=none]
variants:
  - name: flat
    label: the bed held, flat
  - name: one_bump
    set: ["geometry.blocks=[{name: bed_upstream, material: pvc_bed, lo: [0.0, 0.0], hi: [1.1, 0.05]},
           {name: bed, material: pvc_bed, polygon: [[1.1, 0.0], [2.5, 0.0], [2.5, 0.05], [1.52, 0.05], [1.52, 0.055],
           [1.5, 0.055], [1.5, 0.05], [1.1, 0.05]]},
           {name: reservoir, material: water, lo: [0.0, 0.05], hi: [1.0, 0.15]}]",
          analysis.bed_thickness=0.055, analysis.water_depth=0.095]
  - name: three_bumps
    set: ["geometry.blocks=[{name: bed_upstream, material: pvc_bed, lo: [0.0, 0.0], hi: [1.1, 0.05]},
           {name: bed, material: pvc_bed, polygon: [[1.1, 0.0], [2.5, 0.0], [2.5, 0.05], [1.735, 0.05], [1.735, 0.055],
           [1.715, 0.055], [1.715, 0.05], [1.52, 0.05], [1.52, 0.055], [1.505, 0.055], [1.505, 0.05], [1.17, 0.05],
           [1.17, 0.055], [1.15, 0.055], [1.15, 0.05], [1.1, 0.05]]},
           {name: reservoir, material: water, lo: [0.0, 0.05], hi: [1.0, 0.15]}]",
          analysis.bed_thickness=0.055, analysis.water_depth=0.095]
  - name: flat_no_bed_shear
    set: [materials.pvc_bed.erosion.bed_shear=false]
  - name: one_bump_no_bed_shear
    set: [materials.pvc_bed.erosion.bed_shear=false,
          "geometry.blocks=[{name: bed_upstream, material: pvc_bed, lo: [0.0, 0.0], hi: [1.1, 0.05]},
           {name: bed, material: pvc_bed, polygon: [[1.1, 0.0], [2.5, 0.0], [2.5, 0.05], [1.52, 0.05], [1.52, 0.055],
           [1.5, 0.055], [1.5, 0.05], [1.1, 0.05]]},
           {name: reservoir, material: water, lo: [0.0, 0.05], hi: [1.0, 0.15]}]",
          analysis.bed_thickness=0.055, analysis.water_depth=0.095]
  - name: three_bumps_no_bed_shear
    set: [materials.pvc_bed.erosion.bed_shear=false,
          "geometry.blocks=[{name: bed_upstream, material: pvc_bed, lo: [0.0, 0.0], hi: [1.1, 0.05]},
           {name: bed, material: pvc_bed, polygon: [[1.1, 0.0], [2.5, 0.0], [2.5, 0.05], [1.735, 0.05], [1.735, 0.055],
           [1.715, 0.055], [1.715, 0.05], [1.52, 0.05], [1.52, 0.055], [1.505, 0.055], [1.505, 0.05], [1.17, 0.05],
           [1.17, 0.055], [1.15, 0.055], [1.15, 0.05], [1.1, 0.05]]},
           {name: reservoir, material: water, lo: [0.0, 0.05], hi: [1.0, 0.15]}]",
          analysis.bed_thickness=0.055, analysis.water_depth=0.095]
columns: [front_m_t0.25, front_m_t0.5, front_m_t0.75, front_m_t1, bed_rises_m_t1, mass_change_water]
