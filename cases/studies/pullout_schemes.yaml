# Four interface schemes on the same root pull-out, at three mesh sizes, in
# one run (issue 5):
#   ntn             node-to-node, conforming meshes, paired once
#   nts             classic node-to-segment
#   nts_stabilised  node-to-segment with a smooth normal field and hysteresis
#   line_element    the root as embedded 2-node trusses
# The scene (pullout_schemes/solid_root.yaml; embedded_root.yaml for
# line_element) is the axisymmetric pull-out of cases/pullout_axisymmetric,
# pulled 15 mm, half the embedded length, so the root leaves its hole.
# Closed forms (pullout_schemes/reference.py; shear lag, Cox 1952):
#   initial stiffness  K = E A beta tanh(beta L) = 9511.0 N/m
#   peak force         P = 2 pi r L (c + mu p)   = 2.5943 N
#   curves             P(u) with progressive slip and the root leaving its
#                      hole (closed_form_exit.csv; peak 2.5616 N at 0.385 mm),
#                      or kept in it (closed_form_no_exit.csv)
#   large slip         closed_form_exit.csv from u = 1 mm on (large_slip.csv)
# What the charts show, with the numbers: pullout_schemes.md.
#
#   rhizo study cases/studies/pullout_schemes.yaml
study:
  combine: product
  variations:
    - name: scheme
      key: interfaces.root_soil.scheme
      labels: [ntn, nts, nts_stabilised, line_element]
      base: [pullout_schemes/solid_root.yaml, pullout_schemes/solid_root.yaml,
             pullout_schemes/solid_root.yaml, pullout_schemes/embedded_root.yaml]
      values:
        - {type: ntn, slave: root_surface, master: hole, normal_penalty: 1.0e10, tangential_penalty: 1.0e8,
           match_tolerance: 0.05}   # the root surface is 1 um outside the hole: within 5 % of a cell
        - {type: nts, slave: root_surface, master: hole, normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
        - {type: nts_stabilised, slave: root_surface, master: hole, normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
        - {type: line_element, slave: root, master: soil, pressure: constant, confining_pressure: 8331.9,
           normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
    # Cells along the root, the same for the root and the soil (a conforming
    # interface); '?' keys are set where the base case has them.
    - name: mesh
      keys: [mesh.generate.0.cells, "mesh.generate.1.cells?", "bodies.root.root.cells_per_segment?"]
      values: [[[1, 10], [2, 10], 10], [[1, 30], [2, 30], 30], [[1, 90], [2, 90], 90]]
      labels: [coarse_10, medium_30, fine_90]
  metrics:
    - {name: stiffness, initial_slope: pull_force, x: head_uy}
    - {name: stiffness_error, initial_slope: pull_force, x: head_uy, reference: 9511.0}
    - {name: peak_force, peak: pull_force}
    - {name: peak_error, peak: pull_force, reference: 2.5943}
    - {name: force_at_15mm, value_at: pull_force, time: 15}
    - {name: large_slip_error, curve: pull_force, x: head_uy, reference_csv: pullout_schemes/large_slip.csv}
  charts:
    accuracy: [stiffness_error, peak_error, large_slip_error]
    color: scheme
    curves:
      x: head_uy
      y: pull_force
      x_label: "head displacement [m]"
      y_label: "pull force [N]"
      reference_csv: [pullout_schemes/closed_form_exit.csv, pullout_schemes/closed_form_no_exit.csv]
      reference_label: ["closed form (shear lag), the root leaving its hole",
                        "closed form, the whole root kept in its hole"]
      zoom_x: 1.0e-3
output: {directory: out/studies/pullout_schemes}
