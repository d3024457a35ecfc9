// Requirement: ContactSearch::facets_near returns exactly the facets whose
// bounding box, inflated by the margin, contains the point (sorted, unique),
// and nearest_node the nearest node of those facets (ties: lowest index), on
// flat and curved surfaces in 2-D and 3-D, a flat one with zero-thickness
// boxes, a single facet, facets of very different sizes and no facet at all.
// Checked against a brute-force scan of every facet.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "rhizo/sdk/ContactScheme.h"

namespace rhizo {
namespace {

struct Surface {
  int dim = 2;
  int nodes_per_facet = 2;
  std::vector<Vec3> x;
  std::vector<int> facets;
  ContactSurfaces view() const {
    ContactSurfaces s;
    s.dim = dim;
    s.geometry = dim == 2 ? Geometry::plane_strain : Geometry::solid;
    s.master_x = x;
    s.master_x_old = x;
    s.master_X = x;
    s.master_facets = facets;
    s.nodes_per_facet = nodes_per_facet;
    return s;
  }
};

/// 2-D polyline of m segments, y = amp sin(2 pi x) with nodes jittered by `jitter` h.
Surface curve(int m, double amp, double jitter, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Surface s;
  const double h = 1.0 / m;
  for (int i = 0; i <= m; ++i) {
    const double t = i * h + jitter * h * u(rng);
    s.x.emplace_back(t, amp * std::sin(2 * M_PI * t) + jitter * h * u(rng), 0.0);
  }
  for (int i = 0; i < m; ++i) s.facets.insert(s.facets.end(), {i + 1, i});
  return s;
}

/// 2-D closed circle of m segments (curved in every direction), radius 1 +- jitter h.
Surface circle(int m, double jitter, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Surface s;
  const double h = 2 * M_PI / m;
  for (int i = 0; i < m; ++i) {
    const double r = 1.0 + jitter * h * u(rng);
    s.x.emplace_back(r * std::cos(i * h), r * std::sin(i * h), 0.0);
  }
  for (int i = 0; i < m; ++i) s.facets.insert(s.facets.end(), {(i + 1) % m, i});
  return s;
}

/// 3-D sheet of m x m quads, z = amp sin(2 pi x) sin(2 pi y), nodes jittered by `jitter` h.
Surface sheet(int m, double amp, double jitter, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Surface s;
  s.dim = 3;
  s.nodes_per_facet = 4;
  const double h = 1.0 / m;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= m; ++i) {
      const double a = i * h + jitter * h * u(rng), b = j * h + jitter * h * u(rng);
      s.x.emplace_back(a, b, amp * std::sin(2 * M_PI * a) * std::sin(2 * M_PI * b) + jitter * h * u(rng));
    }
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      const int a = j * (m + 1) + i;
      s.facets.insert(s.facets.end(), {a, a + 1, a + m + 2, a + m + 1});
    }
  return s;
}

/// 3-D unit sphere of triangles (latitude-longitude quads split in two).
Surface sphere(int m) {
  Surface s;
  s.dim = 3;
  s.nodes_per_facet = 3;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i < 2 * m; ++i) {
      const double th = M_PI * j / m, ph = M_PI * i / m;
      s.x.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
    }
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < 2 * m; ++i) {
      const int a = j * 2 * m + i, b = j * 2 * m + (i + 1) % (2 * m);
      s.facets.insert(s.facets.end(), {a, b, b + 2 * m});
      s.facets.insert(s.facets.end(), {a, b + 2 * m, a + 2 * m});
    }
  return s;
}

/// Inflated bounding box of facet f, computed as the search states it.
void facet_box(const Surface& s, int f, double margin, Vec3& lo, Vec3& hi) {
  lo = Vec3::Constant(std::numeric_limits<double>::max());
  hi = -lo;
  for (int k = 0; k < s.nodes_per_facet; ++k) {
    lo = lo.cwiseMin(s.x[static_cast<std::size_t>(s.facets[static_cast<std::size_t>(f * s.nodes_per_facet + k)])]);
    hi = hi.cwiseMax(s.x[static_cast<std::size_t>(s.facets[static_cast<std::size_t>(f * s.nodes_per_facet + k)])]);
  }
  lo.array() -= margin;
  hi.array() += margin;
}

/// Builds the search and compares both queries with brute force at random
/// points in (and around) the surface's box, at every node and at every box corner.
void check(const Surface& s, double margin, std::mt19937_64& rng, const std::string& what) {
  SCOPED_TRACE(what);
  const ContactSurfaces view = s.view();
  ContactSearch search;
  search.build(view, margin);
  const int nf = view.n_facets();
  std::vector<Vec3> lo(static_cast<std::size_t>(nf)), hi(lo);
  Vec3 all_lo = Vec3::Constant(-1.0), all_hi = Vec3::Constant(1.0);
  for (int f = 0; f < nf; ++f) {
    facet_box(s, f, margin, lo[static_cast<std::size_t>(f)], hi[static_cast<std::size_t>(f)]);
    if (f == 0) all_lo = lo[0], all_hi = hi[0];
    all_lo = all_lo.cwiseMin(lo[static_cast<std::size_t>(f)]);
    all_hi = all_hi.cwiseMax(hi[static_cast<std::size_t>(f)]);
  }
  std::vector<Vec3> points = s.x;
  for (int f = 0; f < nf; ++f) points.insert(points.end(), {lo[static_cast<std::size_t>(f)], hi[static_cast<std::size_t>(f)]});
  const Vec3 pad = 0.1 * (all_hi - all_lo) + Vec3::Constant(1e-3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 4000; ++k) {
    Vec3 p;
    for (int i = 0; i < 3; ++i) p[i] = all_lo[i] - pad[i] + u(rng) * (all_hi[i] - all_lo[i] + 2 * pad[i]);
    points.push_back(p);
  }
  if (s.dim == 3 && all_hi[2] == all_lo[2])  // a flat sheet: points exactly on its plane too
    for (int k = 0; k < 1000; ++k) points.emplace_back(u(rng), u(rng), all_lo[2]);
  if (s.dim == 2)
    for (Vec3& p : points) p[2] = 7.0;  // 2-D: z is not a coordinate
  int n_found = 0;
  std::vector<int> near, expected;
  for (const Vec3& p : points) {
    expected.clear();
    int best = -1;
    double best_d = std::numeric_limits<double>::max();
    for (int f = 0; f < nf; ++f) {
      bool inside = true;
      for (int i = 0; i < s.dim; ++i)
        inside = inside && p[i] >= lo[static_cast<std::size_t>(f)][i] && p[i] <= hi[static_cast<std::size_t>(f)][i];
      if (!inside) continue;
      expected.push_back(f);
      for (int k = 0; k < s.nodes_per_facet; ++k) {
        const int v = s.facets[static_cast<std::size_t>(f * s.nodes_per_facet + k)];
        const double d = (s.x[static_cast<std::size_t>(v)] - p).squaredNorm();
        if (d < best_d || (d == best_d && v < best)) best_d = d, best = v;
      }
    }
    search.facets_near(p, near);
    ASSERT_EQ(near, expected) << "at (" << p.transpose() << ")";
    ASSERT_EQ(search.nearest_node(view, p), best) << "at (" << p.transpose() << ")";
    n_found += !expected.empty();
  }
  if (nf > 0) {
    EXPECT_GT(n_found, 0);
  }
}

TEST(ContactSearch, MatchesBruteForceIn2D) {
  std::mt19937_64 rng(1);
  check(curve(500, 0.05, 0.3, rng), 0.5 / 500, rng, "wavy curve");
  check(curve(2000, 0.3, 0.0, rng), 0.25 / 2000, rng, "steep wavy curve");
  check(circle(700, 0.5, rng), 0.01, rng, "jittered circle");
  check(curve(300, 0.0, 0.0, rng), 0.0, rng, "flat line, no margin: zero-height boxes");
  check(curve(1, 0.0, 0.0, rng), 0.1, rng, "one segment");
}

TEST(ContactSearch, MatchesBruteForceIn3D) {
  std::mt19937_64 rng(2);
  check(sheet(40, 0.05, 0.3, rng), 0.5 / 40, rng, "wavy sheet of quads");
  check(sphere(24), 0.02, rng, "sphere of triangles");
  check(sheet(30, 0.0, 0.0, rng), 0.0, rng, "flat sheet, no margin: zero-thickness boxes");
  check(sheet(1, 0.0, 0.0, rng), 0.1, rng, "one quad");
}

TEST(ContactSearch, FacetsOfVeryDifferentSizes) {
  // One segment 1000 times longer than the others, which the bins must still find.
  std::mt19937_64 rng(3);
  Surface s = curve(200, 0.05, 0.2, rng);
  s.x.emplace_back(-5.0, 0.5, 0.0);
  s.x.emplace_back(5.0, 0.6, 0.0);
  const int n = static_cast<int>(s.x.size());
  s.facets.insert(s.facets.end(), {n - 1, n - 2});
  check(s, 0.5 / 200, rng, "a long segment among short ones");
}

TEST(ContactSearch, NoFacetsFindsNothing) {
  Surface s;
  ContactSearch search;
  search.build(s.view(), 0.1);
  std::vector<int> near{3};
  search.facets_near(Vec3::Zero(), near);
  EXPECT_TRUE(near.empty());
  EXPECT_EQ(search.nearest_node(s.view(), Vec3::Zero()), -1);
}

}  // namespace
}  // namespace rhizo
