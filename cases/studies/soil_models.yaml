# mc_dp against modified_cam_clay on the same drained triaxial test
# (soil_models/triaxial.yaml), each at three time-step sizes, in one run. Both
# models end on the same critical state, syy = -3 sigma_3 = -300 kPa (closed
# forms in the base case); the metrics are the axial stress at 5 % and at 40 %
# shortening, its error against the critical state, wall time, iterations.
# What the charts show, with the numbers: soil_models.md.
#
#   rhizo study cases/studies/soil_models.yaml
study:
  base: soil_models/triaxial.yaml
  combine: product
  variations:
    - name: model
      key: bodies.soil.material
      labels: [mc_dp, cam_clay_nc, cam_clay_oc2]
      values:
        - {model: mc_dp, young_modulus: 2.0e7, poisson_ratio: 0.3, cohesion: 0, friction_angle: 30,
           dilatancy_angle: 0, elasticity: hencky}
        # normally consolidated (p_c0 = p0) and lightly overconsolidated (p_c0 = 2 p0)
        - {model: modified_cam_clay, lambda: 0.2, kappa: 0.04, critical_state_slope: 1.2,
           initial_void_ratio: 1.0, preconsolidation_pressure: 1.0e5, shear_modulus: 5.0e6}
        - {model: modified_cam_clay, lambda: 0.2, kappa: 0.04, critical_state_slope: 1.2,
           initial_void_ratio: 1.0, preconsolidation_pressure: 2.0e5, shear_modulus: 5.0e6}
    - name: dt
      keys: [steps.0.dt, steps.0.dt_max]
      values: [[0.04, 0.04], [0.01, 0.01], [0.0025, 0.0025]]
      labels: [dt_0.04, dt_0.01, dt_0.0025]
  metrics:
    - {name: syy_peak, peak: syy}
    - {name: syy_at_5pct, value_at: syy, time: 0.125}
    - {name: syy_end, value_at: syy, time: 1.0}
    - {name: critical_state_error, value_at: syy, time: 1.0, reference: -3.0e5}
  charts:
    accuracy: critical_state_error
    color: model
    curves: {x: axial_strain, y: syy, x_label: "top displacement [m] (1 m cube)",
             y_label: "axial Cauchy stress syy [Pa]"}
output: {directory: out/studies/soil_models}
