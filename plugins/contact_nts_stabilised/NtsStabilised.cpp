// plugins/contact_nts_stabilised/NtsStabilised.cpp
//
// nts_stabilised: node-to-segment contact with a stable pairing (design §5;
// theory and the reasons it works in docs/theory/contact_schemes.md).
//
// 2-D (plane strain, axisymmetric): a smooth normal field. Nodal normals
//   n_m = unit(Σ_{f ∋ m} n_f)                      (unit facet normals around master node m)
// are interpolated on each segment, ñ(ξ) = (1-ξ) n_1 + ξ n_2, and the slave
// node projects along that field:
//   (x_s - x̄(ξ)) × ñ(ξ) = 0,   g_N = (x_s - x̄(ξ))·ñ/|ñ|,   normal ñ/|ñ|.
// A vertex's nodal normal is shared by both segments, so g_N and the normal
// are continuous when the projection passes from one segment to the next, and
// the fan of nodal normals covers the dead zone of a convex vertex: no node is
// lost and the contact force does not jump (Zavarise & De Lorenzis 2009 on the
// defect of the classic scheme).
// Pairing (Tomobe, Fujisawa & Murakami 2019, Soils and Foundations 59(6),
// 1860-1874; plantFEM): anchored on the master node m nearest the slave node;
// of the segments adjacent to m, the one whose projection has ξ ∈ [0, 1]
// carries the point; at a tie the side indicator sign((x_s - x_m)·t_m) picks
// it, t_m = the tangent at m. Hysteresis against ping-pong: while the previous
// segment's projection stays in [-h, 1 + h], it is kept. Within that band the
// segment is extrapolated past the vertex, so at a vertex where the surface
// turns by θ the gap jumps by about h L sin θ when the node is re-paired
// (measured in tests/unit/test_contact_schemes.cpp); hysteresis = 0 keeps g_N
// and n continuous everywhere and suits masters with sharp vertices.
//
// 3-D (solid, tri3 or quad4 facets): the same pairing with the facet normal
// (a smooth 3-D field would give ~17 nodes per point, more than a contact
// point holds): keep the previous facet while the projection stays inside it
// extended by h of its parametric length; else the facet around the nearest
// master node that contains the projection; else the one whose clamped
// projection is nearest (this covers the dead zone at a convex edge by
// extending the nearest facet's plane, with the normal jump of the classic
// scheme).
//
// In both: a node whose nearest master node is not on the facet containing its
// projection is paired with the nearest containing facet found by the search.
// Sign convention: g_N < 0 is penetration; the normal points out of the
// master body. Kinematics and exact derivatives: plugins/contact_nts/NodeToSegment.h.
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

#include "NodeToSegment.h"
#include "rhizo/sdk/Plugin.h"

namespace {

namespace nts = rhizo::node_to_segment;
using rhizo::Vec2;
using rhizo::Vec3;

class NtsStabilised final : public rhizo::ContactScheme {
public:
  static rhizo::ParameterSchema schema() {
    return rhizo::ParameterSchema(
               "node-to-segment contact with a smooth nodal-normal field in 2-D (no dead zone, no normal jump at "
               "vertices) and pairing anchored on the nearest master node, with hysteresis (Tomobe et al. 2019)")
        .optional("hysteresis", 0.05,
                  "fraction of a facet's parametric length by which a projection may leave the current facet "
                  "before the node is re-paired",
                  rhizo::Range::closed(0.0, 0.5), "-");
  }

  explicit NtsStabilised(const rhizo::Parameters& p) : hysteresis_(p.real("hysteresis")) {}

  bool supports(rhizo::Geometry) const override { return true; }

  void pair(const rhizo::ContactSurfaces& s, int slave, rhizo::ContactPairing& pairing) const override {
    if (!s.search)
      throw std::logic_error("contact scheme 'nts_stabilised': the host did not build ContactSurfaces::search");
    const Vec3& xs = s.slave_x[static_cast<std::size_t>(slave)];
    const auto accept = [&](int facet, const nts::Projection& pr) {
      pairing.facet = facet;
      pairing.xi = pr.xi;
    };

    // 1. Hysteresis: keep the previous facet while the projection is near it.
    if (pairing.facet >= 0 && pairing.facet < s.n_facets()) {
      const nts::Projection pr = project(s, slave, pairing.facet, pairing.xi);
      if (pr.found && std::abs(pr.gap) <= s.search_radius && inside(s, pr, hysteresis_)) return accept(pairing.facet, pr);
    }
    pairing.facet = -1;

    // 2. Anchor on the nearest master node: the adjacent facet that contains
    //    the projection, the side indicator at a tie (2-D).
    const int m = s.search->nearest_node(s, xs);
    pairing.anchor = m;
    if (m < 0) return;
    int best = -1;
    nts::Projection best_pr;
    int n_inside = 0;
    for (int f : s.facets_of(m)) {
      const nts::Projection pr = project(s, slave, f, Vec2::Zero());
      if (!pr.found || std::abs(pr.gap) > s.search_radius || !inside(s, pr, nts::kInsideTolerance)) continue;
      ++n_inside;
      if (best < 0 || std::abs(pr.gap) < std::abs(best_pr.gap)) {
        best = f;
        best_pr = pr;
      }
    }
    if (s.dim == 2 && n_inside > 1) {
      // Side indicator: forward along the tangent at m is the segment that starts at m.
      Vec3 n_m = Vec3::Zero();
      for (int f : s.facets_of(m)) {
        const int* fn = s.facet(f);
        const Vec3 a = s.master_x[static_cast<std::size_t>(fn[1])] - s.master_x[static_cast<std::size_t>(fn[0])];
        n_m += Vec3(a[1], -a[0], 0.0).normalized();
      }
      const Vec3 t_m(-n_m[1], n_m[0], 0.0);
      const bool forward = (xs - s.master_x[static_cast<std::size_t>(m)]).dot(t_m) >= 0.0;
      for (int f : s.facets_of(m)) {
        if (s.facet(f)[forward ? 0 : 1] != m) continue;
        const nts::Projection pr = project(s, slave, f, Vec2::Zero());
        if (pr.found && std::abs(pr.gap) <= s.search_radius && inside(s, pr, nts::kInsideTolerance))
          return accept(f, pr);
      }
    }
    if (best >= 0) return accept(best, best_pr);

    // 3. The nearest facet found by the search that contains the projection.
    thread_local std::vector<int> near;
    s.search->facets_near(xs, near);
    for (int f : near) {
      const nts::Projection pr = project(s, slave, f, Vec2::Zero());
      if (!pr.found || std::abs(pr.gap) > s.search_radius || !inside(s, pr, nts::kInsideTolerance)) continue;
      if (best < 0 || std::abs(pr.gap) < std::abs(best_pr.gap)) {
        best = f;
        best_pr = pr;
      }
    }
    if (best >= 0 || s.dim == 2) {
      if (best >= 0) accept(best, best_pr);
      return;
    }

    // 4. 3-D: the facet around m whose clamped projection is nearest.
    double best_distance = std::numeric_limits<double>::infinity();
    for (int f : s.facets_of(m)) {
      const nts::Projection pr = project(s, slave, f, Vec2::Zero());
      if (!pr.found) continue;
      const Vec2 clamped = nts::clamp_to_facet(s.dim, s.nodes_per_facet, pr.xi);
      const double distance = (xs - nts::point_on_facet(s, f, clamped)).norm();
      if (distance <= s.search_radius && distance < best_distance) {
        best = f;
        best_pr = pr;
        best_distance = distance;
      }
    }
    if (best >= 0) accept(best, best_pr);
  }

  bool kinematics(const rhizo::ContactSurfaces& s, int slave, const rhizo::ContactPairing& pairing,
                  rhizo::ContactKinematics& out) const override {
    if (pairing.facet < 0 || pairing.facet >= s.n_facets()) return false;
    if (s.dim == 2) return nts::smooth_segment_kinematics(s, slave, pairing.facet, pairing, out);
    return nts::facet_kinematics(s, slave, pairing.facet, pairing, out);
  }

private:
  static nts::Projection project(const rhizo::ContactSurfaces& s, int slave, int facet, const Vec2& xi_start) {
    if (s.dim == 2) return nts::project_on_smooth_segment(s, slave, facet);
    return nts::project_on_facet(s, slave, facet, xi_start);
  }
  static bool inside(const rhizo::ContactSurfaces& s, const nts::Projection& pr, double extension) {
    return nts::inside_facet(s.dim, s.nodes_per_facet, pr.xi, extension);
  }

  double hysteresis_ = 0.05;  ///< h, fraction of a facet's parametric length [-]
};

void register_nts_stabilised(rhizo::Registrar& registrar) {
  registrar.add_contact_scheme("nts_stabilised", NtsStabilised::schema(),
                               [](const rhizo::Parameters& p) { return std::make_unique<NtsStabilised>(p); });
}

}  // namespace

RHIZO_PLUGIN(register_nts_stabilised)
