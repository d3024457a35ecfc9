# Wet-dry pull-out (thesis ch. 6, "pull-out under dynamic suction"; issue 13
# item 3): the scene of pullout.yaml (D = 2 mm, L = 0.1 m, p0 = 10 kPa,
# mohr_coulomb_vilar with c' = 1 kPa, phi' = 30 deg, c_dry = 15 kPa,
# mu = 0.45), with the suction a table in time during one pull:
#   pull     t 1-2  head 0 -> 0.5 mm at s = 50 kPa      every point slips: P = L(50 kPa)
#   dry      t 2-3  head held, s 50 -> 200 kPa          the limit rises: every point sticks, P stays
#   wet      t 3-4  head held, s 200 -> 0               sticks while c(s) + mu p > the traction;
#                                                       once s < 50 kPa (t = 3.75) every point slips
#                                                       at once and P follows L(s) down to L(0)
#   repull   t 4-5  head 0.5 -> 1.0 mm, s 0 -> 50 kPa   slips again, P follows L(s) up
# with L(s) = 2 pi r L (c(s) + mu p), c(s) = c' + s / (a + b s).
# The end state (head at 1.0 mm, s = 50 kPa, every point slipping) is that of
# pullout.yaml's monotone pull: the soil and root are elastic and every point
# carries its limit, so the slip of every point must be the same (no slip is
# lost or gained on the way).
problem: {name: pullout_suction_wet_dry, geometry: axisymmetric}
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
  suction: {type: table, time: [1, 2, 3, 4, 5], value: [5.0e4, 5.0e4, 2.0e5, 0, 5.0e4]}   # [Pa]
boundary_conditions:
  - {boundary: soil_base, displacement: {x: 0, y: 0}}
  - {boundary: outer, displacement: {x: 0}}
  - {boundary: axis, displacement: {x: 0}}
  - {boundary: soil_surface, traction: {y: -1.0e4}}
  - {boundary: root_head, displacement: {y: 0}, until_step: confine}
  - {boundary: root_head, displacement: {y: "5.0e-4 * (min(t, 2) - 1 + max(t - 4, 0))"}, from_step: pull}
steps:
  - {name: confine, end_time: 1, dt: 1}
  - {name: pull, end_time: 2, dt: 0.05, dt_max: 0.05}
  - {name: dry, end_time: 3, dt: 0.05, dt_max: 0.05}
  - {name: wet, end_time: 4, dt: 0.05, dt_max: 0.05}
  - {name: repull, end_time: 5, dt: 0.05, dt_max: 0.05}
output:
  directory: out/pullout_suction/wet_dry
  fields: {every: 5}
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_stick, interface: root_soil, quantity: n_stick}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
