# Base case of cases/studies/pullout_schemes.yaml for the schemes with a meshed
# root (ntn, nts, nts_stabilised): the axisymmetric pull-out of
# cases/pullout_axisymmetric (same data), with
#  - a conforming interface: the hole and the root surface have the same
#    number of cells along the root, so their nodes face each other (ntn needs
#    that; the study varies both counts together);
#  - a pull far past the peak: 1 mm at fine increments (stiffness, peak), then
#    on to 15 mm, half the embedded length, where the root leaves its hole.
# Root: radius r = 1.001 mm (1 um wider than the hole), embedded length
# L = 30 mm, neo-Hookean E = 50 MPa, nu = 0. Rigid soil. Mohr-Coulomb interface
# c = 10 kPa, mu = 0.45, tangential penalty k = 1e8 Pa/m, normal penalty
# eps_N = 1e10 Pa/m. The interference delta = 1 um gives the confining pressure
# p = eps_N delta / (1 + eps_N r / E) = 8.33 kPa (the penalty spring in series
# with the radial stiffness E/r of a solid cylinder with nu = 0, Lame).
problem: {name: pullout_solid_root, geometry: axisymmetric}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [1.0e-3, -0.03], size: [9.0e-3, 0.03], cells: [1, 30],
       sides: {left: hole, right: outer, bottom: soil_base, top: soil_surface}}
    - {type: rectangle, name: root, origin: [0, -0.03], size: [1.001e-3, 0.03], cells: [2, 30],
       sides: {left: axis, right: root_surface, bottom: root_tip, top: root_head}, share_nodes: false}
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
  - {boundary: hole, displacement: {x: 0, y: 0}}     # rigid soil
  - {boundary: outer, displacement: {x: 0, y: 0}}
  - {boundary: axis, displacement: {x: 0}}
  - {boundary: root_head, displacement: {y: "1.0e-3 * t"}}
steps:
  - {name: pull, end_time: 1, dt: 0.02, dt_max: 0.05}
  - {name: pull_out, end_time: 15, dt: 0.05, dt_max: 0.25}
solver:
  newton: {max_iterations: 25}   # the default; here so a study can vary it
output:
  directory: out/pullout_solid_root
  history:
    - {name: pull_force, reaction: root_head, component: y}
    - {name: head_uy, displacement: root_head, component: y}
    - {name: normal_force, interface: root_soil, quantity: normal_force}
    - {name: n_contact, interface: root_soil, quantity: n_contact}
    - {name: n_slip, interface: root_soil, quantity: n_slip}
