# Pull-out of an elastic root from a rigid soil with the line_element scheme
# (axisymmetric): the scene of cases/pullout_axisymmetric, with the root as a
# chain of 60 trusses on the axis embedded in the soil cells instead of a
# meshed solid. Root radius r = 1 mm, embedded length L = 30 mm, E = 50 MPa;
# Mohr-Coulomb interface with cohesion c = 10 kPa and friction mu = 0.45 at a
# confining pressure p_0 = 10 kPa (the pressure the 1 um interference gives
# in cases/pullout_axisymmetric), tangential penalty k = 1e8 Pa/m: the
# interface shear spring of the shear-lag closed form (Cox 1952):
#   elastic head stiffness  K = E A beta tanh(beta L),  beta^2 = 2 pi r k / (E A)
#                             = 9.50 kN/m  (beta L = 1.90)
#   peak force              P = 2 pi r L (c + mu p_0) = 2.733 N
# The soil is rigid (every soil node fixed), as in the closed form.
problem: {name: pullout_line_element, geometry: axisymmetric}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [0, -0.04], size: [0.01, 0.04], cells: [4, 40],
       sides: {left: axis, right: outer, bottom: soil_base, top: soil_surface}}
  node_sets:
    soil_nodes: {min: [0, -0.04], max: [0.01, 0]}
bodies:
  soil:
    elements: soil
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    root: {polylines: [[[0, -0.03], [0, 0]]], radius: 1.0e-3, young_modulus: 5.0e7, element: truss,
           cells_per_segment: 60}
interfaces:
  root_soil:
    scheme: {type: line_element, slave: root, master: soil, pressure: constant, confining_pressure: 1.0e4,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
    law: {model: mohr_coulomb, friction_coefficient: 0.45, cohesion: 1.0e4}
boundary_conditions:
  - {boundary: soil_nodes, displacement: {x: 0, y: 0}}     # rigid soil
  - {boundary: root_head, displacement: {y: "1.0e-3 * t"}}
steps:
  - {name: pull, end_time: 1, dt: 0.02, dt_max: 0.05}
output:
  directory: out/pullout_line_element
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: interface_force, interface: root_soil, quantity: tangential_force}
    - {name: n_contact, interface: root_soil, quantity: n_contact}
    - {name: n_stick, interface: root_soil, quantity: n_stick}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
