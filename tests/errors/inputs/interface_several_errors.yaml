# Every problem of every interface is reported in one run, not only the first.
# expect: interface_several_errors\.yaml:22:32: error: interface 'contact' scheme: unknown slave surface 'block_botom' \(did you mean 'block_bottom'\?\)
# expect: interface_several_errors\.yaml:22:78: error: interface 'contact' scheme: 'search_radius' = -1 is outside .0, inf\)
# expect: interface_several_errors\.yaml:23:54: error: interface 'contact' \(interface law 'mohr_coulomb'\): 'friction_coefficient' = -0\.3 is outside .0, inf\)
# expect: interface_several_errors\.yaml:26:59: error: interface 'second' \(interface law 'mohr_coulomb'\): unknown parameter 'cohesoin' \(did you mean 'cohesion'\?\)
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
    scheme: {type: nts, slave: block_botom, master: base_top, search_radius: -1}
    law: {model: mohr_coulomb, friction_coefficient: -0.3}
  second:
    scheme: {type: nts, slave: block_bottom, master: base_top}
    law: {model: mohr_coulomb, friction_coefficient: 0.3, cohesoin: 1.0e3}
boundary_conditions:
  - {boundary: base_bottom, displacement: {x: 0, y: 0}}
