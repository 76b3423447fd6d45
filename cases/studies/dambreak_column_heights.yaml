# The water dam break of Koshizuka & Oka (1996) with its column lowered: 0.146 m wide and 0.292 m (n^2 = H0/a = 2, the
# case as shipped), 0.2 m (n^2 = 1.37) and 0.1 m high (n^2 = 0.68), at dl = a/20 = 7.3 mm to t = 0.2 s.
# Only the geometry changes.  The runs take the column from the geometry: the study leaves the analysis section's
# column_width and column_height to the scene (without that, wcmps validate warns that the base case's
# column_height = 0.292 m contradicts the mid and low columns, and the runs use the geometry's all the same).
# References: Martin & Moyce (1952) Tables 2 and 6 and the Koshizuka & Oka experiment are columns with n^2 = 2: the
# mid and low columns have none of them (summary.json metrics_skipped, 'skipped' in the table); every column's
# front is compared with Ritter's a + 2 sqrt(g H0) t with its own H0, an upper bound (docs/validation.md 1, 5.1).
# Run: wcmps study cases/studies/dambreak_column_heights.yaml --out runs/dambreak_column_heights --workers 2  (~10 s)
study: dambreak_column_heights
description: >
  The water dam break (a = 0.146 m, dl = 7.3 mm, to 0.2 s) with the column 0.292, 0.2 and 0.1 m high: the front
  against Martin & Moyce and Koshizuka & Oka where n^2 = H0/a = 2, against Ritter's front with each column's own
  depth for all three.
base: ../dambreak_water.yaml
set: [numerics.dl=0.0073, numerics.end_time=0.2, analysis.column_width=null, analysis.column_height=null]
variants:
  - name: high
    label: n^2 = 2 (the case as shipped)
    set: ["geometry.blocks.0.hi=[0.146, 0.292]"]
  - name: mid
    label: n^2 = 1.37
    set: ["geometry.blocks.0.hi=[0.146, 0.2]"]
  - name: low
    label: n^2 = 0.68
    set: ["geometry.blocks.0.hi=[0.146, 0.1]"]
columns: [front_rms_martin_moyce, front_rms_shifted_martin_moyce, front_rms_koshizuka_oka, height_rms_martin_moyce,
          front_over_ritter, front_speed_over_ritter, front_minus_ritter_max_over_H0, metrics_skipped]
