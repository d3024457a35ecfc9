# A cantilevered root beam (element: beam, rotation-free; fem/RootElement.h):
# length L = 0.1 m, radius R = 1 mm (I = pi R^4 / 4), E = 50 MPa, built in at
# x = 0 and pulled sideways at its tip by a prescribed deflection (the tip's
# x stays free, so the reaction is the vertical tip load P). No soil: the
# block 'ground' is only there because a case needs a mesh, and is fixed.
# Euler-Bernoulli: P = 3 E I delta / L^3 (small deflection); the large-
# deflection elastica (Mattiasson 1981) in test_root_elements.cpp.
problem: {name: root_cantilever, geometry: plane_strain}
mesh:
  generate:
    - {type: rectangle, name: ground, origin: [-0.02, -0.02], size: [0.01, 0.01], cells: [1, 1],
       sides: {bottom: ground_base}}
bodies:
  ground:
    elements: ground
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    root: {polylines: [[[0, 0], [0.1, 0]]], radius: 1.0e-3, young_modulus: 5.0e7, element: beam,
           cells_per_segment: 40, clamped: [[0, 0]]}
boundary_conditions:
  - {boundary: ground_base, displacement: {x: 0, y: 0}}
  - {boundary: root_head, displacement: {x: 0, y: 0}}
  - {boundary: root_end, displacement: {y: "1.0e-4 * t"}}
steps:
  - {name: bend, end_time: 1, dt: 0.5}
output:
  directory: out/root_cantilever
  history:
    - {name: tip_force, reaction: root_end, component: y}
    - {name: tip_uy, displacement: root_end, component: y}
    - {name: tip_ux, displacement: root_end, component: x}
