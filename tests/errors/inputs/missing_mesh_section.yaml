# A case without its mesh section (found by fuzz_case_reader, issue 14: the
# message had no position; it is now at the top-level mapping).
# expect: missing_mesh_section\.yaml:4:1: error: missing required section 'mesh' \(give 'file' or 'generate'\)
problem: {name: missing_mesh, geometry: plane_strain}
bodies:
  soil: {elements: soil, material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}}
steps:
  - {name: s, end_time: 1, dt: 1}
