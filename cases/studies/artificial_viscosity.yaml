# The Lajeunesse collapse (a = 0.6) with each form of the artificial viscosity alpha c0 dl (model M4, M4b, M4c;
# docs/numerics.md, "Artificial viscosity"), at dl = 2.5 and 1.25 mm:
#   laplacian        the source paper's: alpha = 0.02 in the viscous Laplacian (acts on shear too)
#   corrected_0.02   the Laplacian of u minus its quadratic reconstruction, alpha = 0.02
#   corrected        the same with alpha = 0.05 (the default of a scene without a Newtonian fluid)
#   bulk             a bulk viscosity on the rate of n*, alpha = 0.02
# Reference: R = 1.8 a = 1.08 (Lajeunesse 2005), H_f = H_i for a < 0.7; energy shares in each summary.json.
# The heaps: wcmps run cases/granular_heap_at_rest.yaml --set numerics.artificial_viscosity_form=FORM (and steep).
# Run: wcmps study cases/studies/artificial_viscosity.yaml --out runs/artificial_viscosity --workers 2  (~6 min)
study: artificial_viscosity
description: >
  The Lajeunesse collapse with the Laplacian, corrected and bulk artificial viscosity at two spacings: runout,
  final height and the share of the energy the numerical terms take.
# Pinned to the spacing and the p' smoothing its figures were measured with (session 19 moved the case to
# dl = 1.25 mm and dry scenes to the hydrostatic smoothing of Eq. 20).
set: [numerics.dl=0.0025, numerics.effective_pressure_smoothing=kernel]
base: ../granular_collapse_lajeunesse2005.yaml
resolutions: [0.0025, 0.00125]
variants:
  - name: laplacian
    set: [numerics.artificial_viscosity_form=laplacian, numerics.artificial_viscosity=0.02]
  - name: corrected_0.02
    set: [numerics.artificial_viscosity_form=corrected, numerics.artificial_viscosity=0.02]
  - name: corrected
    set: [numerics.artificial_viscosity_form=corrected]
  - name: bulk
    set: [numerics.artificial_viscosity_form=bulk, numerics.artificial_viscosity=0.02]
columns: [runout_R, runout_error_lajeunesse, final_height_over_Hi]
