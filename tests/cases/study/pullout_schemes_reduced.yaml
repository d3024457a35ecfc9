# A reduced cases/studies/pullout_schemes.yaml for the test (tests/cases/study/
# check_study.py): three schemes on the coarse mesh (10 cells along the root),
# pulled 1 mm, plus one variant that must fail: two Newton iterations per
# attempt and dt_min = dt, so its first increment cannot converge and cannot be
# cut back. Closed forms: cases/studies/pullout_schemes/reference.py.
study:
  combine: zip
  variations:
    - name: scheme
      key: interfaces.root_soil.scheme
      labels: [ntn, nts_stabilised, line_element, nts_stabilised_forced_failure]
      base: [../../../cases/studies/pullout_schemes/solid_root.yaml, ../../../cases/studies/pullout_schemes/solid_root.yaml,
             ../../../cases/studies/pullout_schemes/embedded_root.yaml, ../../../cases/studies/pullout_schemes/solid_root.yaml]
      values:
        - {type: ntn, slave: root_surface, master: hole, normal_penalty: 1.0e10, tangential_penalty: 1.0e8,
           match_tolerance: 0.05}
        - {type: nts_stabilised, slave: root_surface, master: hole, normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
        - {type: line_element, slave: root, master: soil, pressure: constant, confining_pressure: 8331.9,
           normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
        - {type: nts_stabilised, slave: root_surface, master: hole, normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
    - name: run
      keys: [mesh.generate.0.cells, "mesh.generate.1.cells?", "bodies.root.root.cells_per_segment?", steps,
             solver.newton.max_iterations]
      labels: [coarse, coarse, coarse, coarse_no_cutback]
      values:
        - [[1, 10], [2, 10], 10, [{name: pull, end_time: 1, dt: 0.02, dt_max: 0.05}], 25]
        - [[1, 10], [2, 10], 10, [{name: pull, end_time: 1, dt: 0.02, dt_max: 0.05}], 25]
        - [[1, 10], [2, 10], 10, [{name: pull, end_time: 1, dt: 0.02, dt_max: 0.05}], 25]
        - [[1, 10], [2, 10], 10, [{name: pull, end_time: 1, dt: 0.5, dt_min: 0.5, dt_max: 0.5}], 2]
  metrics:
    - {name: stiffness_error, initial_slope: pull_force, x: head_uy, reference: 9511.02}
    - {name: peak_error, peak: pull_force, reference: 2.594284}
  charts: {accuracy: peak_error, color: scheme, curves: {x: head_uy, y: pull_force}}
output: {directory: out/study_pullout_schemes_reduced}
