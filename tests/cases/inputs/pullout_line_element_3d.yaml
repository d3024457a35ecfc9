# 3-D variant of cases/pullout_line_element: the same root (r = 1 mm,
# L = 30 mm, E = 50 MPa, 60 trusses along y) embedded in a rigid box of hex8
# cells (x = z = 0 is a cell face, so the root runs along the edges of four
# cells). Shear lag as in the axisymmetric case (test_root_elements.cpp).
problem: {name: pullout_line_element_3d, geometry: solid}
mesh:
  generate:
    - {type: box, name: soil, origin: [-0.005, -0.04, -0.005], size: [0.01, 0.04, 0.01], cells: [2, 20, 2]}
  node_sets:
    soil_nodes: {min: [-0.005, -0.04, -0.005], max: [0.005, 0, 0.005]}
bodies:
  soil:
    elements: soil
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    root: {polylines: [[[0, -0.03, 0], [0, 0, 0]]], radius: 1.0e-3, young_modulus: 5.0e7, element_size: 5.0e-4}
interfaces:
  root_soil:
    scheme: {type: line_element, slave: root, master: soil, pressure: constant, confining_pressure: 1.0e4,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
    law: {model: mohr_coulomb, friction_coefficient: 0.45, cohesion: 1.0e4}
boundary_conditions:
  - {boundary: soil_nodes, displacement: {x: 0, y: 0, z: 0}}
  - {boundary: root_head, displacement: {y: "1.0e-3 * t"}}
steps:
  - {name: pull, end_time: 1, dt: 0.02, dt_max: 0.05}
output:
  directory: out/pullout_line_element_3d
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: interface_force, interface: root_soil, quantity: tangential_force}
    - {name: n_contact, interface: root_soil, quantity: n_contact}
    - {name: n_stick, interface: root_soil, quantity: n_stick}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
