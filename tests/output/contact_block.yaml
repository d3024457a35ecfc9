# A block pressed onto a base and dragged until it slips (plane strain,
# classic node-to-segment contact, Mohr-Coulomb friction): a small run whose
# fields.xdmf must hold a consistent interface grid (tests/output): open,
# stick and slip points, gathered from every rank.
problem: {name: contact_block, geometry: plane_strain, thickness: 1.0}
mesh:
  generate:
    - {type: rectangle, name: base, origin: [0, -0.5], size: [2.0, 0.5], cells: [7, 2],
       sides: {bottom: base_bottom, top: base_top}}
    - {type: rectangle, name: block, origin: [0.5, 0], size: [1.0, 0.25], cells: [4, 1],
       sides: {bottom: block_bottom, top: block_top}, share_nodes: false}
  node_sets:
    drag: {min: [0.49, 1.0e-6], max: [1.51, 0.26]}   # every block node above the interface
bodies:
  base:
    elements: base
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  block:
    elements: block
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
interfaces:
  block_on_base:
    scheme: {type: nts, slave: block_bottom, master: base_top}
    law: {model: mohr_coulomb, friction_coefficient: 0.3}
boundary_conditions:
  - {boundary: base_bottom, displacement: {x: 0, y: 0}}
  - {boundary: block_top, traction: {y: "-1.0e4 * min(t, 1)"}}
  - {boundary: drag, displacement: {x: 0}, until_step: press}
  - {boundary: drag, displacement: {x: "1.0e-3 * (t - 1)"}, from_step: drag}
steps:
  - {name: press, end_time: 1, dt: 1}
  - {name: drag, end_time: 2, dt: 0.5}
output:
  directory: out
  history:
    - {name: n_slip, interface: block_on_base, quantity: n_slip}
    - {name: N, interface: block_on_base, quantity: normal_force}
