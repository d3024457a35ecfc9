# The flagship (issue 13 item 4): the thesis's pull-out scene, a root pulled
# from a plastic soil under its own weight through a suction-dependent
# interface (thesis ch. 6). Axisymmetric; a straight root, D = 2 mm,
# embedded L = 0.1 m, E = 1 GPa, a truss chain on the axis embedded as a
# line element whose interface pressure is the soil's stress
# (pressure: soil).
# Soil: mc_dp (Mohr-Coulomb yield, Drucker-Prager potential), a stiff clayey
# soil: E = 10 MPa, nu = 0.3, c = 20 kPa, phi = 25 deg, psi = 5 deg,
# rho = 1800 kg/m3, starting from a geostatic k0 state (K0 = 0.5, surface at
# y = 0).
# Interface: mohr_coulomb_vilar, the thesis law (cohesion_onset 0), at a
# matric suction s = 20 kPa: c(s) = c' + s / (a + b s) = 7.328 kPa with
# c' = 1 kPa, phi' = 30 deg, c_dry = 15 kPa (Vilar 2006), friction mu = 0.45.
# The interface (at most 7.7 kPa) is weaker than the soil (at least 20 kPa in
# shear), so the soil stays elastic (no plastic point: the history's eps_p)
# and, with every point slipping, the pull force is
#   P = 2 pi r L c(s) + mu N                                  (N the interface normal force)
#     ~ 2 pi r L c(s) + mu K0 gamma pi D L^2 / 2 = 4.6042 + 0.1248 = 4.729 N
# (the second line with the k0 pressure; the pull drags the soil up and
# lowers it near the surface, README). Step 1 applies gravity to the k0
# state, step 2 pulls the head 0.5 mm.
#   rhizo run plastic_mcv.yaml        (about 1 s)
problem: {name: pullout_geostatic_plastic_mcv, geometry: axisymmetric, gravity: [0, -9.81]}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [0, -0.15], size: [0.05, 0.15], cells: [10, 45],
       sides: {left: axis, right: outer, bottom: soil_base, top: soil_surface}}
bodies:
  soil:
    elements: soil
    density: 1800
    initial_stress: {type: k0, k0: 0.5, surface_y: 0}
    material: {model: mc_dp, young_modulus: 1.0e7, poisson_ratio: 0.3, cohesion: 2.0e4, friction_angle: 25,
               dilatancy_angle: 5}
  root:
    root: {polylines: [[[0, -0.1], [0, 0]]], radius: 1.0e-3, young_modulus: 1.0e9, element: truss,
           cells_per_segment: 60}
interfaces:
  root_soil:
    scheme: {type: line_element, slave: root, master: soil, pressure: soil,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e9}
    law: {model: mohr_coulomb_vilar, friction_coefficient: 0.45, cohesion_saturated: 1.0e3,
          friction_angle_effective: 30, cohesion_dry: 1.5e4, cohesion_onset: 0}
fields:
  suction: 2.0e4        # [Pa], u_a - u_w
boundary_conditions:
  - {boundary: soil_base, displacement: {x: 0, y: 0}}
  - {boundary: outer, displacement: {x: 0}}
  - {boundary: axis, displacement: {x: 0}}
  - {boundary: root_head, displacement: {y: 0}, until_step: gravity}
  - {boundary: root_head, displacement: {y: "5.0e-4 * (t - 1)"}, from_step: pull}
steps:
  - {name: gravity, end_time: 1, dt: 1}
  - {name: pull, end_time: 2, dt: 0.05, dt_max: 0.05}
output:
  directory: out/pullout_geostatic/plastic_mcv
  fields: {every: 5}
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_stick, interface: root_soil, quantity: n_stick}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
    - {name: eps_p, state: soil, variable: equivalent_plastic_strain}
