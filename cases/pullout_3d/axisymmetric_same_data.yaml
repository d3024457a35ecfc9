# The scene of pullout_3d.yaml, axisymmetric: the same root, soil column,
# interface, interference, boundary conditions and pull (README.md compares
# the two). It differs from cases/pullout_axisymmetric/pullout.yaml in that
# the soil is elastic (fixed on its outer surface and base, not rigid) and the
# pull is 4 mm instead of 1 mm.
problem: {name: pullout_3d_axisymmetric, geometry: axisymmetric}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [1.0e-3, -0.03], size: [9.0e-3, 0.03], cells: [12, 60],
       sides: {left: hole, right: outer, bottom: soil_base, top: soil_surface}}
    - {type: rectangle, name: root, origin: [0, -0.03], size: [1.001e-3, 0.03], cells: [2, 60],
       sides: {left: axis, right: root_surface, bottom: root_tip, top: root_head}, share_nodes: false}
bodies:
  soil:
    elements: soil
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    elements: root
    material: {model: neo_hookean, young_modulus: 5.0e7, poisson_ratio: 0.0}
interfaces:
  root_soil:
    scheme: {type: nts_stabilised, slave: root_surface, master: hole,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
    law: {model: mohr_coulomb, friction_coefficient: 0.45, cohesion: 1.0e4}
boundary_conditions:
  - {boundary: outer, displacement: {x: 0, y: 0}}
  - {boundary: soil_base, displacement: {y: 0}}
  - {boundary: axis, displacement: {x: 0}}
  - {boundary: root_head, displacement: {y: "4.0e-3 * t"}}
steps:
  - {name: pull, end_time: 1, dt: 0.02, dt_max: 0.1}
output:
  directory: out/pullout_3d_axisymmetric
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: interface_force, interface: root_soil, quantity: tangential_force}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_contact, interface: root_soil, quantity: n_contact}
    - {name: n_stick, interface: root_soil, quantity: n_stick}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
