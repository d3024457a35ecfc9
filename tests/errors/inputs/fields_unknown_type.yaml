# An unknown field type, one edit from a known one.
# expect: fields_unknown_type\.yaml:22:19: error: fields\.suction: 'type' = 'constnat' is not one of constant, table, expression, hdf5 \(did you mean 'constant'\?\)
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
    scheme: {type: nts, slave: block_bottom, master: base_top}
    law: {model: mohr_coulomb_vilar, friction_coefficient: 0.3, a: 1.7, b: 3.0e-4}
fields:
  suction: {type: constnat, value: 1.0e4}
boundary_conditions:
  - {boundary: base_bottom, displacement: {x: 0, y: 0}}
