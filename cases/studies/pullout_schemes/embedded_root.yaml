# Base case of cases/studies/pullout_schemes.yaml for the line_element scheme:
# the root of solid_root.yaml as a chain of 2-node trusses on the axis,
# embedded in the soil cells (cases/pullout_line_element, same data). The
# confining pressure is given: p = eps_N delta / (1 + eps_N r / E) = 8331.9 Pa that the interference gives the
# meshed root (solid_root.yaml), so the four schemes share one closed form.
# Soil: the rigid block around the root (every soil node fixed), one cell
# across and as many cells along the root as the root has elements (the study
# varies both).
problem: {name: pullout_embedded_root, geometry: axisymmetric}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [0, -0.03], size: [0.01, 0.03], cells: [1, 30],
       sides: {left: axis, right: outer, bottom: soil_base, top: soil_surface}}
  node_sets:
    soil_nodes: {min: [0, -0.03], max: [0.01, 0]}
bodies:
  soil:
    elements: soil
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    root: {polylines: [[[0, -0.03], [0, 0]]], radius: 1.001e-3, young_modulus: 5.0e7, element: truss,
           cells_per_segment: 30}
interfaces:
  root_soil:
    scheme: {type: line_element, slave: root, master: soil, pressure: constant, confining_pressure: 8331.9,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
    law: {model: mohr_coulomb, friction_coefficient: 0.45, cohesion: 1.0e4}
boundary_conditions:
  - {boundary: soil_nodes, displacement: {x: 0, y: 0}}     # rigid soil
  - {boundary: root_head, displacement: {y: "1.0e-3 * t"}}
steps:
  - {name: pull, end_time: 1, dt: 0.02, dt_max: 0.05}
  - {name: pull_out, end_time: 15, dt: 0.05, dt_max: 0.25}
solver:
  newton: {max_iterations: 25}   # the default; here so a study can vary it
output:
  directory: out/pullout_embedded_root
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_contact, interface: root_soil, quantity: n_contact}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
