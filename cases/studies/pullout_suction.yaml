# Suction-controlled pull-out (issue 13 item 3; thesis ch. 6): the peak pull
# force against the matric suction s = 0 ... 200 kPa, for the root of
# ../pullout_suction/pullout.yaml (line_element, mohr_coulomb_vilar), with the
# interface pressure read from the soil (pressure: soil) and held at the
# confinement (pressure: constant, p0 = 10 kPa: the ideal of a
# pressure-controlled test). Closed form with every point slipping:
#   P(s) = 2 pi r L (c(s) + mu p),   c(s) = c' + s / (a + b s)   (Vilar 2006)
# The chart and the numbers: ../pullout_suction/README.md.
#
#   rhizo study cases/studies/pullout_suction.yaml      (12 runs, about 6 s)
study:
  base: ../pullout_suction/pullout.yaml
  variations:
    - name: suction
      key: fields.suction
      values: [0, 2.5e4, 5.0e4, 1.0e5, 1.5e5, 2.0e5]
      labels: [s0, s25k, s50k, s100k, s150k, s200k]
    - name: pressure
      key: interfaces.root_soil.scheme
      labels: [soil, constant]
      values:
        - {type: line_element, slave: root, master: soil, pressure: soil,
           normal_penalty: 1.0e10, tangential_penalty: 1.0e9}
        - {type: line_element, slave: root, master: soil, pressure: constant, confining_pressure: 1.0e4,
           normal_penalty: 1.0e10, tangential_penalty: 1.0e9}
  metrics:
    - {name: peak_force, peak: pull_force}
    - {name: end_force, value_at: pull_force, time: 2.0}
    - {name: end_normal_force, value_at: normal_force, time: 2.0}
  charts:
    color: suction
    curves: {x: head_uy, y: pull_force, x_label: "head displacement [m]", y_label: "pull force [N]"}
output: {directory: out/studies/pullout_suction}
