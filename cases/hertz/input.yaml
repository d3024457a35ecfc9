# Hertz contact of an elastic cylinder on a rigid flat, plane strain
# (Johnson 1985, "Contact Mechanics", §4.2, eqs. 4.43-4.45; README.md):
#   half-width     b = sqrt(4 P R / (pi E*)),   1/E* = (1 - nu^2) / E  (rigid flat)
#   peak pressure  p0 = 2 P / (pi b)
#   pressure       p(x) = p0 sqrt(1 - x^2 / b^2)
# P is the force per unit thickness on the whole cylinder. Half model (x >= 0):
# the quarter disc of hertz.geo, R = 1 m, linear_elastic (Hertz is small-strain
# theory). Its cut face y = R is pushed down by delta = 16 mm in four
# increments; the reaction there is P/2. Frictionless contact (mu = 0), slave
# = the cylinder's arc, master = the top of the fixed flat.
problem: {name: hertz, geometry: plane_strain, thickness: 1.0}
mesh: {file: hertz.geo, size_factor: 1}
bodies:
  cylinder:
    elements: cylinder
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  flat:
    elements: flat
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
interfaces:
  cylinder_on_flat:
    # eps_N = 1e12 Pa/m: the penalty compliance 1/eps_N is 1e-4 of the
    # cylinder's local compliance b / E* (~1e-8 m/Pa).
    scheme: {type: nts, slave: arc, master: flat_top, normal_penalty: 1.0e12, tangential_penalty: 1.0e10}
    law: {model: mohr_coulomb, friction_coefficient: 0, cohesion: 0}
boundary_conditions:
  # The rigid flat: its whole boundary is fixed (its interior, unloaded, then stays put).
  - {boundary: flat_top, displacement: {x: 0, y: 0}}
  - {boundary: flat_bottom, displacement: {x: 0, y: 0}}
  - {boundary: flat_sides, displacement: {x: 0, y: 0}}
  - {boundary: axis, displacement: {x: 0}}              # symmetry
  - {boundary: load, displacement: {y: "-0.016 * t"}}   # the cut face moves down; free to slide in x
steps:
  - {name: press, end_time: 1, dt: 0.25}
solver:
  newton: {relative_tolerance: 1.0e-12, absolute_tolerance: 1.0e-9}
output:
  directory: out/hertz
  history:
    - {name: P_half, reaction: load, component: y}
    - {name: N, interface: cylinder_on_flat, quantity: normal_force}
    - {name: n_contact, interface: cylinder_on_flat, quantity: n_contact}
    - {name: max_pressure, interface: cylinder_on_flat, quantity: max_pressure}
