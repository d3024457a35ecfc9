// plugins/contact_ntn/Ntn.cpp
//
// ntn: node-to-node contact for conforming interfaces (design §5; Wriggers
// 2006 §4.2, the node-to-node element). Each slave node is paired, once, at
// the start of the run, with the master node at the same reference position
// (within match_tolerance times the size of the master facets at that node),
// and the pair is never changed (repairs() = false). With the master node m,
// its reference outward normal n0 and the reference frame (tau_1, tau_2):
//
//   gap             g_N    = (x_s - x_m) . n0                    (negative in penetration)
//   slip increment  dg_T,a = tau_a . [(x_s - x_s,old) - (x_m - x_m,old)]
//   normal          n0     = unit(sum over the master facets at m of their unit
//                            outward normals), reference configuration
//   frame           tau_1  = unit(t - (t . n0) n0), t = the pairing's carried
//                            tangent when it is usable, else the first edge of
//                            the first facet at m (2-D: (-n_y, n_x));
//                   tau_2  = n0 x tau_1 (3-D)
//
// The normal and the frame are fixed (reference configuration), so q =
// (g_N, dg_T) is linear in the displacements of the two nodes: the jacobian
// rows are (+n0, -n0) and (+tau_a, -tau_a), exact; the Hessians are zero.
// What this leaves out, on purpose: the rotation of the interface (valid for
// small rotations of the master surface), and the motion of the contact
// point along the master surface: the slip is the relative displacement of
// the two paired nodes, which is the slip on the surface only while they
// still face each other (slip small next to the facet size). At large slip a
// slave node stays tied to its original partner, however far it has moved:
// that failure is part of what the scheme comparisons show
// (docs/theory/contact_schemes.md, "ntn").
// Geometries: plane strain, axisymmetric (the host puts 2 pi r into the slave
// area) and solid, with any master facet type.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "rhizo/sdk/Plugin.h"

namespace {

using rhizo::ContactKinematics;
using rhizo::ContactNode;
using rhizo::ContactPairing;
using rhizo::ContactSurfaces;
using rhizo::Vec3;

/// Unit outward normal of master facet f in the reference configuration
/// (2-D: master body on the left of the segment; 3-D: counter-clockwise seen
/// from outside, so the normal of the corner triangle, or the quad's diagonals).
Vec3 facet_normal(const ContactSurfaces& s, int f) {
  const int* fn = s.facet(f);
  const auto X = [&](int k) { return s.master_X[static_cast<std::size_t>(fn[k])]; };
  Vec3 n;
  if (s.dim == 2) {
    const Vec3 a = X(1) - X(0);
    n = Vec3(a[1], -a[0], 0.0);
  } else if (s.nodes_per_facet == 4) {
    n = (X(2) - X(0)).cross(X(3) - X(1));
  } else {
    n = (X(1) - X(0)).cross(X(2) - X(0));
  }
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

/// The reference size of the master surface at node m: the largest distance
/// from m to another node of a facet at m.
double local_size(const ContactSurfaces& s, int m) {
  double h = 0.0;
  const Vec3& Xm = s.master_X[static_cast<std::size_t>(m)];
  for (int f : s.facets_of(m)) {
    const int* fn = s.facet(f);
    for (int k = 0; k < s.nodes_per_facet; ++k) h = std::max(h, (s.master_X[static_cast<std::size_t>(fn[k])] - Xm).norm());
  }
  return h;
}

std::string point_text(const Vec3& X, int dim) {
  std::ostringstream os;
  os << "(" << X[0] << ", " << X[1];
  if (dim == 3) os << ", " << X[2];
  os << ")";
  return os.str();
}

class Ntn final : public rhizo::ContactScheme {
public:
  static rhizo::ParameterSchema schema() {
    return rhizo::ParameterSchema(
               "node-to-node contact for conforming interfaces: each slave node is tied, once, to the master node "
               "at its reference position; gap along the master's reference nodal normal, slip = relative "
               "tangential displacement of the pair (valid while the pair still faces each other: small slip)")
        .optional("match_tolerance", 1.0e-8,
                  "largest reference distance between a slave node and its master node, as a fraction of the "
                  "size of the master facets at that node",
                  rhizo::Range::open(0.0, 1.0), "-");
  }

  explicit Ntn(const rhizo::Parameters& p) : tolerance_(p.real("match_tolerance")) {}

  bool supports(rhizo::Geometry) const override { return true; }
  bool repairs() const override { return false; }

  std::string check(const ContactSurfaces& s) const override {
    // Master nodes sorted along x, so that each slave node is matched in
    // O(log n + k) (no all-pairs loop).
    const int nm = s.n_master();
    if (nm == 0) return "the master surface has no nodes";
    std::vector<int> order(static_cast<std::size_t>(nm));
    std::iota(order.begin(), order.end(), 0);
    const auto x_of = [&](int m) { return s.master_X[static_cast<std::size_t>(m)][0]; };
    std::sort(order.begin(), order.end(), [&](int a, int b) { return x_of(a) < x_of(b); });
    std::vector<double> h(static_cast<std::size_t>(nm));
    double h_max = 0.0;
    for (int m = 0; m < nm; ++m) h_max = std::max(h_max, h[static_cast<std::size_t>(m)] = local_size(s, m));
    const double window = tolerance_ * h_max;
    for (int k = 0; k < s.n_slave(); ++k) {
      const Vec3& X = s.slave_X[static_cast<std::size_t>(k)];
      auto it = std::lower_bound(order.begin(), order.end(), X[0] - window,
                                 [&](int m, double x) { return x_of(m) < x; });
      bool found = false;
      for (; it != order.end() && x_of(*it) <= X[0] + window && !found; ++it)
        found = (s.master_X[static_cast<std::size_t>(*it)] - X).norm() <= tolerance_ * h[static_cast<std::size_t>(*it)];
      if (found) continue;
      // The first unmatched node: report it with its nearest master node.
      int nearest = 0;
      double best = std::numeric_limits<double>::infinity();
      for (int m = 0; m < nm; ++m) {
        const double d = (s.master_X[static_cast<std::size_t>(m)] - X).norm();
        if (d < best) {
          best = d;
          nearest = m;
        }
      }
      std::ostringstream os;
      os << "ntn needs conforming interface nodes, but the slave node at " << point_text(X, s.dim) << " (slave node "
         << k + 1 << " of " << s.n_slave() << ") has no master node at its reference position: the nearest is at "
         << point_text(s.master_X[static_cast<std::size_t>(nearest)], s.dim) << ", " << best
         << " m away (tolerance " << tolerance_ * h[static_cast<std::size_t>(nearest)]
         << " m); mesh both sides with the same nodes on the interface, or use nts_stabilised";
      return os.str();
    }
    return {};
  }

  void pair(const ContactSurfaces& s, int slave, ContactPairing& pairing) const override {
    const Vec3& X = s.slave_X[static_cast<std::size_t>(slave)];
    const auto matches = [&](int m) {
      return (s.master_X[static_cast<std::size_t>(m)] - X).norm() <= tolerance_ * local_size(s, m);
    };
    int match = -1;
    // Candidates: the nodes of the facets near the slave node now; the
    // pairing is made at the first assembly, when the nodes are near their
    // reference positions. Otherwise (a large first displacement) every
    // master node, once.
    if (s.search) {
      thread_local std::vector<int> near;
      s.search->facets_near(s.slave_x[static_cast<std::size_t>(slave)], near);
      for (std::size_t i = 0; i < near.size() && match < 0; ++i)
        for (int k = 0; k < s.nodes_per_facet && match < 0; ++k)
          if (matches(s.facet(near[i])[k])) match = s.facet(near[i])[k];
    }
    for (int m = 0; m < s.n_master() && match < 0; ++m)
      if (matches(m)) match = m;
    pairing.anchor = match;
    pairing.facet = match >= 0 && !s.facets_of(match).empty() ? s.facets_of(match)[0] : -1;
    pairing.xi = rhizo::Vec2::Zero();
    if (pairing.facet < 0) pairing.anchor = -1;
  }

  bool kinematics(const ContactSurfaces& s, int slave, const ContactPairing& pairing,
                  ContactKinematics& out) const override {
    const int m = pairing.anchor;
    if (m < 0 || m >= s.n_master() || pairing.facet < 0) return false;
    const int dim = s.dim;
    // Reference nodal normal.
    Vec3 n = Vec3::Zero();
    for (int f : s.facets_of(m)) n += facet_normal(s, f);
    if (!(n.norm() > 0.0)) return false;
    n.normalize();
    // Frame: the carried tangent if usable (as nts), else the surface's own.
    Vec3 t = pairing.reference_tangent;
    for (int i = dim; i < 3; ++i) t[i] = 0.0;
    const double t_len = t.norm();
    if (!(t_len > 0.0 && (t - t.dot(n) * n).norm() > 1e-3 * t_len)) {
      if (dim == 2) {
        t = Vec3(-n[1], n[0], 0.0);
      } else {
        const int* fn = s.facet(s.facets_of(m)[0]);
        t = s.master_X[static_cast<std::size_t>(fn[1])] - s.master_X[static_cast<std::size_t>(fn[0])];
        if ((t - t.dot(n) * n).norm() <= 1e-3 * t.norm()) t = n.unitOrthogonal();
      }
    }
    std::array<Vec3, 2> tau{(t - t.dot(n) * n).normalized(), Vec3::Zero()};
    if (dim == 3) tau[1] = n.cross(tau[0]);

    const std::size_t is = static_cast<std::size_t>(slave), im = static_cast<std::size_t>(m);
    const Vec3 d = s.slave_x[is] - s.master_x[im];
    const Vec3 rel = (s.slave_x[is] - s.slave_x_old[is]) - (s.master_x[im] - s.master_x_old[im]);
    out.n_nodes = 2;
    out.nodes[0] = ContactNode{ContactNode::slave, slave};
    out.nodes[1] = ContactNode{ContactNode::master, m};
    out.n_tangential = dim - 1;
    out.gap = d.dot(n);
    out.slip_increment = {tau[0].dot(rel), dim == 3 ? tau[1].dot(rel) : 0.0};
    out.normal = n;
    out.tangent = tau;
    out.xi = rhizo::Vec2::Zero();
    out.area = s.slave_area[is];
    out.jacobian.setZero();
    for (auto& H : out.hessian) H.setZero();  // linear kinematics
    const Vec3* row[3] = {&n, &tau[0], &tau[1]};
    for (int q = 0; q < 1 + out.n_tangential; ++q)
      for (int i = 0; i < dim; ++i) {
        out.jacobian(q, i) = (*row[q])[i];
        out.jacobian(q, dim + i) = -(*row[q])[i];
      }
    return std::isfinite(out.gap) && out.slip_increment.allFinite();
  }

private:
  double tolerance_ = 1.0e-8;
};

void register_ntn(rhizo::Registrar& registrar) {
  registrar.add_contact_scheme("ntn", Ntn::schema(), [](const rhizo::Parameters& p) { return std::make_unique<Ntn>(p); });
}

}  // namespace

RHIZO_PLUGIN(register_ntn)
