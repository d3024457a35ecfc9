# A suction table whose times are not increasing: reported at the offending entry.
# expect: fields_table_not_increasing\.yaml:23:40: error: fields\.suction: 'time' must be increasing: 5 after 10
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
fields:
  suction: {type: table, time: [0, 10, 5], value: [0, 2.0e4, 5.0e3]}
boundary_conditions:
  - {boundary: base_bottom, displacement: {x: 0, y: 0}}
