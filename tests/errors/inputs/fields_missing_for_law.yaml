# mohr_coulomb_vilar reads the external variable 'suction', and no field
# defines it: reported at the law's model key, with the fields: syntax.
# expect: fields_missing_for_law\.yaml:23:18: error: interface 'contact' law: interface law 'mohr_coulomb_vilar' needs the external field 'suction', which is not defined
# expect: fields:
# expect: suction: \{type: constant, value: 0\}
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
    law: {model: mohr_coulomb_vilar, friction_coefficient: 0.3, cohesion_saturated: 200,
          cohesion_dry: 3000, friction_angle_effective: 30}
boundary_conditions:
  - {boundary: base_bottom, displacement: {x: 0, y: 0}}
