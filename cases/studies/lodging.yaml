# 2-D lodging, meshed root against beam roots, in one run (issue 13 item 2):
#   meshed       the stem and tap root as a solid plate in a hole,
#                nts_stabilised on its faces and tip (lodging_2d/meshed.yaml)
#   line_tap     the same stem and tap root as embedded beams (line_element)
#   line_system  the tap root with its four laterals, embedded beams
# All are pushed 15 mm at the stem's top; the meshed variant takes about
# 158 s here, the line-element variants 15-17 s each.
# What the charts show, with the numbers: ../lodging_2d/README.md.
#
#   rhizo study cases/studies/lodging.yaml        (about 3.5 min, the sum of its runs)
study:
  variations:
    - name: root
      key: "bodies.root.root.polylines?"
      labels: [meshed, line_tap, line_system]
      base: [../lodging_2d/meshed.yaml, ../lodging_2d/line_element.yaml, ../lodging_2d/line_element.yaml]
      values:
        - null
        - [[[0, 0.05], [0, 0]], [[0, 0], [0, -0.12]]]
        - [[[0, 0.05], [0, 0]], [[0, 0], [0, -0.02], [0, -0.05], [0, -0.12]], [[0, -0.02], [0.05, -0.06]],
           [[0, -0.02], [-0.05, -0.06]], [[0, -0.05], [0.04, -0.09]], [[0, -0.05], [-0.04, -0.09]]]
  metrics:
    - {name: force_at_5mm, value_at: force, time: 1.3333333}
    - {name: force_at_15mm, value_at: force, time: 2.0}
    - {name: peak_force, peak: force}
  charts:
    color: root
    curves: {x: head_ux, y: force, x_label: "stem-top displacement [m]", y_label: "push force [N]"}
output: {directory: out/studies/lodging}
