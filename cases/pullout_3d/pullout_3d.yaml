# Pull-out of a straight elastic root from an elastic soil column, in 3-D
# (a quarter model with two symmetry planes). Root: radius r = 1 mm, embedded
# length L = 30 mm, neo_hookean E = 50 MPa, Poisson ratio 0 (so that it does
# not neck away from the soil). Soil: a column of radius 10 mm, linear_elastic
# E = 10 MPa, nu = 0.3, fixed on its outer surface and on its base. Interface:
# Mohr-Coulomb, friction 0.45 and cohesion 10 kPa, slave = root lateral surface,
# master = hole surface, nts_stabilised. The root is 1 um wider than its hole:
# the interference confines the interface. The root head is pulled 4 mm
# (4 element lengths along the root at n = 4, 16 at n = 12), so the interface
# slides over many master facets and the upper root leaves the hole.
# Forces are those of the quarter model: x 4 for the whole root.
# Mesh levels: pullout_3d_n{4,6,8,12}.geo (README.md).
problem: {name: pullout_3d, geometry: solid}
mesh: {file: pullout_3d_n4.geo}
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
  - {boundary: outer, displacement: {x: 0, y: 0, z: 0}}
  - {boundary: soil_base, displacement: {z: 0}}
  - {boundary: symmetry_x, displacement: {x: 0}}
  - {boundary: symmetry_y, displacement: {y: 0}}
  - {boundary: root_head, displacement: {z: "4.0e-3 * t"}}
steps:
  - {name: pull, end_time: 1, dt: 0.02, dt_max: 0.1}
solver:
  # No stick predictor: the interface slips from the second increment on, and
  # the stick phase doubled the Newton iterations for the same answer (README).
  newton: {stick_iterations: 0}
  linear: {type: auto}
output:
  directory: out/pullout_3d
  fields: {every: 5}
  history:
    - {name: pull_force, reaction: root_head, component: z}
    - {name: head_uz, displacement: root_head, component: z}
    - {name: interface_force, interface: root_soil, quantity: tangential_force}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_contact, interface: root_soil, quantity: n_contact}
    - {name: n_stick, interface: root_soil, quantity: n_stick}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
