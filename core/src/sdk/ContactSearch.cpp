// Bins over the master facets' bounding boxes (rhizo/sdk/ContactScheme.h).
//
// Build: each facet's box (inflated by the margin) is entered in every bin it
// overlaps; the bins form a uniform grid whose cell is the mean box size, so a
// box overlaps O(1) bins and a bin holds O(1) facets on a surface mesh of
// bounded aspect ratio. Counting sort into CSR: O(n) time and memory, no
// all-pairs test anywhere. Query: the bin of the point, then a box test.
#include <algorithm>
#include <cmath>
#include <limits>

#include "rhizo/sdk/ContactScheme.h"

namespace rhizo {

void ContactSearch::build(const ContactSurfaces& s, double margin) {
  const int nf = s.n_facets();
  const int dim = s.dim;
  dim_ = dim;
  box_lo_.assign(static_cast<std::size_t>(nf), Vec3::Zero());
  box_hi_.assign(static_cast<std::size_t>(nf), Vec3::Zero());
  lo_ = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::max());
  double size_sum = 0.0;
  for (int f = 0; f < nf; ++f) {
    Vec3 a = Vec3::Constant(std::numeric_limits<double>::max()), b = -a;
    const int* fn = s.facet(f);
    for (int k = 0; k < s.nodes_per_facet; ++k) {
      a = a.cwiseMin(s.master_x[static_cast<std::size_t>(fn[k])]);
      b = b.cwiseMax(s.master_x[static_cast<std::size_t>(fn[k])]);
    }
    size_sum += (b - a).head(dim).maxCoeff();
    a.array() -= margin;
    b.array() += margin;
    if (dim == 2) a[2] = b[2] = 0.0;
    box_lo_[static_cast<std::size_t>(f)] = a;
    box_hi_[static_cast<std::size_t>(f)] = b;
    lo_ = lo_.cwiseMin(a);
    hi = hi.cwiseMax(b);
  }
  n_ = {1, 1, 1};
  offsets_.assign(2, 0);
  entries_.clear();
  if (nf == 0) return;
  const Vec3 extent = (hi - lo_).cwiseMax(1e-300);
  cell_ = std::max(size_sum / nf + 2.0 * margin, 1e-12 * extent.head(dim).maxCoeff());
  // Cap the grid at ~8 bins per facet (a thin surface in a large box).
  long long total = 1;
  for (int i = 0; i < dim; ++i) total *= std::max(1LL, static_cast<long long>(std::ceil(extent[i] / cell_)));
  const double cap = 8.0 * nf + 64.0;
  if (static_cast<double>(total) > cap) cell_ *= std::pow(static_cast<double>(total) / cap, 1.0 / dim);
  for (int i = 0; i < dim; ++i) n_[static_cast<std::size_t>(i)] = std::max(1, static_cast<int>(std::ceil(extent[i] / cell_)));
  const auto bin_range = [&](const Vec3& a, const Vec3& b, std::array<int, 3>& i0, std::array<int, 3>& i1) {
    for (int i = 0; i < 3; ++i) {
      if (i >= dim) {
        i0[static_cast<std::size_t>(i)] = i1[static_cast<std::size_t>(i)] = 0;
        continue;
      }
      const int n = n_[static_cast<std::size_t>(i)];
      i0[static_cast<std::size_t>(i)] = std::clamp(static_cast<int>(std::floor((a[i] - lo_[i]) / cell_)), 0, n - 1);
      i1[static_cast<std::size_t>(i)] = std::clamp(static_cast<int>(std::floor((b[i] - lo_[i]) / cell_)), 0, n - 1);
    }
  };
  const std::size_t n_bins = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  offsets_.assign(n_bins + 1, 0);
  std::array<int, 3> i0{}, i1{};
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t b = 0; b < n_bins; ++b) offsets_[b + 1] += offsets_[b];
      entries_.resize(static_cast<std::size_t>(offsets_[n_bins]));
    }
    std::vector<int> fill;
    if (pass == 1) fill.assign(offsets_.begin(), offsets_.end() - 1);
    for (int f = 0; f < nf; ++f) {
      bin_range(box_lo_[static_cast<std::size_t>(f)], box_hi_[static_cast<std::size_t>(f)], i0, i1);
      for (int k = i0[2]; k <= i1[2]; ++k)
        for (int j = i0[1]; j <= i1[1]; ++j)
          for (int i = i0[0]; i <= i1[0]; ++i) {
            const std::size_t b = (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
            if (pass == 0) ++offsets_[b + 1];
            else entries_[static_cast<std::size_t>(fill[b]++)] = f;
          }
    }
  }
}

void ContactSearch::facets_near(const Vec3& x, std::vector<int>& out) const {
  out.clear();
  if (entries_.empty()) return;
  std::size_t b = 0, stride = 1;
  for (int i = 0; i < dim_; ++i) {
    const int n = n_[static_cast<std::size_t>(i)];
    const int k = static_cast<int>(std::floor((x[i] - lo_[i]) / cell_));
    if (k < 0 || k >= n) return;
    b += static_cast<std::size_t>(k) * stride;
    stride *= static_cast<std::size_t>(n);
  }
  for (int e = offsets_[b]; e < offsets_[b + 1]; ++e) {
    const int f = entries_[static_cast<std::size_t>(e)];
    const Vec3& a = box_lo_[static_cast<std::size_t>(f)];
    const Vec3& h = box_hi_[static_cast<std::size_t>(f)];
    bool inside = true;
    for (int i = 0; i < dim_ && inside; ++i) inside = x[i] >= a[i] && x[i] <= h[i];
    if (inside) out.push_back(f);
  }
  std::sort(out.begin(), out.end());
}

int ContactSearch::nearest_node(const ContactSurfaces& s, const Vec3& x) const {
  std::vector<int> near;
  facets_near(x, near);
  int best = -1;
  double best_d = std::numeric_limits<double>::max();
  for (int f : near) {
    const int* fn = s.facet(f);
    for (int k = 0; k < s.nodes_per_facet; ++k) {
      const double d = (s.master_x[static_cast<std::size_t>(fn[k])] - x).squaredNorm();
      if (d < best_d || (d == best_d && fn[k] < best)) {
        best_d = d;
        best = fn[k];
      }
    }
  }
  return best;
}

}  // namespace rhizo
