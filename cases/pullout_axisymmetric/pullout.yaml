# Pull-out of an elastic root from a rigid soil (axisymmetric): the scene of
# the shear-lag closed form (Cox 1952; here with an interface of shear
# stiffness k in place of a matrix, as for fibre pull-out, Gao, Mai & Cotterell
# 1988). A root of radius r = 1 mm and embedded length L = 30 mm, Young's
# modulus E = 50 MPa (Poisson ratio 0, so it does not neck away from the soil),
# is pulled at its head. The interface is Mohr-Coulomb with cohesion
# c = 10 kPa and friction 0.45, with tangential penalty k = 1e8 Pa/m: the
# interface shear spring of the closed form.
#   elastic head stiffness  K = E A beta tanh(beta L),  beta^2 = 2 pi r k / (E A)
#                             = 9.51 kN/m  (beta L = 1.90)
#   peak force              P = 2 pi r L (c + mu p) = c A + mu N (every point slipping)
# The root is 1 um wider than its hole: this interference (a confining
# pressure of about eps_N x 1 um = 10 kPa) keeps the interface closed, since
# a touching point with no pressure could open by round-off and lose its
# cohesion. The peak is then mu N + c A, N the interface normal force.
# Model no more than the scene needs: the axisymmetric section is exact for a
# straight root along its axis. 3-D: cases/pullout_3d.
problem: {name: pullout_axisymmetric, geometry: axisymmetric}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [1.0e-3, -0.03], size: [9.0e-3, 0.03], cells: [1, 45],
       sides: {left: hole, right: outer, bottom: soil_base, top: soil_surface}}
    - {type: rectangle, name: root, origin: [0, -0.03], size: [1.001e-3, 0.03], cells: [2, 60],
       sides: {left: axis, right: root_surface, bottom: root_tip, top: root_head}, share_nodes: false}
bodies:
  soil:
    elements: soil
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    elements: root
    material: {model: neo_hookean, young_modulus: 5.0e7, poisson_ratio: 0.0}
interfaces:
  root_soil:
    scheme: {type: nts_stabilised, slave: root_surface, master: hole,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
    law: {model: mohr_coulomb, friction_coefficient: 0.45, cohesion: 1.0e4}
boundary_conditions:
  - {boundary: hole, displacement: {x: 0, y: 0}}     # rigid soil
  - {boundary: outer, displacement: {x: 0, y: 0}}
  - {boundary: axis, displacement: {x: 0}}
  - {boundary: root_head, displacement: {y: "1.0e-3 * t"}}
steps:
  - {name: pull, end_time: 1, dt: 0.02, dt_max: 0.05}
output:
  directory: out/pullout_axisymmetric
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: interface_force, interface: root_soil, quantity: tangential_force}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_contact, interface: root_soil, quantity: n_contact}
    - {name: n_stick, interface: root_soil, quantity: n_stick}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
