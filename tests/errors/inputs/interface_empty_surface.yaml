# A contact surface that is a side set without facets (a Gmsh physical group of
# curves with no elements).
# expect: interface_empty_surface\.yaml:12:48: error: interface 'contact' scheme: master surface 'top' has no facets
problem: {name: bad, geometry: plane_strain}
mesh: {file: interface_empty_surface.msh}
bodies:
  soil:
    elements: soil
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
interfaces:
  contact:
    scheme: {type: nts, slave: bottom, master: top}
    law: {model: mohr_coulomb, friction_coefficient: 0.3}
boundary_conditions:
  - {boundary: bottom, displacement: {x: 0, y: 0}}
