# cases/pullout_line_element in plane strain, its root read from an RSML
# file in SmartRoot style (tests/data/rsml/straight_2d_smartroot.rsml: the same
# root, 30 mm long, 1 mm in radius, traced in pixels at 10 px/mm, y down).
problem: {name: pullout_rsml_2d, geometry: plane_strain}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [0, -0.04], size: [0.01, 0.04], cells: [4, 40],
       sides: {left: axis, right: outer, bottom: soil_base, top: soil_surface}}
  node_sets:
    soil_nodes: {min: [0, -0.04], max: [0.01, 0]}
bodies:
  soil:
    elements: soil
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    root: {rsml: ../../data/rsml/straight_2d_smartroot.rsml, young_modulus: 5.0e7, element: truss,
           cells_per_segment: 20}
interfaces:
  root_soil:
    scheme: {type: line_element, slave: root, master: soil, pressure: constant, confining_pressure: 1.0e4,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
    law: {model: mohr_coulomb, friction_coefficient: 0.45, cohesion: 1.0e4}
boundary_conditions:
  - {boundary: soil_nodes, displacement: {x: 0, y: 0}}     # rigid soil
  - {boundary: root_head, displacement: {y: "1.0e-3 * t"}}
steps:
  - {name: pull, end_time: 1, dt: 0.02, dt_max: 0.05}
output:
  directory: out/pullout_rsml_2d
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: interface_force, interface: root_soil, quantity: tangential_force}
    - {name: n_contact, interface: root_soil, quantity: n_contact}
    - {name: n_stick, interface: root_soil, quantity: n_stick}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
