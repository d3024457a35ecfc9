#include "rhizo/contact/Embedding.h"

#include <algorithm>
#include <cmath>

namespace rhizo {

namespace {

/// Newton on the isoparametric map of one cell. Returns how far xi lies
/// outside the reference cell (<= 0 inside), and xi.
double inverse_map(CellType type, int dim, const Vec3* X, const Vec3& x, std::array<double, 3>& xi) {
  const bool simplex = type == CellType::tri3 || type == CellType::tet4;
  xi = simplex ? std::array<double, 3>{0.25, 0.25, dim == 3 ? 0.25 : 0.0} : std::array<double, 3>{0.0, 0.0, 0.0};
  const int n = cell_n_nodes(type);
  for (int it = 0; it < 20; ++it) {
    const ShapeValues sv = shape(type, xi);
    Vec3 r = -x;
    Mat3 J = Mat3::Zero();
    for (int a = 0; a < n; ++a) {
      r += sv.N[a] * X[a];
      for (int i = 0; i < dim; ++i)
        for (int k = 0; k < dim; ++k) J(i, k) += X[a][i] * sv.dN[a][k];
    }
    if (dim == 2) J(2, 2) = 1.0, r[2] = 0.0;
    const Vec3 dxi = J.fullPivLu().solve(-r);
    for (int k = 0; k < dim; ++k) xi[k] += dxi[k];
    if (dxi.norm() < 1e-13) break;
  }
  double out = 0.0;
  if (simplex) {
    double sum = 0.0;
    for (int k = 0; k < dim; ++k) {
      out = std::max(out, -xi[k]);
      sum += xi[k];
    }
    out = std::max(out, sum - 1.0);
  } else {
    for (int k = 0; k < dim; ++k) out = std::max(out, std::abs(xi[k]) - 1.0);
  }
  return std::isfinite(out) ? out : 1e300;
}

}  // namespace

std::vector<EmbeddedPoint> locate_points(const Mesh& mesh, const ElementBlock& block, std::span<const Vec3> points) {
  const int dim = mesh.dim, ne = block.n_elements(), nn = cell_n_nodes(block.type);
  std::vector<EmbeddedPoint> result(points.size());
  if (ne == 0) return result;
  // Bounding boxes and the grid: about one cell per bin.
  std::vector<Vec3> lo(static_cast<std::size_t>(ne)), hi(static_cast<std::size_t>(ne));
  Vec3 glo = Vec3::Constant(1e300), ghi = Vec3::Constant(-1e300);
  double mean = 0.0;
  for (int e = 0; e < ne; ++e) {
    Vec3 l = Vec3::Constant(1e300), h = Vec3::Constant(-1e300);
    for (int a = 0; a < nn; ++a) {
      l = l.cwiseMin(mesh.nodes[block.element(e)[a]]);
      h = h.cwiseMax(mesh.nodes[block.element(e)[a]]);
    }
    const double pad = 1e-8 * (h - l).norm();
    lo[e] = l - Vec3::Constant(pad);
    hi[e] = h + Vec3::Constant(pad);
    glo = glo.cwiseMin(lo[e]);
    ghi = ghi.cwiseMax(hi[e]);
    mean += max_component(h - l, dim) / ne;
  }
  const double cell = std::max(mean, 1e-300);
  std::array<int, 3> nb{1, 1, 1};
  for (int k = 0; k < dim; ++k) nb[k] = std::clamp(static_cast<int>(std::ceil((ghi[k] - glo[k]) / cell)), 1, 4096);
  const auto bin_of = [&](double v, int k) {
    return std::clamp(static_cast<int>(std::floor((v - glo[k]) / cell)), 0, nb[k] - 1);
  };
  const std::size_t n_bins = static_cast<std::size_t>(nb[0]) * nb[1] * nb[2];
  std::vector<std::vector<int>> bins(n_bins);
  for (int e = 0; e < ne; ++e) {
    std::array<int, 3> b0{0, 0, 0}, b1{0, 0, 0};
    for (int k = 0; k < dim; ++k) {
      b0[k] = bin_of(lo[e][k], k);
      b1[k] = bin_of(hi[e][k], k);
    }
    for (int i = b0[0]; i <= b1[0]; ++i)
      for (int j = b0[1]; j <= b1[1]; ++j)
        for (int l = b0[2]; l <= b1[2]; ++l) bins[(static_cast<std::size_t>(l) * nb[1] + j) * nb[0] + i].push_back(e);
  }
  std::array<Vec3, kMaxNodes> X;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const Vec3& x = points[p];
    bool in_grid = true;
    for (int k = 0; k < dim; ++k) in_grid = in_grid && x[k] >= glo[k] && x[k] <= ghi[k];
    if (!in_grid) continue;
    std::array<int, 3> b{0, 0, 0};
    for (int k = 0; k < dim; ++k) b[k] = bin_of(x[k], k);
    double best = 1e-8;  // tolerance in natural coordinates
    for (int e : bins[(static_cast<std::size_t>(b[2]) * nb[1] + b[1]) * nb[0] + b[0]]) {
      bool in_box = true;
      for (int k = 0; k < dim; ++k) in_box = in_box && x[k] >= lo[e][k] && x[k] <= hi[e][k];
      if (!in_box) continue;
      for (int a = 0; a < nn; ++a) X[a] = mesh.nodes[block.element(e)[a]];
      std::array<double, 3> xi{};
      const double out = inverse_map(block.type, dim, X.data(), x, xi);
      if (out <= best) {
        best = out;
        result[p].cell = e;
        result[p].xi = xi;
        const ShapeValues sv = shape(block.type, xi);
        result[p].N = sv.N;
        if (out <= 0.0) break;
      }
    }
  }
  return result;
}

}  // namespace rhizo
