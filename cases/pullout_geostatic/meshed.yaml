# The scene of line_element.yaml with the root meshed as a solid (quad4,
# neo_hookean, Poisson ratio 0 so it does not neck) in a hole of the soil,
# and the interface discretised by nts_stabilised. The soil's k0 stress
# pushes the hole wall onto the root, and the contact pressure is what the
# hole's closure gives. Lame's thick cylinders (plane strain, a long root)
# give it: the hole wall moves in by (S - p) R / (2 G) under the release of
# the horizontal stress S = K0 gamma z to the contact pressure p, the root
# (nu = 0) shrinks by p R / E_r, and the penetration is p / eps_N, so
#   p / S = 1 / (1 + 2 G / (R eps_N) + 2 G / E_r) = 1 / (1 + 0.00769 + 0.00077)
# with G = E / (2 (1 + nu)) = 3.846 MPa, R = 1 mm, eps_N = 1e12 Pa/m,
# E_r = 1e10 Pa: p = 0.99161 S, and the peak is 0.99161 x 0.12482 N
# = 0.12377 N. Below the root tip the hole wall is held radially (the soil
# that would be there). Same soil, root length, interface law and pull.
problem: {name: pullout_geostatic_meshed, geometry: axisymmetric, gravity: [0, -9.81]}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [1.0e-3, -0.15], size: [0.049, 0.15], cells: [16, 45], grading: [20, 1],
       sides: {left: hole, right: outer, bottom: soil_base, top: soil_surface}}
    - {type: rectangle, name: root, origin: [0, -0.1], size: [1.0e-3, 0.1], cells: [2, 60],
       sides: {left: axis, right: root_surface, bottom: root_tip, top: root_head}, share_nodes: false}
  node_sets:
    hole_below_tip: {min: [1.0e-3, -0.15], max: [1.0e-3, -0.1001]}
bodies:
  soil:
    elements: soil
    density: 1800
    initial_stress: {type: k0, k0: 0.5, surface_y: 0}
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    elements: root
    material: {model: neo_hookean, young_modulus: 1.0e10, poisson_ratio: 0.0}
interfaces:
  root_soil:
    scheme: {type: nts_stabilised, slave: root_surface, master: hole,
             normal_penalty: 1.0e12, tangential_penalty: 1.0e8}
    law: {model: mohr_coulomb, friction_coefficient: 0.45}
boundary_conditions:
  - {boundary: soil_base, displacement: {x: 0, y: 0}}
  - {boundary: outer, displacement: {x: 0}}
  - {boundary: hole_below_tip, displacement: {x: 0}}
  - {boundary: axis, displacement: {x: 0}}
  - {boundary: root_head, displacement: {y: 0}, until_step: gravity}
  - {boundary: root_head, displacement: {y: "2.0e-4 * (t - 1)"}, from_step: pull}
steps:
  - {name: gravity, end_time: 1, dt: 1}
  - {name: pull, end_time: 2, dt: 0.05, dt_max: 0.1}
output:
  directory: out/pullout_geostatic/meshed
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_contact, interface: root_soil, quantity: n_contact}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
