// Fixed-size Eigen types seen by plugins, and the flattening convention.
//
// Second-order tensors are 3x3 in every geometry: plane strain has F_zz = 1,
// axisymmetry has F_zz = 1 + u_r / R (hoop stretch). A fourth-order tangent
// A_iJkL = dP_iJ / dF_kL is stored as a 9x9 matrix with the row-major index
// (i, J) -> 3 i + J on both sides, so dP = A dF with F flattened the same way.
#pragma once

#include <Eigen/Dense>

namespace rhizo {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;
using Mat3 = Eigen::Matrix3d;
using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;

/// Row-major flattening index of component (i, J) of a 3x3 tensor.
constexpr int voigt9(int i, int J) { return 3 * i + J; }

inline Vec9 flatten(const Mat3& T) {
  Vec9 v;
  for (int i = 0; i < 3; ++i)
    for (int J = 0; J < 3; ++J) v[voigt9(i, J)] = T(i, J);
  return v;
}

inline Mat3 unflatten(const Vec9& v) {
  Mat3 T;
  for (int i = 0; i < 3; ++i)
    for (int J = 0; J < 3; ++J) T(i, J) = v[voigt9(i, J)];
  return T;
}

/// The largest of the first `dim` components of v (a box's largest side in
/// 2-D or 3-D). Written as a loop: Eigen's vectorised head(dim).maxCoeff() on a
/// fixed 3-vector draws a false -Warray-bounds from GCC 12.
inline double max_component(const Vec3& v, int dim) {
  double m = v[0];
  for (int i = 1; i < dim; ++i) m = v[i] > m ? v[i] : m;
  return m;
}

}  // namespace rhizo
