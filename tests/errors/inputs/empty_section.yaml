# A section with no value (found by fuzz_case_reader, issue 14: the
# messages had no position).
# expect: empty_section\.yaml:5:1: error: section 'mesh' is empty
problem: {name: empty_section, geometry: plane_strain}
mesh:
bodies:
  soil: {elements: soil, material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}}
steps:
  - {name: s, end_time: 1, dt: 1}
