# A generated block of 10^14 cells (found by fuzz_case_reader, issue 14: the
# cell count overflowed an int, undefined behaviour, or exhausted memory).
# expect: generated_block_too_large\.yaml:6:65: error: mesh.generate\[0\]: 'cells' asks for 1e\+14 cells; a generated block has at most 1e\+07
problem: {name: too_large, geometry: plane_strain}
mesh:
  generate: [{type: rectangle, name: soil, size: [1, 1], cells: [10000000, 10000000]}]
bodies:
  soil: {elements: soil, material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}}
steps:
  - {name: s, end_time: 1, dt: 1}
