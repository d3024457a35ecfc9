# The classic and the stabilised node-to-segment schemes on the axisymmetric
# root pull-out, at three mesh sizes, against the shear-lag closed form
# (cases/pullout_axisymmetric/README.md): peak force 2 pi r L (c + mu p).
study:
  base: ../pullout_axisymmetric/pullout.yaml
  combine: product
  variations:
    - {name: scheme, key: interfaces.root_soil.scheme.type, values: [nts, nts_stabilised]}
    - name: mesh
      keys: [mesh.generate.0.cells, mesh.generate.1.cells]
      values: [[[1, 12], [2, 15]], [[1, 45], [2, 60]], [[2, 180], [4, 240]]]
      labels: [coarse, medium, fine]
  metrics:
    - {name: peak_force, peak: pull_force}
    - {name: peak_error, peak: pull_force, reference: 2.5939}
  charts: {accuracy: peak_error, color: scheme, curves: {x: head_uy, y: pull_force}}
output: {directory: out/studies/pullout_nts}
