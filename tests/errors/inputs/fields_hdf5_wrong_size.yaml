# An hdf5 field must hold one value per mesh node (16 here); the dataset has 10.
# expect: fields_hdf5_wrong_size\.yaml:23:84: error: fields\.suction: dataset 'too_short' of '\.\./\.\./data/fields/suction_sliding_block\.h5' has 10 values, but the mesh has 16 nodes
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
  suction: {type: hdf5, file: ../../data/fields/suction_sliding_block.h5, dataset: too_short}
boundary_conditions:
  - {boundary: base_bottom, displacement: {x: 0, y: 0}}
