# Stability on a coarse, kinked master (design §5, issue 4): a soft elastic
# block is pressed onto a rigid polygonal bump and then dragged across it
# (plane strain, "ironing"). The bump is four segments of length 0.1 that
# approximate an arc: convex vertices turning by 15 degrees at the top and
# concave vertices turning by 22.5 degrees at its feet, on a flat made of
# segments of about 0.1. The block's bottom has a node every 0.025, four per
# master segment, so while it slides its nodes' projections move from
# segment to segment and cross every vertex of the bump. Mohr-Coulomb
# friction (mu = 0.3). The top of the block is displacement-controlled:
# pressed down 0.04, then moved 0.4 to the right at that height. The drag
# force is the horizontal reaction on the top. README.md says what it shows.
problem: {name: stability_kinked, geometry: plane_strain, thickness: 1.0}
mesh:
  generate:
    - {type: quadrilateral, name: flat_left, corners: [[-1.2, -0.2], [-0.191532, -0.2], [-0.191532, 0], [-1.2, 0]], cells: [10, 1],
       sides: {bottom: master_bottom, top: master_top}}
    - {type: quadrilateral, name: bump_0, corners: [[-0.191532, -0.2], [-0.099144, -0.2], [-0.099144, 0.038268], [-0.191532, 0]], cells: [1, 1],
       sides: {bottom: master_bottom, top: master_top}}
    - {type: quadrilateral, name: bump_1, corners: [[-0.099144, -0.2], [0, -0.2], [0, 0.051321], [-0.099144, 0.038268]], cells: [1, 1],
       sides: {bottom: master_bottom, top: master_top}}
    - {type: quadrilateral, name: bump_2, corners: [[0, -0.2], [0.099144, -0.2], [0.099144, 0.038268], [0, 0.051321]], cells: [1, 1],
       sides: {bottom: master_bottom, top: master_top}}
    - {type: quadrilateral, name: bump_3, corners: [[0.099144, -0.2], [0.191532, -0.2], [0.191532, 0], [0.099144, 0.038268]], cells: [1, 1],
       sides: {bottom: master_bottom, top: master_top}}
    - {type: quadrilateral, name: flat_right, corners: [[0.191532, -0.2], [1.2, -0.2], [1.2, 0], [0.191532, 0]], cells: [10, 1],
       sides: {bottom: master_bottom, top: master_top}}
    - {type: rectangle, name: block, origin: [-0.5, 0.052321], size: [0.8, 0.2], cells: [32, 8],
       sides: {bottom: block_bottom, top: block_top}, share_nodes: false}
bodies:
  bump:
    elements: [flat_left, bump_0, bump_1, bump_2, bump_3, flat_right]
    material: {model: neo_hookean, young_modulus: 1.0e9, poisson_ratio: 0.3}
  block:
    elements: block
    material: {model: neo_hookean, young_modulus: 1.0e6, poisson_ratio: 0.3}
interfaces:
  block_on_bump:
    scheme: {type: nts, slave: block_bottom, master: master_top,
             normal_penalty: 1.0e8, tangential_penalty: 1.0e8}
    law: {model: mohr_coulomb, friction_coefficient: 0.3}
boundary_conditions:
  - {boundary: master_bottom, displacement: {x: 0, y: 0}}
  - {boundary: master_top, displacement: {x: 0, y: 0}}     # a rigid polygon
  - {boundary: block_top, displacement: {x: 0, y: "-0.04 * t"}, until_step: press}
  - {boundary: block_top, displacement: {x: "0.4 * (t - 1)", y: -0.04}, from_step: slide}
steps:
  - {name: press, end_time: 1, dt: 0.25, dt_min: 0.004}
  - {name: slide, end_time: 2, dt: 0.05, dt_min: 0.0008}
solver:
  newton: {max_iterations: 25}
output:
  directory: out/stability_kinked
  fields: {every: 5}
  history:
    - {name: T, reaction: block_top, component: x}
    - {name: P, reaction: block_top, component: y}
    - {name: ux_top, displacement: block_top, component: x}
    - {name: N_interface, interface: block_on_bump, quantity: normal_force}
    - {name: T_interface, interface: block_on_bump, quantity: tangential_force}
    - {name: n_contact, interface: block_on_bump, quantity: n_contact}
    - {name: n_stick, interface: block_on_bump, quantity: n_stick}
    - {name: n_slip, interface: block_on_bump, quantity: n_slip}
    - {name: max_pressure, interface: block_on_bump, quantity: max_pressure}
    - {name: pairing_changes, interface: block_on_bump, quantity: pairing_changes}
