# A boundary condition's amplitude is ramp or instant.
# expect: bc_unknown_amplitude.yaml:[0-9]+:[0-9]+: error: boundary condition 2
# expect: amplitude
# expect: ramp
# expect: instant
problem: {name: bc_unknown_amplitude, geometry: plane_strain}
mesh:
  generate: [{type: rectangle, name: block, size: [1, 1], cells: [1, 1]}]
bodies:
  block: {elements: block, material: {model: linear_elastic, young_modulus: 1.0e6, poisson_ratio: 0.3}}
boundary_conditions:
  - {boundary: bottom, displacement: {x: 0, y: 0}}
  - {boundary: top, traction: {y: -1.0e3}, amplitude: step}
