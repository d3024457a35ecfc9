# Pull-out of the lupin root system of pullout.yaml (lupin_4d.rsml) from a
# geostatic Mohr-Coulomb soil, 3-D, z up: gravity along -z, a k0 initial
# stress below the surface z = 0 (surface_z), the interface pressure the
# soil's own stress around each root point (line_element pressure: soil), so
# that it grows with depth and follows the soil's plasticity. The roots are
# beams (3-D rotation-free bending). Step 1 applies gravity to the k0 state
# with the root collar held; step 2 pulls the collar up 4 mm.
#
# The soil mesh, 8 x 8 x 16 hex8 cells (4,524 DOFs), is the case's small
# size: the pull completes in 12 s on one core without a cut-back. Finer
# meshes are harder (README: 10 x 10 x 20 takes 20 cut-backs, 12 x 12 x 24
# stops at 3.3 mm; with IMPL-EX in the soil and
# solver.time_step.error_tolerance: 0.01 the 10 x 10 x 20 mesh completes with
# 2 cut-backs, its force 2-4 % high).
#
#   rhizo run cases/root_system_3d/geostatic.yaml
#   rhizo run cases/root_system_3d/geostatic.yaml --set 'mesh.generate.0.cells=[10, 10, 20]'
#   rhizo run cases/root_system_3d/geostatic.yaml --set bodies.soil.material.dilatancy_angle=0 \
#       --set bodies.soil.material.integration=implex --set steps.1.dt=0.005 --set steps.1.dt_max=0.005
# (psi = 0 does not pass the first pull increments with the implicit return;
# with IMPL-EX it completes: README)
problem: {name: root_system_3d_geostatic, geometry: solid, gravity: [0, 0, -9.81]}
mesh:
  generate:
    - {type: box, name: soil, origin: [-0.04, -0.04, -0.16], size: [0.08, 0.08, 0.16], cells: [8, 8, 16],
       sides: {back: base, front: surface, left: side_x0, right: side_x1, bottom: side_y0, top: side_y1}}
bodies:
  soil:
    elements: soil
    density: 1800
    initial_stress: {type: k0, k0: 0.5, surface_z: 0}
    material: {model: mc_dp, young_modulus: 1.0e7, poisson_ratio: 0.3, cohesion: 2.0e3, friction_angle: 30,
               dilatancy_angle: 15}
  root:
    root: {rsml: lupin_4d.rsml, young_modulus: 5.0e7, element: beam}
interfaces:
  root_soil:
    scheme: {type: line_element, slave: root, master: soil, pressure: soil}
    law: {model: mohr_coulomb, friction_coefficient: 0.45}
boundary_conditions:
  - {boundary: base, displacement: {x: 0, y: 0, z: 0}}
  - {boundary: side_x0, displacement: {x: 0}}
  - {boundary: side_x1, displacement: {x: 0}}
  - {boundary: side_y0, displacement: {y: 0}}
  - {boundary: side_y1, displacement: {y: 0}}
  - {boundary: root_head, displacement: {x: 0, y: 0, z: 0}, until_step: gravity}
  - {boundary: root_head, displacement: {x: 0, y: 0, z: "4.0e-3 * (t - 1)"}, from_step: pull}
steps:
  - {name: gravity, end_time: 1, dt: 1}
  - {name: pull, end_time: 2, dt: 0.05, dt_max: 0.1}
output:
  directory: out/root_system_3d/geostatic
  fields: {every: 5}
  history:
    - {name: pull_force, reaction: root_head, component: z}
    - {name: collar_uz, displacement: root_head, component: z}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_contact, interface: root_soil, quantity: n_contact}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
