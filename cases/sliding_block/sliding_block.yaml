# Frictional-cohesive sliding block (plane strain): an elastic block pressed
# onto an elastic base by a uniform pressure p, then dragged sideways. Once
# every point of the interface slips, the tangential force is the
# Mohr-Coulomb limit  T_crit = mu N + c A  (N = p A, A = block width x
# thickness): thesis eq. 8 summed over the interface. The block is then
# pulled back a little (it sticks again, with a permanent offset), and then
# further, so that it slides the other way (T = -T_crit).
#
# Every block node above the interface follows the prescribed horizontal
# motion, so the block cannot tilt; its vertical motion is free. The drag
# force T is the horizontal reaction on those nodes.
problem: {name: sliding_block, geometry: plane_strain, thickness: 1.0}
mesh:
  generate:
    - {type: rectangle, name: base, origin: [0, -0.5], size: [2.0, 0.5], cells: [13, 4],
       sides: {bottom: base_bottom, top: base_top}}
    - {type: rectangle, name: block, origin: [0.5, 0], size: [1.0, 0.25], cells: [10, 3],
       sides: {bottom: block_bottom, top: block_top}, share_nodes: false}
  node_sets:
    drag: {min: [0.49, 1.0e-6], max: [1.51, 0.26]}   # every block node above the interface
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
  - {boundary: base_bottom, displacement: {x: 0, y: 0}}
  - {boundary: base_top, displacement: {x: 0, y: 0}}     # a rigid, flat base: the closed form's assumption
  - {boundary: block_top, traction: {y: "-1.0e4 * min(t, 1)"}}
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
  directory: out/sliding_block
  history:
    - {name: T, reaction: drag, component: x}
    - {name: N, interface: block_on_base, quantity: normal_force}
    - {name: T_interface, interface: block_on_base, quantity: tangential_force}
    - {name: n_contact, interface: block_on_base, quantity: n_contact}
    - {name: n_stick, interface: block_on_base, quantity: n_stick}
    - {name: n_slip, interface: block_on_base, quantity: n_slip}
    - {name: ux_top, displacement: block_top, component: x}
    - {name: ux_bottom, displacement: block_bottom, component: x}
