# An RSML file with a negative diameter: an input error at the rsml key that
# names the file, the root and the sample (issue 16).
# expect: rsml_negative_diameter\.yaml:14:18: error: body 'root' root: .*negative_diameter\.rsml: root 'r1': diameter sample 2 is negative \(-0\.1\)
problem: {name: rsml_negative_diameter, geometry: plane_strain}
mesh:
  generate:
    - {type: rectangle, name: soil, origin: [-0.01, -0.04], size: [0.02, 0.04], cells: [4, 40]}
bodies:
  soil:
    elements: soil
    material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
  root:
    # the file's root runs 1 cm down from its first point
    root: {rsml: ../../data/rsml/bad/negative_diameter.rsml, young_modulus: 5.0e7}
steps:
  - {name: pull, end_time: 1, dt: 0.1}
