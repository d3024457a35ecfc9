# Loads that ramp over their step (issue 15 item 6; tests/cases/test_load_ramp.cpp):
# a 1 m x 1 m linear-elastic block in plane strain, on rollers (left, bottom).
# Step 'load': a constant traction of -10 kPa on the top, which ramps from 0
# over the step (4 increments), so the base reaction is -1e4 x t.
# Step 'hold': the traction is removed and the top is prescribed at a
# constant -0.02 m, which ramps from the top's displacement at the end of
# 'load' to -0.02 over the step.
problem: {name: load_ramp, geometry: plane_strain}
mesh:
  generate: [{type: rectangle, name: block, size: [1, 1], cells: [2, 2]}]
bodies:
  block: {elements: block, material: {model: linear_elastic, young_modulus: 1.0e6, poisson_ratio: 0.3}}
boundary_conditions:
  - {boundary: bottom, displacement: {y: 0}}
  - {boundary: left, displacement: {x: 0}}
  - {boundary: top, traction: {y: -1.0e4}, until_step: load}
  - {boundary: top, displacement: {y: -0.02}, from_step: hold}
steps:
  - {name: load, end_time: 1, dt: 0.25}
  - {name: hold, end_time: 2, dt: 0.25}
output:
  history:
    - {name: base_fy, reaction: bottom, component: y}
    - {name: top_uy, displacement: top, component: y}
