# Contact patch test (plane strain; README.md): two blocks of the same
# elastic material stacked on a flat interface with NON-matching meshes
# (10 cells across the upper block, 7 across the lower), a uniform pressure
# p = 10 kPa on the top, frictionless contact. Both blocks are on rollers at
# their left side and the lower one on rollers at its base, so they expand
# freely and equally sideways: the exact solution is the uniform stress
# sigma_yy = -p, sigma_xx = sigma_xy = 0 in both blocks and a uniform contact
# pressure p along the interface (no relative slip: friction would not
# matter). A discrete contact scheme passes the patch test if it reproduces
# it (Taylor & Papadopoulos 1991). Default: slave = the finer (upper) side.
problem: {name: contact_patch, geometry: plane_strain, thickness: 1.0}
mesh:
  generate:
    - {type: rectangle, name: lower, origin: [0, -0.5], size: [1.0, 0.5], cells: [7, 4],
       sides: {left: lower_left, bottom: lower_bottom, top: lower_top}}
    - {type: rectangle, name: upper, origin: [0, 0], size: [1.0, 0.5], cells: [10, 5],
       sides: {left: upper_left, bottom: upper_bottom, top: upper_top}, share_nodes: false}
bodies:
  lower:
    elements: lower
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  upper:
    elements: upper
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
interfaces:
  patch:
    # eps_N = 1e12 Pa/m = 1e4 E / h. The pressures change by 2e-6 relative
    # from 1e12 to 1e13: the errors of the README are those of the scheme, not
    # of the penalty. With 1e11, nts loses the slave node at x = 0 (README,
    # "nts at the end of the master surface") and does not converge.
    scheme: {type: nts, slave: upper_bottom, master: lower_top,
             normal_penalty: 1.0e12, tangential_penalty: 1.0e10}
    law: {model: mohr_coulomb, friction_coefficient: 0, cohesion: 0}
boundary_conditions:
  - {boundary: lower_bottom, displacement: {y: 0}}
  - {boundary: lower_left, displacement: {x: 0}}
  - {boundary: upper_left, displacement: {x: 0}}
  - {boundary: upper_top, traction: {y: "-1.0e4 * t"}}
steps:
  - {name: press, end_time: 1, dt: 1}
solver:
  newton: {relative_tolerance: 1.0e-13, absolute_tolerance: 1.0e-10}
output:
  directory: out/contact_patch
  history:
    - {name: N, interface: patch, quantity: normal_force}
    - {name: n_contact, interface: patch, quantity: n_contact}
    - {name: max_pressure, interface: patch, quantity: max_pressure}
    - {name: uy_top, displacement: upper_top, component: y}
    - {name: R_base, reaction: lower_bottom, component: y}
