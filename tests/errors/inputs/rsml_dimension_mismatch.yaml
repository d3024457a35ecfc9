# A 2-D RSML tracing (x, y only) as the root of a 3-D problem: an input error
# at the rsml key that says which dimension each has (issue 16).
# expect: rsml_dimension_mismatch\.yaml:13:18: error: body 'root' root: .*straight_2d_smartroot\.rsml is a 2-D root system \(its points have x and y only\), the problem is 3-D
problem: {name: rsml_dimension_mismatch, geometry: solid}
mesh:
  generate:
    - {type: box, name: soil, origin: [-0.005, -0.04, -0.005], size: [0.01, 0.04, 0.01], cells: [2, 20, 2]}
bodies:
  soil:
    elements: soil
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    root: {rsml: ../../data/rsml/straight_2d_smartroot.rsml, young_modulus: 5.0e7}
steps:
  - {name: pull, end_time: 1, dt: 0.1}
