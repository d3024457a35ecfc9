# Suction-controlled pull-out (thesis ch. 6; issue 13 item 3): a straight
# root, D = 2 mm, embedded L = 0.1 m, pulled from a confined soil whose
# matric suction s is held constant, with the Mohr-Coulomb-Vilar interface
# law (thesis ch. 5; Vilar 2006):
#   c(s) = c' + s / (a + b s),   a = 1/tan(phi'),   b = 1/(c_dry - c')
# with c' = 1 kPa, phi' = 30 deg, c_dry = 15 kPa, interface friction
# mu = 0.45. The soil is confined as in a pull-out box: weightless, under an
# isotropic stress p0 = 10 kPa (initial stress, held by a surcharge on the
# surface), so the interface pressure is p0 along the whole root and, with
# every point slipping,
#   P(s) = 2 pi r L (c(s) + mu p0)
#        = 9.3794 N at s = 50 kPa (this file); 3.4558 N at s = 0.
# The law is the thesis's (cohesion_onset: 0, eqs. 8-12): the pressure p0
# stays above 0.1 c(s) everywhere, so the regularised default would give the
# same numbers (README, "The thesis law").
# The root is a truss chain on the axis (line_element, pressure: soil: the
# interface pressure is the soil's stress at the root, here p0). The soil is
# linear elastic: the interface is the weak link (its strength, at most
# 18 kPa, is far below the soil's), and a soil whose own strength reads the
# suction is a later issue (unsaturated flow).
# Step 1 confines (nothing moves: the initial stress is in equilibrium with
# the surcharge); step 2 pulls the head 0.5 mm, about twice the
# displacement at which the last point slips.
#   rhizo run pullout.yaml                          (s = 50 kPa)
#   rhizo study ../studies/pullout_suction.yaml     (s = 0 ... 200 kPa)
problem: {name: pullout_suction, geometry: axisymmetric}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [0, -0.15], size: [0.05, 0.15], cells: [10, 45],
       sides: {left: axis, right: outer, bottom: soil_base, top: soil_surface}}
bodies:
  soil:
    elements: soil
    initial_stress: {type: isotropic, pressure: 1.0e4}
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    root: {polylines: [[[0, -0.1], [0, 0]]], radius: 1.0e-3, young_modulus: 1.0e9, element: truss,
           cells_per_segment: 50}
interfaces:
  root_soil:
    scheme: {type: line_element, slave: root, master: soil, pressure: soil,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e9}
    law: {model: mohr_coulomb_vilar, friction_coefficient: 0.45, cohesion_saturated: 1.0e3,
          friction_angle_effective: 30, cohesion_dry: 1.5e4, cohesion_onset: 0}
fields:
  suction: 5.0e4        # [Pa], u_a - u_w
boundary_conditions:
  - {boundary: soil_base, displacement: {x: 0, y: 0}}
  - {boundary: outer, displacement: {x: 0}}
  - {boundary: axis, displacement: {x: 0}}
  - {boundary: soil_surface, traction: {y: -1.0e4}}
  - {boundary: root_head, displacement: {y: 0}, until_step: confine}
  - {boundary: root_head, displacement: {y: "5.0e-4 * (t - 1)"}, from_step: pull}
steps:
  - {name: confine, end_time: 1, dt: 1}
  - {name: pull, end_time: 2, dt: 0.05, dt_max: 0.05}
output:
  directory: out/pullout_suction/pullout
  fields: {every: 5}
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_stick, interface: root_soil, quantity: n_stick}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
