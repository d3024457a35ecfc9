# Base case of cases/studies/soil_models.yaml: a drained triaxial compression
# of one soil element (a 1 m cube, one hex8; the stress is uniform, so the
# element is the material point). Isotropic initial stress p0 = 100 kPa, a
# constant cell pressure sigma_3 = p0 (follower pressure on the lateral faces),
# the top shortened by 40 % (t = 1). Both soil models reach the same critical
# state in this test, where the closed form is known:
#   mc_dp, phi = 30 deg, c = 0:    sigma_1 / sigma_3 = (1 + sin phi) / (1 - sin phi) = 3,
#                                  q_f = 2 sigma_3 = 200 kPa (at first yield, then flat)
#   modified_cam_clay, M = 1.2 (= 6 sin 30 / (3 - sin 30)), drained, q = 3 (p - p0):
#                                  p_f = 3 p0 / (3 - M), q_f = M p_f = 200 kPa (approached
#                                  asymptotically; Wood 1990 §7, Borja & Tamagnini 1998)
# so syy (the axial Cauchy stress, tension positive) ends at -3 sigma_3 = -300 kPa.
# The material is mc_dp here; the study replaces it.
problem: {name: triaxial_drained, geometry: solid}
mesh:
  generate: [{type: box, name: soil, size: [1, 1, 1], cells: [1, 1, 1]}]
bodies:
  soil:
    elements: soil
    initial_stress: {type: isotropic, pressure: 1.0e5}
    material: {model: mc_dp, young_modulus: 2.0e7, poisson_ratio: 0.3, cohesion: 0,
               friction_angle: 30, dilatancy_angle: 0, elasticity: hencky}
boundary_conditions:
  - {boundary: left,   displacement: {x: 0}}
  - {boundary: bottom, displacement: {y: 0}}
  - {boundary: back,   displacement: {z: 0}}
  - {boundary: top,    displacement: {y: "-0.4 * t"}}
  - {boundary: right,  pressure: 1.0e5}
  - {boundary: front,  pressure: 1.0e5}
steps:
  - {name: shear, end_time: 1, dt: 0.01, dt_max: 0.01}
output:
  directory: out/triaxial_drained
  history:
    - {name: axial_strain, displacement: top, component: y}
    - {name: sxx, stress: soil, component: xx}
    - {name: syy, stress: soil, component: yy}
