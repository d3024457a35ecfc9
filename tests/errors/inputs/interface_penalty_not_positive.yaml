# Penalties must be > 0 (or 'auto'); both bad ones are reported.
# expect: interface_penalty_not_positive\.yaml:20:80: error: interface 'contact' scheme: 'normal_penalty' = 0 is outside \(0, inf\)
# expect: interface_penalty_not_positive\.yaml:20:103: error: interface 'contact' scheme: 'tangential_penalty' = .* is outside \(0, inf\)
problem: {name: bad, geometry: plane_strain}
mesh:
  generate:
    - {type: rectangle, name: base, origin: [0, -0.5], size: [2.0, 0.5], cells: [4, 1],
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
    scheme: {type: nts, slave: block_bottom, master: base_top, normal_penalty: 0, tangential_penalty: -1.0e9}
    law: {model: mohr_coulomb, friction_coefficient: 0.3}
boundary_conditions:
  - {boundary: base_bottom, displacement: {x: 0, y: 0}}
