// Bins over the master facets' bounding boxes (rhizo/sdk/ContactScheme.h).
//
// The bins form a uniform grid whose cell is the mean facet box size (margin
// included), so a box overlaps O(1) bins and a bin holds O(1) facets on a
// surface mesh of bounded aspect ratio, flat or curved. Only the occupied bins
// are stored: a surface fills a vanishing part of its bounding box (a curve in
// 2-D, a sheet in 3-D), so a dense grid over that box would need O(n^2) or
// O(n^(3/2)) bins. Build: one 64-bit key per (facet, overlapped bin), sorted
// with its facet, O(m log m) for m = O(n) pairs, then compressed into CSR.
// Query: binary search of the point's bin key, O(log n), then a box test.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "rhizo/sdk/ContactScheme.h"

namespace rhizo {

namespace {

constexpr int kAxisBits = 21;  // 3 axes x 21 bits fit in one 64-bit key
constexpr double kAxisBins = static_cast<double>(1 << kAxisBits);

/// Bin of coordinate x along one axis, or -1 outside [0, kAxisBins) (and NaN).
/// Build and query use this same function, so a point inside a box always
/// falls in a bin between the bins of the box's corners.
double axis_bin(double x, double lo, double cell) {
  const double t = std::floor((x - lo) / cell);
  return t >= 0.0 && t < kAxisBins ? t : -1.0;
}

}  // namespace

void ContactSearch::build(const ContactSurfaces& s, double margin) {
  const int nf = s.n_facets();
  const int dim = s.dim;
  dim_ = dim;
  box_lo_.assign(static_cast<std::size_t>(nf), Vec3::Zero());
  box_hi_.assign(static_cast<std::size_t>(nf), Vec3::Zero());
  lo_ = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::max());
  double size_sum = 0.0;
  bool finite = true;
  for (int f = 0; f < nf; ++f) {
    Vec3 a = Vec3::Constant(std::numeric_limits<double>::max()), b = -a;
    const int* fn = s.facet(f);
    for (int k = 0; k < s.nodes_per_facet; ++k) {
      a = a.cwiseMin(s.master_x[static_cast<std::size_t>(fn[k])]);
      b = b.cwiseMax(s.master_x[static_cast<std::size_t>(fn[k])]);
    }
    size_sum += max_component(b - a, dim);
    a.array() -= margin;
    b.array() += margin;
    if (dim == 2) a[2] = b[2] = 0.0;
    finite = finite && a.allFinite() && b.allFinite();
    box_lo_[static_cast<std::size_t>(f)] = a;
    box_hi_[static_cast<std::size_t>(f)] = b;
    lo_ = lo_.cwiseMin(a);
    hi = hi.cwiseMax(b);
  }
  keys_.clear();
  offsets_.clear();
  entries_.clear();
  if (nf == 0 || !finite) return;  // a non-finite coordinate (a diverged iterate): nothing is near
  const double extent = max_component(hi - lo_, dim);
  cell_ = std::max({size_sum / nf + 2.0 * margin, 1e-12 * extent, std::numeric_limits<double>::min()});

  // The bins [i0, i1] (per axis) that box f overlaps; false if the grid is
  // too wide for the key.
  std::array<double, 3> i0{}, i1{};
  const auto bin_range = [&](int f) {
    for (int i = 0; i < dim; ++i) {
      i0[static_cast<std::size_t>(i)] = axis_bin(box_lo_[static_cast<std::size_t>(f)][i], lo_[i], cell_);
      i1[static_cast<std::size_t>(i)] = axis_bin(box_hi_[static_cast<std::size_t>(f)][i], lo_[i], cell_);
      if (i1[static_cast<std::size_t>(i)] < 0.0) return false;
    }
    return true;
  };
  // Only a pathological mesh (a few facets much larger than the mean, or a
  // surface over 2^21 cells long) makes the cell grow here: at most 4^dim
  // pairs per facet on average, which a mesh of bounded aspect ratio never reaches.
  const double max_pairs = static_cast<double>(1 << (2 * dim)) * nf + 64.0;
  double n_pairs = 0.0;
  for (;; cell_ *= 2.0) {
    n_pairs = 0.0;
    bool fits = true;
    for (int f = 0; f < nf && fits; ++f) {
      fits = bin_range(f);
      double n = 1.0;
      for (int i = 0; i < dim; ++i) n *= i1[static_cast<std::size_t>(i)] - i0[static_cast<std::size_t>(i)] + 1.0;
      n_pairs += n;
    }
    if (fits && n_pairs <= max_pairs) break;
  }

  // (bin key, facet) for every overlapped bin; sorted, the facets of a bin
  // are contiguous and ascending.
  std::vector<std::pair<std::uint64_t, int>> pairs;
  pairs.reserve(static_cast<std::size_t>(n_pairs));
  for (int f = 0; f < nf; ++f) {
    bin_range(f);
    for (int i = dim; i < 3; ++i) i0[static_cast<std::size_t>(i)] = i1[static_cast<std::size_t>(i)] = 0.0;
    for (double k = i0[2]; k <= i1[2]; ++k)
      for (double j = i0[1]; j <= i1[1]; ++j)
        for (double i = i0[0]; i <= i1[0]; ++i)
          pairs.emplace_back(static_cast<std::uint64_t>(i) | static_cast<std::uint64_t>(j) << kAxisBits |
                                 static_cast<std::uint64_t>(k) << (2 * kAxisBits),
                             f);
  }
  std::sort(pairs.begin(), pairs.end());
  // CSR: occupied bin b has key keys_[b] and facets entries_[offsets_[b] .. offsets_[b + 1]).
  entries_.resize(pairs.size());
  for (std::size_t e = 0; e < pairs.size(); ++e) {
    entries_[e] = pairs[e].second;
    if (e == 0 || pairs[e].first != pairs[e - 1].first) {
      keys_.push_back(pairs[e].first);
      offsets_.push_back(e);
    }
  }
  offsets_.push_back(pairs.size());
}

void ContactSearch::facets_near(const Vec3& x, std::vector<int>& out) const {
  out.clear();
  if (keys_.empty()) return;
  std::uint64_t key = 0;
  for (int i = 0; i < dim_; ++i) {
    const double t = axis_bin(x[i], lo_[i], cell_);
    if (t < 0.0) return;
    key |= static_cast<std::uint64_t>(t) << (kAxisBits * i);
  }
  const auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
  if (it == keys_.end() || *it != key) return;
  const std::size_t b = static_cast<std::size_t>(it - keys_.begin());
  // The bin's facets are sorted and unique, so out is too.
  for (std::size_t e = offsets_[b]; e < offsets_[b + 1]; ++e) {
    const int f = entries_[e];
    const Vec3& a = box_lo_[static_cast<std::size_t>(f)];
    const Vec3& h = box_hi_[static_cast<std::size_t>(f)];
    bool inside = true;
    for (int i = 0; i < dim_ && inside; ++i) inside = x[i] >= a[i] && x[i] <= h[i];
    if (inside) out.push_back(f);
  }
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
