#include "rhizo/fem/RootElement.h"

#include <cmath>

namespace rhizo {

double truss_element(const Vec3* X, const double* u, int dim, double EA, double* K, double* R) {
  Vec3 D = X[1] - X[0], d = D;
  for (int i = 0; i < dim; ++i) d[i] += u[dim + i] - u[i];
  const double L2 = D.squaredNorm(), L = std::sqrt(L2);
  const double strain = 0.5 * (d.squaredNorm() - L2) / L2;  // Green-Lagrange
  const double S = strain;                                  // times E_Y: folded into EA
  const int nd = 2 * dim;
  for (int i = 0; i < dim; ++i) {
    const double f = EA * S * d[i] / L;
    R[i] = -f;
    R[dim + i] = f;
  }
  for (int i = 0; i < dim; ++i)
    for (int j = 0; j < dim; ++j) {
      const double k = EA * d[i] * d[j] / (L2 * L) + (i == j ? EA * S / L : 0.0);
      K[i * nd + j] = k;
      K[(dim + i) * nd + dim + j] = k;
      K[i * nd + dim + j] = -k;
      K[(dim + i) * nd + j] = -k;
    }
  return EA * S * d.norm() / L;
}

bool truss_admissible(const Vec3* X, const double* u, int dim) {
  const Vec3 D = X[1] - X[0];
  Vec3 d = D;
  for (int i = 0; i < dim; ++i) d[i] += u[dim + i] - u[i];
  return d.dot(D) > 0.0 && 3.0 * d.squaredNorm() > D.squaredNorm();
}

double turning_angle(const Vec3& a, const Vec3& b) {
  return std::atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]);
}

namespace {

/// g_v = d phi / d v for phi = atan2(v_y, v_x), and its derivative.
void angle_gradient(const Vec3& v, Eigen::Vector2d& g, Eigen::Matrix2d& H) {
  const double v2 = v[0] * v[0] + v[1] * v[1];
  g = Eigen::Vector2d(-v[1], v[0]) / v2;
  Eigen::Matrix2d Rm;
  Rm << 0.0, -1.0, 1.0, 0.0;
  const Eigen::Vector2d vv(v[0], v[1]);
  H = Rm / v2 - 2.0 * Rm * vv * vv.transpose() / (v2 * v2);
}

}  // namespace

double bending_hinge_2d(const Vec3* X, const double* u, int n_nodes, const Vec3& clamp, double EI, double length,
                        double theta0, double* K, double* R) {
  const int nd = 2 * n_nodes;
  // Current positions.
  Vec3 x[3];
  for (int k = 0; k < n_nodes; ++k) x[k] = X[k] + Vec3(u[2 * k], u[2 * k + 1], 0.0);
  const bool clamped = n_nodes == 2;
  const Vec3 a = clamped ? clamp : Vec3(x[1] - x[0]);
  const Vec3 b = clamped ? Vec3(x[1] - x[0]) : Vec3(x[2] - x[1]);
  const double dtheta = turning_angle(a, b) - theta0;
  // grad theta and its Hessian over the nodes' displacements.
  Eigen::Matrix<double, 6, 1> grad = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> hess = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Vector2d ga, gb;
  Eigen::Matrix2d Ha, Hb;
  angle_gradient(b, gb, Hb);
  // theta = phi(b) - phi(a); b = x_last - x_prev.
  const int ib0 = clamped ? 0 : 2, ib1 = clamped ? 2 : 4;  // offsets of the two ends of b
  grad.segment<2>(ib1) += gb;
  grad.segment<2>(ib0) -= gb;
  hess.block<2, 2>(ib1, ib1) += Hb;
  hess.block<2, 2>(ib0, ib0) += Hb;
  hess.block<2, 2>(ib1, ib0) -= Hb;
  hess.block<2, 2>(ib0, ib1) -= Hb;
  if (!clamped) {
    angle_gradient(a, ga, Ha);
    grad.segment<2>(2) -= ga;
    grad.segment<2>(0) += ga;
    hess.block<2, 2>(2, 2) -= Ha;
    hess.block<2, 2>(0, 0) -= Ha;
    hess.block<2, 2>(2, 0) += Ha;
    hess.block<2, 2>(0, 2) += Ha;
  }
  const double k = EI / length;
  for (int i = 0; i < nd; ++i) {
    R[i] = k * dtheta * grad[i];
    for (int j = 0; j < nd; ++j) K[i * nd + j] = k * (grad[i] * grad[j] + dtheta * hess(i, j));
  }
  return dtheta;
}

}  // namespace rhizo
