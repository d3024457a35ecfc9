# The frictional-cohesive sliding block of sliding_block.yaml in 3-D: the
# same 1 m x 0.25 m block section, now 1 m deep (A = 1 m x 1 m), on a base
# twice as wide and deep, with non-matching meshes (10 x 10 block facets on
# 13 x 13 base facets). Node-to-facet contact on Q4 facets. Pressure p =
# 10 kPa, so N = p A = 10 kN and T_crit = mu N + c A = 0.3 * 1e4 + 1e3 =
# 4000 N once every point slips; then pulled back (stick again, with a
# permanent offset) and dragged the other way (T = -T_crit).
#
# Every block node above the interface follows the prescribed horizontal
# motion (x) and is held in z, so the block cannot tilt or drift sideways;
# its vertical motion (y) is free.
problem: {name: sliding_block_3d, geometry: solid}
mesh:
  generate:
    - {type: box, name: base, origin: [0, -0.5, 0], size: [2.0, 0.5, 2.0], cells: [13, 4, 13],
       sides: {bottom: base_bottom, top: base_top}}
    - {type: box, name: block, origin: [0.5, 0, 0.5], size: [1.0, 0.25, 1.0], cells: [10, 3, 10],
       sides: {bottom: block_bottom, top: block_top}, share_nodes: false}
  node_sets:
    drag: {min: [0.49, 1.0e-6, 0.49], max: [1.51, 0.26, 1.51]}   # every block node above the interface
bodies:
  base:
    elements: base
    material: {model: neo_hookean, young_modulus: 1.0e7, poisson_ratio: 0.3}
  block:
    elements: block
    material: {model: neo_hookean, young_modulus: 1.0e7, poisson_ratio: 0.3}
interfaces:
  block_on_base:
    scheme: {type: nts_stabilised, slave: block_bottom, master: base_top,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e9}
    law: {model: mohr_coulomb, friction_coefficient: 0.3, cohesion: 1.0e3}
boundary_conditions:
  - {boundary: base_bottom, displacement: {x: 0, y: 0, z: 0}}
  - {boundary: base_top, displacement: {x: 0, y: 0, z: 0}}   # a rigid, flat base: the closed form's assumption
  - {boundary: block_top, traction: {y: "-1.0e4 * min(t, 1)"}}
  - {boundary: drag, displacement: {z: 0}}
  - {boundary: drag, displacement: {x: 0}, until_step: press}
  - {boundary: drag, displacement: {x: "1.0e-3 * (t - 1)"}, from_step: drag, until_step: drag}
  - {boundary: drag, displacement: {x: "1.0e-3 - 1.0e-5 * (t - 2)"}, from_step: back, until_step: back}
  - {boundary: drag, displacement: {x: "0.99e-3 - 1.0e-3 * (t - 3)"}, from_step: reverse}
steps:
  - {name: press, end_time: 1, dt: 0.5}
  - {name: drag, end_time: 2, dt: 0.1}
  - {name: back, end_time: 3, dt: 0.5}
  - {name: reverse, end_time: 4, dt: 0.1}
output:
  directory: out/sliding_block_3d
  history:
    - {name: T, reaction: drag, component: x}
    - {name: N, interface: block_on_base, quantity: normal_force}
    - {name: T_interface, interface: block_on_base, quantity: tangential_force}
    - {name: n_contact, interface: block_on_base, quantity: n_contact}
    - {name: n_stick, interface: block_on_base, quantity: n_stick}
    - {name: n_slip, interface: block_on_base, quantity: n_slip}
    - {name: ux_top, displacement: block_top, component: x}
    - {name: ux_bottom, displacement: block_bottom, component: x}
