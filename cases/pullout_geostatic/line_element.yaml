# Pull-out of a straight root embedded as a line element (truss chain on the
# axis, axisymmetric) from an elastic soil under its own weight with a k0
# initial stress; the interface pressure is the soil's stress around the root
# (line_element `pressure: soil`, issue 16 item 3), so it grows with depth:
#   p(z) = K0 gamma z,    tau_max(z) = mu K0 gamma z          (no cohesion)
#   peak force  P = int_0^L mu K0 gamma z (pi D) dz = mu K0 gamma pi D L^2 / 2
# with D = 2 mm, L = 0.1 m, mu = 0.45, K0 = 0.5, gamma = rho g = 1800 x 9.81:
#   P = 0.45 x 0.5 x 17658 x pi x 0.002 x 0.01 / 2 = 0.12482 N.
# Step 1 applies gravity to the k0 state (in equilibrium: nothing moves);
# step 2 pulls the head 0.2 mm, about 50 times the largest stick-slip
# displacement tau_max(L)/k = 4 um, so every point slides at the end.
problem: {name: pullout_geostatic_line_element, geometry: axisymmetric, gravity: [0, -9.81]}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [0, -0.15], size: [0.05, 0.15], cells: [10, 45],
       sides: {left: axis, right: outer, bottom: soil_base, top: soil_surface}}
bodies:
  soil:
    elements: soil
    density: 1800
    initial_stress: {type: k0, k0: 0.5, surface_y: 0}
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    root: {polylines: [[[0, -0.1], [0, 0]]], radius: 1.0e-3, young_modulus: 1.0e9, element: truss,
           cells_per_segment: 60}
interfaces:
  root_soil:
    scheme: {type: line_element, slave: root, master: soil, pressure: soil,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
    law: {model: mohr_coulomb, friction_coefficient: 0.45}
boundary_conditions:
  - {boundary: soil_base, displacement: {x: 0, y: 0}}
  - {boundary: outer, displacement: {x: 0}}
  - {boundary: axis, displacement: {x: 0}}
  - {boundary: root_head, displacement: {y: 0}, until_step: gravity}
  - {boundary: root_head, displacement: {y: "2.0e-4 * (t - 1)"}, from_step: pull}
steps:
  - {name: gravity, end_time: 1, dt: 1}
  - {name: pull, end_time: 2, dt: 0.05, dt_max: 0.1}
output:
  directory: out/pullout_geostatic/line_element
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
