# A .geo whose surface Gmsh cannot mesh (its boundary crosses itself): an
# input error naming the file, not an abort from inside Gmsh's OpenMP region
# (issue 14).
# expect: geo_self_intersecting.yaml:[0-9]+:[0-9]+: error: mesh: mesh file '.*geo_self_intersecting.geo': Gmsh could not mesh it: Unable to recover the edge
problem: {name: geo_self_intersecting, geometry: plane_strain}
mesh: {file: geo_self_intersecting.geo}
bodies:
  soil: {elements: soil, material: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}}
steps:
  - {name: s, end_time: 1, dt: 1}
