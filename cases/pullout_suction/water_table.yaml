# Pull-out with a depth profile of suction (issue 13 item 3): a tap root,
# D = 2 mm, L = 0.5 m, in a soil at hydrostatic equilibrium with a water
# table 0.3 m below the surface, so that the suction grows linearly above it
# and the soil is saturated below it:
#   s(y) = gamma_w (y - y_w),  gamma_w = 9810 N/m3,  y_w = -0.3 m
# (s = 2.94 kPa at the surface; below the table s < 0, which
# mohr_coulomb_vilar counts as 0, c = c'). The interface law and the
# confinement are those of pullout.yaml (c' = 1 kPa, phi' = 30 deg,
# c_dry = 15 kPa, mu = 0.45, p0 = 10 kPa). The cohesion varies along the
# root, from c' at the tip to 2.51 kPa at the surface, and with every point
# slipping
#   P = 2 pi r ( int_{-L}^{0} c(s(y)) dy + mu p0 L )
#   int c dy = c' L + F(s_top) / gamma_w,  F(S) = S/b - (a/b^2) ln(1 + b S / a)
#     = 735.96 N/m, so P = 18.761 N (with p0).
# The soil stays weightless under its surcharge, so that only the cohesion
# varies with depth (the soil's weight adds mu K0 gamma pi D L^2 / 2, the
# scene of ../pullout_geostatic; the two superpose).
problem: {name: pullout_suction_water_table, geometry: axisymmetric}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [0, -0.6], size: [0.05, 0.6], cells: [10, 120],
       sides: {left: axis, right: outer, bottom: soil_base, top: soil_surface}}
bodies:
  soil:
    elements: soil
    initial_stress: {type: isotropic, pressure: 1.0e4}
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    root: {polylines: [[[0, -0.5], [0, 0]]], radius: 1.0e-3, young_modulus: 1.0e9, element: truss,
           cells_per_segment: 100}
interfaces:
  root_soil:
    scheme: {type: line_element, slave: root, master: soil, pressure: soil,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e9}
    law: {model: mohr_coulomb_vilar, friction_coefficient: 0.45, cohesion_saturated: 1.0e3,
          friction_angle_effective: 30, cohesion_dry: 1.5e4, cohesion_onset: 0}
fields:
  suction: {type: expression, value: "9810 * (y + 0.3)"}   # [Pa]; negative below the water table
boundary_conditions:
  - {boundary: soil_base, displacement: {x: 0, y: 0}}
  - {boundary: outer, displacement: {x: 0}}
  - {boundary: axis, displacement: {x: 0}}
  - {boundary: soil_surface, traction: {y: -1.0e4}}
  - {boundary: root_head, displacement: {y: 0}, until_step: confine}
  - {boundary: root_head, displacement: {y: "4.0e-3 * (t - 1)"}, from_step: pull}
steps:
  - {name: confine, end_time: 1, dt: 1}
  - {name: pull, end_time: 2, dt: 0.05, dt_max: 0.05}
output:
  directory: out/pullout_suction/water_table
  fields: {every: 5}
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_stick, interface: root_soil, quantity: n_stick}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
