# Serial against 2 ranks with contact AND plasticity (issue 14 item 2;
# tests/cases/CMakeLists.txt mpi.serial_equals_parallel_contact_plastic): the
# geostatic pull-out of cases/pullout_geostatic/line_element.yaml in a c-phi
# soil (mc_dp, c = 500 Pa, phi = psi = 20 deg, Mohr-Coulomb potential,
# K0 = 0.6) with an interface rougher than the soil (mu = 0.8 > tan phi), so
# the soil around the root yields as it is pulled 0.4 mm; the interface
# pressure is the soil's stress (line_element, pressure: soil), which the
# yielding lowers. No closed form: the test compares the two runs.
problem: {name: pullout_geostatic_plastic, geometry: axisymmetric, gravity: [0, -9.81]}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [0, -0.15], size: [0.05, 0.15], cells: [10, 45],
       sides: {left: axis, right: outer, bottom: soil_base, top: soil_surface}}
bodies:
  soil:
    elements: soil
    density: 1800
    initial_stress: {type: k0, k0: 0.6, surface_y: 0}
    material: {model: mc_dp, young_modulus: 1.0e7, poisson_ratio: 0.3, cohesion: 500, friction_angle: 20,
               potential: mohr_coulomb, dilatancy_angle: 20}
  root:
    root: {polylines: [[[0, -0.1], [0, 0]]], radius: 1.0e-3, young_modulus: 1.0e9, element: truss,
           cells_per_segment: 60}
interfaces:
  root_soil:
    scheme: {type: line_element, slave: root, master: soil, pressure: soil,
             normal_penalty: 1.0e10, tangential_penalty: 1.0e8}
    law: {model: mohr_coulomb, friction_coefficient: 0.8}
boundary_conditions:
  - {boundary: soil_base, displacement: {x: 0, y: 0}}
  - {boundary: outer, displacement: {x: 0}}
  - {boundary: axis, displacement: {x: 0}}
  - {boundary: root_head, displacement: {y: 0}, until_step: gravity}
  - {boundary: root_head, displacement: {y: "4.0e-4 * (t - 1)"}, from_step: pull}
steps:
  - {name: gravity, end_time: 1, dt: 1}
  - {name: pull, end_time: 2, dt: 0.05, dt_max: 0.1}
output:
  directory: out/pullout_geostatic_plastic
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
