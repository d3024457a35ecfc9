// plugins/contact_line_element/LineElement.cpp
//
// line_element: the interface between an embedded root (a chain of 1-D
// elements, design §5) and the soil around it. The host locates each root
// node s in the soil cell that contains it, at fixed natural coordinates
// (shape functions N_a, ContactSurfaces::slave_weights); the soil point at
// the node is x_bar = sum_a N_a x_a. One contact point per root node, with
// the area A = 2 pi R l_s (perimeter times tributary length). With the
// root's reference unit tangent t at the node and the reference lateral
// directions n (2-D: n = (-t_y, t_x); 3-D: n_1, n_2 = t x n_1), and the
// relative displacement of the root node and the soil point
//   w = (x_s - X_s) - (x_bar - X_bar),   dw = w - w_old (over the step):
//
//   axial slip      dg_T = t . dw                   (the law's tangential slip)
//   contact pressure p_N = p_0, prescribed           (no gap: the law is handed
//                                                    the confining pressure p_0,
//                                                    below; InterfaceLaw.h)
//   lateral tie     g_tie,k = n_k . w = 0           (a bilateral penalty spring
//                                                    eps_N, applied by the host)
//
// The confining pressure p_0 is, with `pressure: soil` (the default), the
// soil's normal stress on the root's lateral surface averaged around its
// perimeter, from the soil stress sigma at the node at the start of the step
// (ContactSurfaces::slave_stress, the host's patch fit): the mean of
// -n . sigma . n over the unit normals n perpendicular to t,
//   p_0 = -(tr sigma - t . sigma . t) / 2,  clamped at 0 in tension,
// (the two lateral directions in 3-D; in plane strain the in-plane normal and
// e_z; in axisymmetry, a root on the axis, (sigma_rr + sigma_thth)/2). It is
// lagged by one increment, so the step's equations keep an exact tangent; it
// follows a k0 state with depth, the soil's plasticity and anything else that
// changes its stress. With `pressure: constant` it is `confining_pressure`.
// So the law carries the axial shear with its friction and cohesion at the
// prescribed confining pressure p_0 (the radial stress of the soil on the
// root; tau_max = c + mu p_0), and the soil holds the root laterally with a
// stiff linear spring eps_N per unit area (both sides of the root are soil:
// a radial spring, not a unilateral contact). The frame is the reference one,
// so q is linear in the displacements of the root node and the cell's nodes:
// the jacobian rows are (t, -N_a t) and (n_k, -N_a n_k), exact; the
// Hessians are zero. What this leaves out, on purpose: the rotation of the
// root (the frame does not turn with it: valid for small root rotations),
// the change of the radial stress within an increment (p_0 is lagged),
// and slip larger than a soil cell (the soil point is fixed in its cell, as
// in ntn; pull-out beyond it slides the root through the soil without
// re-embedding). Sources: the embedded-reinforcement ("bond-slip") elements
// of concrete mechanics (Ngo & Scordelis 1967; Elwi & Hrudey 1989) and of
// root reinforcement in slopes; shear-lag check: Cox 1952.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "rhizo/sdk/Plugin.h"

namespace {

using rhizo::ContactKinematics;
using rhizo::ContactNode;
using rhizo::ContactPairing;
using rhizo::ContactSurfaces;
using rhizo::Vec3;

class LineElement final : public rhizo::ContactScheme {
public:
  static rhizo::ParameterSchema schema() {
    return rhizo::ParameterSchema(
               "embedded root of 1-D elements: each root node is tied to the soil point at the same place (fixed "
               "natural coordinates in its soil cell); axial slip through the interface law at the confining "
               "pressure p_0, lateral relative displacement held by a penalty spring; area 2 pi R x tributary length")
        .choice("pressure", "soil", {"soil", "constant"},
                "where the confining pressure p_0 the interface law sees comes from: soil = the soil's normal "
                "stress on the root surface, averaged around the perimeter, at the start of each increment "
                "(p_0 = -(tr sigma - t.sigma.t)/2, 0 in tension); constant = confining_pressure")
        .optional("confining_pressure", 0.0,
                  "with pressure: constant, the radial stress of the soil on the root that the interface law "
                  "sees (its normal pressure): tau_max = c + mu p_0; the law's cohesion needs p_0 > 0 (see its "
                  "cohesion onset)",
                  rhizo::Range::at_least(0.0), "Pa");
  }

  explicit LineElement(const rhizo::Parameters& p)
      : from_soil_(p.text("pressure") == "soil"), p0_(p.real("confining_pressure")) {
    if (from_soil_ && p.given("confining_pressure"))
      throw rhizo::ParameterError("confining_pressure",
                                  "is read only with pressure: constant (with pressure: soil, the default, the "
                                  "pressure is the soil's stress); add pressure: constant or remove it");
  }

  /// The confining pressure at slave node `is` with reference tangent t.
  double confining_pressure(const ContactSurfaces& s, std::size_t is, const Vec3& t) const {
    if (!from_soil_) return p0_;
    if (is >= s.slave_stress.size()) return 0.0;
    const rhizo::Mat3& sigma = s.slave_stress[is];
    return std::max(0.0, -0.5 * (sigma.trace() - t.dot(sigma * t)));
  }

  bool supports(rhizo::Geometry) const override { return true; }
  bool repairs() const override { return false; }
  bool embeds() const override { return true; }

  std::string check(const ContactSurfaces& s) const override {
    if (s.nodes_per_cell == 0 || s.slave_cell.size() != static_cast<std::size_t>(s.n_slave()))
      return "line_element needs slave: a root body (root:) and master: the soil element block that contains it";
    if (s.n_slave() == 0) return "the root has no nodes";
    // A node in no soil cell (slave_cell -1) is one the host let out of the
    // soil (a stem, outside_soil: free): it is never paired.
    return {};
  }

  void pair(const ContactSurfaces& s, int slave, ContactPairing& pairing) const override {
    pairing.facet = slave < static_cast<int>(s.slave_cell.size()) ? s.slave_cell[static_cast<std::size_t>(slave)] : -1;
    pairing.anchor = -1;
    pairing.xi = rhizo::Vec2::Zero();
  }

  bool kinematics(const ContactSurfaces& s, int slave, const ContactPairing& pairing,
                  ContactKinematics& out) const override {
    const std::size_t is = static_cast<std::size_t>(slave);
    if (pairing.facet < 0 || is >= s.slave_cell.size() || s.slave_cell[is] < 0) return false;
    const int dim = s.dim, npc = s.nodes_per_cell;
    if (1 + npc > rhizo::kMaxContactNodes || !(s.normal_penalty > 0.0)) return false;
    const int* cell = s.master_cells.data() + static_cast<std::ptrdiff_t>(s.slave_cell[is]) * npc;
    const double* N = s.slave_weights.data() + is * static_cast<std::size_t>(npc);

    // Relative displacement of the root node and the soil point, total and over the step.
    Vec3 w = s.slave_x[is] - s.slave_X[is], w_old = s.slave_x_old[is] - s.slave_X[is];
    for (int a = 0; a < npc; ++a) {
      const std::size_t m = static_cast<std::size_t>(cell[a]);
      w -= N[a] * (s.master_x[m] - s.master_X[m]);
      w_old -= N[a] * (s.master_x_old[m] - s.master_X[m]);
    }
    const Vec3 dw = w - w_old;

    // Reference frame: the root tangent and the lateral directions.
    const Vec3 t = s.slave_tangent[is];
    if (!(t.norm() > 0.0)) return false;
    std::array<Vec3, 2> n{Vec3::Zero(), Vec3::Zero()};
    if (dim == 2) {
      n[0] = Vec3(-t[1], t[0], 0.0);
    } else {
      n[0] = t.unitOrthogonal();
      n[1] = t.cross(n[0]);
    }

    out.n_nodes = 1 + npc;
    out.nodes[0] = ContactNode{ContactNode::slave, slave};
    for (int a = 0; a < npc; ++a) out.nodes[static_cast<std::size_t>(1 + a)] = ContactNode{ContactNode::master, cell[a]};
    out.n_tangential = 1;
    out.gap = 0.0;
    out.pressure_prescribed = true;
    out.prescribed_pressure = confining_pressure(s, is, t);
    out.slip_increment = {t.dot(dw), 0.0};
    out.normal = n[0];
    out.tangent = {t, Vec3::Zero()};
    out.xi = rhizo::Vec2::Zero();
    out.area = s.slave_area[is];
    out.jacobian.setZero();
    for (auto& H : out.hessian) H.setZero();
    out.tied_jacobian.setZero();
    out.n_tied = dim - 1;
    for (int i = 0; i < dim; ++i) {
      out.jacobian(1, i) = t[i];
      for (int a = 0; a < npc; ++a) out.jacobian(1, dim * (1 + a) + i) = -N[a] * t[i];
    }
    for (int k = 0; k < out.n_tied; ++k) {
      out.tied_gap[k] = n[static_cast<std::size_t>(k)].dot(w);
      for (int i = 0; i < dim; ++i) {
        out.tied_jacobian(k, i) = n[static_cast<std::size_t>(k)][i];
        for (int a = 0; a < npc; ++a) out.tied_jacobian(k, dim * (1 + a) + i) = -N[a] * n[static_cast<std::size_t>(k)][i];
      }
    }
    return std::isfinite(out.slip_increment[0]) && out.tied_gap.allFinite();
  }

private:
  bool from_soil_ = true;
  double p0_ = 0.0;
};

void register_line_element(rhizo::Registrar& registrar) {
  registrar.add_contact_scheme("line_element", LineElement::schema(),
                               [](const rhizo::Parameters& p) { return std::make_unique<LineElement>(p); });
}

}  // namespace

RHIZO_PLUGIN(register_line_element)
