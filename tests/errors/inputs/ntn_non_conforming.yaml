# ntn ties coinciding nodes; here the base has 5 cells under a block of 2, so no node
# of the block (x = 0.5, 1.0, 1.5) has a partner on the base (x = 0, 0.4, ...).
# expect: ntn_non_conforming\.yaml:21:20: error: interface 'contact' scheme: contact scheme 'ntn': ntn needs conforming interface nodes, but the slave node at \(0\.5, 0\) \(slave node 1 of 3\) has no master node at its reference position
# expect: nearest is at \(0\.4, 0\)
problem: {name: bad, geometry: plane_strain}
mesh:
  generate:
    - {type: rectangle, name: base, origin: [0, -0.5], size: [2.0, 0.5], cells: [5, 1],
       sides: {bottom: base_bottom, top: base_top}}
    - {type: rectangle, name: block, origin: [0.5, 0], size: [1.0, 0.25], cells: [2, 1],
       sides: {bottom: block_bottom, top: block_top}, share_nodes: false}
bodies:
  base:
    elements: base
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  block:
    elements: block
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
interfaces:
  contact:
    scheme: {type: ntn, slave: block_bottom, master: base_top}
    law: {model: mohr_coulomb, friction_coefficient: 0.3}
boundary_conditions:
  - {boundary: base_bottom, displacement: {x: 0, y: 0}}
