# The suction-controlled pull-out of pullout.yaml with the root meshed as a
# solid in a hole and the thesis's MCV-NTS pairing (nts_stabilised; thesis
# ch. 6). Same root (D = 2 mm, L = 0.1 m, E = 1 GPa, Poisson ratio 0 so it
# does not neck away from the soil), soil, confinement p0 = 10 kPa and
# interface law (c' = 1 kPa, phi' = 30 deg, c_dry = 15 kPa, mu = 0.45) at
# s = 50 kPa.
# The hole closes onto the root as the confinement acts on its wall (the root
# carries no initial stress): Lame's estimate of pullout_geostatic's README,
#   p / p0 = 1 / (1 + 2G/(R eps_N) + 2G/E_r) = 0.98496
# with G = 3.846 MPa, R = 1 mm, eps_N = 1e12 Pa/m, E_r = 1 GPa. With every
# closed point slipping the pull force is the sum of A_i (c + mu p_i) over
# them, as for the line element.
# The law is the regularised one (cohesion_onset 0.1, the default), not the
# thesis's (0): pulled up, the soil corner at the hole mouth lifts off the
# root node next to it under that node's own cohesion, and with the
# cohesion jumping from c to 0 as the node opens there is no equilibrium
# (closed, it is pushed open; open, it is pressed closed). The thesis law
# stops at t = 1.061 (a head displacement of 0.03 mm) after 19 increments
# and cut-backs down to dt = 8e-7. With the onset the equilibrium sits on the
# ramp p_N < 0.1 c, and the run takes 21 increments with no cut-back
# (README, "The thesis law").
#   rhizo run meshed.yaml                      (about 6 s)
problem: {name: pullout_suction_meshed, geometry: axisymmetric}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [1.0e-3, -0.15], size: [0.049, 0.15], cells: [16, 45], grading: [20, 1],
       sides: {left: hole, right: outer, bottom: soil_base, top: soil_surface}}
    - {type: rectangle, name: root, origin: [0, -0.1], size: [1.0e-3, 0.1], cells: [2, 60],
       sides: {left: axis, right: root_surface, bottom: root_tip, top: root_head}, share_nodes: false}
  node_sets:
    hole_below_tip: {min: [1.0e-3, -0.15], max: [1.0e-3, -0.1001]}
bodies:
  soil:
    elements: soil
    initial_stress: {type: isotropic, pressure: 1.0e4}
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    elements: root
    material: {model: neo_hookean, young_modulus: 1.0e9, poisson_ratio: 0.0}
interfaces:
  root_soil:
    scheme: {type: nts_stabilised, slave: root_surface, master: hole,
             normal_penalty: 1.0e12, tangential_penalty: 1.0e9}
    law: {model: mohr_coulomb_vilar, friction_coefficient: 0.45, cohesion_saturated: 1.0e3,
          friction_angle_effective: 30, cohesion_dry: 1.5e4, cohesion_onset: 0.1}
fields:
  suction: 5.0e4        # [Pa], u_a - u_w
boundary_conditions:
  - {boundary: soil_base, displacement: {x: 0, y: 0}}
  - {boundary: outer, displacement: {x: 0}}
  - {boundary: hole_below_tip, displacement: {x: 0}}
  - {boundary: axis, displacement: {x: 0}}
  - {boundary: soil_surface, traction: {y: -1.0e4}}
  - {boundary: root_head, displacement: {y: 0}, until_step: confine}
  - {boundary: root_head, displacement: {y: "5.0e-4 * (t - 1)"}, from_step: pull}
steps:
  - {name: confine, end_time: 1, dt: 1}
  - {name: pull, end_time: 2, dt: 0.05, dt_max: 0.05}
output:
  directory: out/pullout_suction/meshed
  fields: {every: 5}
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_stick, interface: root_soil, quantity: n_stick}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
