# A body whose value is not a mapping (found by fuzz_case_reader, issue 14:
# the follow-on messages had no position; now there is only the one).
# expect: body_not_a_mapping\.yaml:8:5: error: body 'soil': expected a mapping of keys to values
problem: {name: body_not_a_mapping, geometry: plane_strain}
mesh: {generate: [{type: rectangle, name: soil, origin: [0, 0], size: [1, 1], cells: [2, 2]}]}
bodies:
  soil:
    elements soil
steps:
  - {name: s, end_time: 1, dt: 1}
