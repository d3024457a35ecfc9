// Contract tests for every registered contact scheme (design §5 and §7,
// style.md "Tests"). The plugins are loaded from the build tree and each check
// runs once per registered scheme name, so a new scheme is covered without
// anyone writing a test for it. Configurations: a 2-D polyline of three
// segments (plane strain, and axisymmetric at r > 0), a warped quad4 facet and
// a tri3 facet (solid), each with random perturbations and random
// start-of-step positions, and with and without a carried reference tangent.
//
//   SchemaIsDocumented        a description; every parameter has a doc string and
//                             units, and a default inside its range.
//   DerivativesMatchFiniteDifferences
//                             after pair(), the jacobian of (g_N, dg_T1, dg_T2)
//                             and each of its three Hessians against central
//                             differences of kinematics() with the pairing held
//                             fixed; relative error < 1e-6 row by row / matrix by
//                             matrix; the columns beyond n_nodes * dim are zero.
//   KinematicsDependOnlyOnThePointsNodes
//                             moving any node that is not one of the point's
//                             nodes leaves g_N and dg_T unchanged (so no
//                             derivative is missing from J and H).
//   FrameAndPointAreConsistent
//                             slave node first, area = the slave's tributary area,
//                             n_tangential = dim - 1, an orthonormal frame
//                             (normal, tangents), and tangent 1 along the carried
//                             reference tangent projected on the tangent plane.
//   NoMotionGivesNoSlip       x = x_old for every node: dg_T = 0.
//   RigidMasterMotionPlusSlaveMotion
//                             master translated rigidly by c over the step, slave
//                             by c + δ: dg_T,α = τ_α · δ (the relative displacement).
// A scheme that pairs once in the reference configuration (repairs() false:
// ntn) gets scenes whose slave nodes coincide with master nodes in the
// reference configuration (scene_for); the checks are the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "contract/ContactScene.h"
#include "contract/ContractHelpers.h"
#include "rhizo/plugin/PluginManager.h"

namespace {

using rhizo::ContactKinematics;
using rhizo::ContactNode;
using rhizo::ContactPairing;
using rhizo::ContactScheme;
using rhizo::Geometry;
using rhizo::Vec3;
using rhizo::contract::ContactScene;

constexpr double kFdStep = 1.0e-6;       // [m]; the scenes are O(1 m)
constexpr double kFdTolerance = 1.0e-6;  // relative error of the derivatives
constexpr double kFdFloor = 1.0e-6;      // scale below which an entry counts as zero
constexpr int kTrials = 4;               // random configurations per scene

struct LoadedPlugins {
  rhizo::PluginManager manager;
  std::vector<std::string> warnings;
  std::string error;
};

LoadedPlugins& plugins() {
  static LoadedPlugins loaded = [] {
    LoadedPlugins p;
    try {
      p.warnings = p.manager.load_directories({RHIZO_BUILD_PLUGIN_DIR});
    } catch (const std::exception& e) {
      p.error = e.what();
    }
    return p;
  }();
  return loaded;
}

std::vector<std::string> scheme_names() { return plugins().manager.names(rhizo::PluginKind::contact_scheme); }

// --- the configurations ------------------------------------------------------

enum class SceneKind { segments_plane_strain, segments_axisymmetric, quad4, tri3 };

const char* scene_name(SceneKind k) {
  switch (k) {
    case SceneKind::segments_plane_strain: return "segments_plane_strain";
    case SceneKind::segments_axisymmetric: return "segments_axisymmetric";
    case SceneKind::quad4: return "quad4";
    case SceneKind::tri3: return "tri3";
  }
  return "?";
}

Geometry scene_geometry(SceneKind k) {
  switch (k) {
    case SceneKind::segments_plane_strain: return Geometry::plane_strain;
    case SceneKind::segments_axisymmetric: return Geometry::axisymmetric;
    default: return Geometry::solid;
  }
}

/// A random configuration of `kind`. The master surface faces +y (2-D) or +z
/// (3-D), the slave nodes lie within a few hundredths of it, some in
/// penetration; every node's start-of-step position differs from its current
/// one by up to 0.03 in each direction.
ContactScene make_scene(SceneKind kind, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ContactScene sc;
  sc.geometry = scene_geometry(kind);
  if (kind == SceneKind::segments_plane_strain || kind == SceneKind::segments_axisymmetric) {
    const double r0 = kind == SceneKind::segments_axisymmetric ? 2.0 : 0.0;  // axis at x = 0
    // Master body below: the polyline runs in -x, so its outward normal is +y.
    for (int i = 0; i < 4; ++i) sc.add_master({r0 + 1.5 - i + 0.1 * u(rng), 0.15 * u(rng), 0.0});
    sc.facets = {0, 1, 1, 2, 2, 3};
    for (double x : {0.0, 1.0, -1.0, 0.45})
      sc.add_slave({r0 + x + 0.15 * u(rng), 0.04 * u(rng) + 0.01, 0.0}, 0.1 + 0.05 * u(rng));
  } else if (kind == SceneKind::quad4) {
    sc.dim = 3;
    sc.nodes_per_facet = 4;
    const double corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // counter-clockwise seen from +z
    for (const auto& c : corner) sc.add_master({c[0] + 0.15 * u(rng), c[1] + 0.15 * u(rng), 0.15 * u(rng)});
    sc.facets = {0, 1, 2, 3};
    sc.add_slave({0.2 + 0.2 * u(rng), -0.1 + 0.2 * u(rng), 0.04 * u(rng) + 0.01});
    sc.add_slave({-0.4 + 0.2 * u(rng), 0.5 + 0.2 * u(rng), 0.04 * u(rng) - 0.01});
  } else {
    sc.dim = 3;
    sc.nodes_per_facet = 3;
    sc.add_master({0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)});
    sc.add_master({1.2 + 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)});
    sc.add_master({0.1 + 0.1 * u(rng), 1.1 + 0.1 * u(rng), 0.1 * u(rng)});
    sc.facets = {0, 1, 2};
    sc.add_slave({0.35 + 0.1 * u(rng), 0.3 + 0.1 * u(rng), 0.04 * u(rng) + 0.01});
    sc.add_slave({0.6 + 0.1 * u(rng), 0.2 + 0.1 * u(rng), 0.04 * u(rng) - 0.01});
  }
  const auto move = [&](std::vector<Vec3>& x, std::vector<Vec3>& x_old) {
    for (std::size_t k = 0; k < x.size(); ++k) {
      x_old[k] = x[k];
      for (int i = 0; i < sc.dim; ++i) x_old[k][i] -= 0.03 * u(rng);
    }
  };
  move(sc.slave_x, sc.slave_x_old);
  move(sc.master_x, sc.master_x_old);
  sc.build();
  return sc;
}

/// The scene for `scheme`. A scheme that pairs once (repairs() false, ntn)
/// pairs in the reference configuration, node to node, so its scene is
/// conforming in the reference configuration: each slave node's reference
/// position is that of the master node nearest to it now. The current and
/// start-of-step positions, which the kinematics use, are unchanged; the
/// re-pairing schemes ignore the reference positions of the slave nodes.
ContactScene scene_for(const ContactScheme& scheme, SceneKind kind, unsigned seed) {
  ContactScene sc = make_scene(kind, seed);
  if (scheme.repairs()) return sc;
  for (std::size_t k = 0; k < sc.slave_x.size(); ++k) {
    std::size_t nearest = 0;
    for (std::size_t m = 1; m < sc.master_x.size(); ++m)
      if ((sc.master_x[m] - sc.slave_x[k]).norm() < (sc.master_x[nearest] - sc.slave_x[k]).norm()) nearest = m;
    sc.conform_slave_reference(k, nearest);
  }
  return sc;
}

/// The carried tangent of trial t: none for even t, a fixed direction near
/// the surface's first tangent otherwise.
Vec3 reference_tangent(const ContactScene& sc, int trial) {
  if (trial % 2 == 0) return Vec3::Zero();
  return sc.dim == 2 ? Vec3(-0.995, 0.0998, 0.0).normalized() : Vec3(0.8, 0.55, 0.2).normalized();
}

std::vector<SceneKind> scenes_for(const ContactScheme& scheme) {
  std::vector<SceneKind> out;
  for (SceneKind k : {SceneKind::segments_plane_strain, SceneKind::segments_axisymmetric, SceneKind::quad4,
                      SceneKind::tri3})
    if (scheme.supports(scene_geometry(k))) out.push_back(k);
  return out;
}

// --- comparisons -------------------------------------------------------------

double relative_error(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  const double scale = std::max({A.cwiseAbs().maxCoeff(), B.cwiseAbs().maxCoeff(), kFdFloor});
  return (A - B).cwiseAbs().maxCoeff() / scale;
}

Eigen::Vector3d values(const ContactKinematics& k) {
  return {k.gap, k.slip_increment[0], k.slip_increment[1]};
}

// --- one scheme at a time ----------------------------------------------------

class ContactSchemeContract : public ::testing::TestWithParam<std::string> {
protected:
  void SetUp() override {
    entry_ = plugins().manager.find(rhizo::PluginKind::contact_scheme, GetParam());
    ASSERT_NE(entry_, nullptr) << "contact scheme '" << GetParam() << "' vanished from the registry";
    const std::map<std::string, rhizo::Parameters::Value> none;
    scheme_ = plugins().manager.make_contact_scheme(GetParam(), rhizo::contract::make_parameters(entry_->schema, none));
    ASSERT_NE(scheme_, nullptr);
  }

  /// Calls `check(scene, slave, pairing, kinematics)` for every paired slave
  /// node of every random configuration the scheme supports; fails if a
  /// configuration has no paired node at all.
  template <class Check>
  void for_each_point(Check check) {
    if (scheme_->embeds()) GTEST_SKIP() << "a surface-contact check; embedded schemes: EmbeddedKinematics";
    for (SceneKind kind : scenes_for(*scheme_)) {
      for (int trial = 0; trial < kTrials; ++trial) {
        ContactScene sc = scene_for(*scheme_, kind, 1000u * static_cast<unsigned>(kind) + static_cast<unsigned>(trial));
        int n_paired = 0;
        for (int s = 0; s < static_cast<int>(sc.slave_x.size()); ++s) {
          SCOPED_TRACE(std::string(scene_name(kind)) + " trial " + std::to_string(trial) + " slave " +
                       std::to_string(s));
          ContactPairing pairing;
          pairing.reference_tangent = reference_tangent(sc, trial);
          scheme_->pair(sc.surfaces(), s, pairing);
          if (pairing.facet < 0) continue;
          ContactKinematics k;
          if (!scheme_->kinematics(sc.surfaces(), s, pairing, k)) continue;
          ++n_paired;
          check(sc, s, pairing, k);
        }
        EXPECT_GT(n_paired, 0) << scene_name(kind) << " trial " << trial << ": no slave node was paired";
      }
    }
  }

  const rhizo::PluginEntry* entry_ = nullptr;
  std::shared_ptr<const ContactScheme> scheme_;
};

TEST_P(ContactSchemeContract, SchemaIsDocumented) {
  const rhizo::ParameterSchema& schema = entry_->schema;
  EXPECT_FALSE(schema.description().empty()) << "the schema needs a one-line description";
  for (const rhizo::ParameterSpec& spec : schema.specs()) {
    EXPECT_FALSE(spec.doc.empty()) << "'" << spec.name << "' has no doc string";
    EXPECT_FALSE(spec.units.empty() && spec.type == rhizo::ParameterType::real) << "'" << spec.name << "' has no units";
    if (!spec.required && spec.type == rhizo::ParameterType::real) {
      EXPECT_TRUE(spec.range.contains(std::get<double>(spec.default_value)))
          << "default of '" << spec.name << "' is outside " << spec.range.to_string();
    }
  }
}

TEST_P(ContactSchemeContract, DerivativesMatchFiniteDifferences) {
  for_each_point([&](ContactScene& sc, int s, const ContactPairing& pairing, const ContactKinematics& k) {
    const int dim = sc.dim, n_dofs = k.n_nodes * dim;
    ASSERT_GE(k.n_nodes, 2);
    ASSERT_LE(n_dofs, rhizo::kMaxContactDofs);
    Eigen::MatrixXd J_fd(3, n_dofs);
    std::array<Eigen::MatrixXd, 3> H_fd;
    for (auto& H : H_fd) H.resize(n_dofs, n_dofs);
    for (int j = 0; j < n_dofs; ++j) {
      const ContactNode node = k.nodes[static_cast<std::size_t>(j / dim)];
      double& x = sc.coordinate(node, j % dim);
      const double x0 = x;
      ContactKinematics side[2];
      for (int sign = 0; sign < 2; ++sign) {
        x = x0 + (sign == 0 ? kFdStep : -kFdStep);
        ASSERT_TRUE(scheme_->kinematics(sc.surfaces(), s, pairing, side[sign])) << "perturbed dof " << j;
      }
      x = x0;
      J_fd.col(j) = (values(side[0]) - values(side[1])) / (2.0 * kFdStep);
      for (int q = 0; q < 3; ++q)
        H_fd[static_cast<std::size_t>(q)].col(j) =
            (side[0].jacobian.row(q).head(n_dofs) - side[1].jacobian.row(q).head(n_dofs)).transpose() /
            (2.0 * kFdStep);
    }
    const Eigen::MatrixXd J = k.jacobian.leftCols(n_dofs);
    const char* row_name[3] = {"g_N", "dg_T1", "dg_T2"};
    for (int q = 0; q < 3; ++q) {
      EXPECT_LT(relative_error(J.row(q), J_fd.row(q)), kFdTolerance)
          << "d" << row_name[q] << "/du\nanalytic " << J.row(q) << "\nfd       " << J_fd.row(q);
      const Eigen::MatrixXd H = k.hessian[static_cast<std::size_t>(q)].topLeftCorner(n_dofs, n_dofs);
      EXPECT_LT(relative_error(H, H_fd[static_cast<std::size_t>(q)]), kFdTolerance)
          << "d2" << row_name[q] << "/du2\nanalytic\n" << H << "\nfd\n" << H_fd[static_cast<std::size_t>(q)];
      EXPECT_EQ(k.jacobian.row(q).tail(rhizo::kMaxContactDofs - n_dofs).cwiseAbs().maxCoeff(), 0.0);
    }
    if (dim == 2) {
      EXPECT_EQ(k.jacobian.row(2).cwiseAbs().maxCoeff(), 0.0) << "no second tangent in 2-D";
    }
  });
}

TEST_P(ContactSchemeContract, KinematicsDependOnlyOnThePointsNodes) {
  for_each_point([&](ContactScene& sc, int s, const ContactPairing& pairing, const ContactKinematics& k) {
    const auto listed = [&](ContactNode::Side side, int index) {
      for (int a = 0; a < k.n_nodes; ++a)
        if (k.nodes[static_cast<std::size_t>(a)].side == side && k.nodes[static_cast<std::size_t>(a)].index == index)
          return true;
      return false;
    };
    for (int side = 0; side < 2; ++side) {
      const int n = side == 0 ? static_cast<int>(sc.slave_x.size()) : static_cast<int>(sc.master_x.size());
      for (int index = 0; index < n; ++index) {
        const ContactNode node{side, index};
        if (listed(ContactNode::Side(side), index)) continue;
        for (int i = 0; i < sc.dim; ++i) {
          double& x = sc.coordinate(node, i);
          const double x0 = x;
          x += 1e-3;
          ContactKinematics moved;
          ASSERT_TRUE(scheme_->kinematics(sc.surfaces(), s, pairing, moved));
          x = x0;
          EXPECT_EQ(values(moved), values(k))
              << (side == 0 ? "slave" : "master") << " node " << index
              << " is not a node of the point but moving it changes its kinematics";
        }
      }
    }
  });
}

TEST_P(ContactSchemeContract, FrameAndPointAreConsistent) {
  for_each_point([&](ContactScene& sc, int s, const ContactPairing& pairing, const ContactKinematics& k) {
    EXPECT_EQ(k.nodes[0].side, ContactNode::slave);
    EXPECT_EQ(k.nodes[0].index, s);
    for (int a = 1; a < k.n_nodes; ++a) EXPECT_EQ(k.nodes[static_cast<std::size_t>(a)].side, ContactNode::master);
    EXPECT_EQ(k.area, sc.slave_area[static_cast<std::size_t>(s)]);
    EXPECT_EQ(k.n_tangential, sc.dim - 1);
    EXPECT_NEAR(k.normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(k.tangent[0].norm(), 1.0, 1e-12);
    EXPECT_NEAR(k.tangent[0].dot(k.normal), 0.0, 1e-12);
    if (sc.dim == 3) {
      EXPECT_NEAR(k.tangent[1].norm(), 1.0, 1e-12);
      EXPECT_NEAR(k.tangent[1].dot(k.normal), 0.0, 1e-12);
      EXPECT_NEAR(k.tangent[1].dot(k.tangent[0]), 0.0, 1e-12);
      EXPECT_NEAR(k.normal.cross(k.tangent[0]).dot(k.tangent[1]), 1.0, 1e-12) << "right-handed (n, t1, t2)";
    } else {
      EXPECT_EQ(k.normal[2], 0.0);
      EXPECT_EQ(k.tangent[0][2], 0.0);
      EXPECT_EQ(k.slip_increment[1], 0.0);
    }
    const Vec3& t = pairing.reference_tangent;
    if (t.norm() > 0.0) {
      const Vec3 expected = (t - t.dot(k.normal) * k.normal).normalized();
      EXPECT_LT((k.tangent[0] - expected).norm(), 1e-12) << "tangent 1 must follow the carried reference tangent";
    }
  });
}

TEST_P(ContactSchemeContract, NoMotionGivesNoSlip) {
  if (scheme_->embeds()) GTEST_SKIP() << "a surface-contact check; embedded schemes: EmbeddedKinematics";
  for (SceneKind kind : scenes_for(*scheme_)) {
    for (int trial = 0; trial < kTrials; ++trial) {
      ContactScene sc = scene_for(*scheme_, kind, 7u + 1000u * static_cast<unsigned>(kind) + static_cast<unsigned>(trial));
      sc.slave_x_old = sc.slave_x;
      sc.master_x_old = sc.master_x;
      int n_paired = 0;
      for (int s = 0; s < static_cast<int>(sc.slave_x.size()); ++s) {
        ContactPairing pairing;
        pairing.reference_tangent = reference_tangent(sc, trial);
        scheme_->pair(sc.surfaces(), s, pairing);
        ContactKinematics k;
        if (pairing.facet < 0 || !scheme_->kinematics(sc.surfaces(), s, pairing, k)) continue;
        ++n_paired;
        EXPECT_EQ(k.slip_increment[0], 0.0) << scene_name(kind) << " slave " << s;
        EXPECT_EQ(k.slip_increment[1], 0.0) << scene_name(kind) << " slave " << s;
      }
      EXPECT_GT(n_paired, 0) << scene_name(kind);
    }
  }
}

TEST_P(ContactSchemeContract, RigidMasterMotionPlusSlaveMotion) {
  if (scheme_->embeds()) GTEST_SKIP() << "a surface-contact check; embedded schemes: EmbeddedKinematics";
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (SceneKind kind : scenes_for(*scheme_)) {
    for (int trial = 0; trial < kTrials; ++trial) {
      ContactScene sc = scene_for(*scheme_, kind, 13u + 1000u * static_cast<unsigned>(kind) + static_cast<unsigned>(trial));
      // The step: the master translated by c, each slave node by c + δ_s.
      Vec3 c = Vec3::Zero(), delta = Vec3::Zero();
      for (int i = 0; i < sc.dim; ++i) c[i] = 0.05 * u(rng);
      for (std::size_t m = 0; m < sc.master_x.size(); ++m) sc.master_x_old[m] = sc.master_x[m] - c;
      int n_paired = 0;
      for (int s = 0; s < static_cast<int>(sc.slave_x.size()); ++s) {
        for (int i = 0; i < sc.dim; ++i) delta[i] = 0.02 * u(rng);
        sc.slave_x_old[static_cast<std::size_t>(s)] = sc.slave_x[static_cast<std::size_t>(s)] - c - delta;
        ContactPairing pairing;
        pairing.reference_tangent = reference_tangent(sc, trial);
        scheme_->pair(sc.surfaces(), s, pairing);
        ContactKinematics k;
        if (pairing.facet < 0 || !scheme_->kinematics(sc.surfaces(), s, pairing, k)) continue;
        ++n_paired;
        for (int a = 0; a < sc.dim - 1; ++a)
          EXPECT_NEAR(k.slip_increment[a], k.tangent[static_cast<std::size_t>(a)].dot(delta), 1e-14)
              << scene_name(kind) << " slave " << s << " tangent " << a;
      }
      EXPECT_GT(n_paired, 0) << scene_name(kind);
    }
  }
}


/// An empty scene for an embedded scheme: one linear soil cell (quad4 in
/// plane strain, hex8 in 3-D) to be filled by the test.
ContactScene embedded_scene(int dim) {
  ContactScene sc;
  sc.dim = dim;
  sc.geometry = dim == 3 ? Geometry::solid : Geometry::plane_strain;
  sc.nodes_per_cell = dim == 3 ? 8 : 4;
  sc.cell_type = dim == 3 ? rhizo::MasterCellType::hex8 : rhizo::MasterCellType::quad4;
  return sc;
}

// Embedded schemes (embeds(): line_element). A root node inside one soil cell
// with random weights, tangent and motion: the derivatives of q and of the
// tied components match central differences, the point's nodes are the root
// node and the cell's, and with no relative motion there is no slip.
TEST_P(ContactSchemeContract, EmbeddedKinematics) {
  if (!scheme_->embeds()) GTEST_SKIP() << "not an embedded scheme";
  for (int dim : {2, 3}) {
    for (int trial = 0; trial < kTrials; ++trial) {
      std::mt19937 rng(500u + 10u * static_cast<unsigned>(dim) + static_cast<unsigned>(trial));
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      ContactScene sc = embedded_scene(dim);
      for (int a = 0; a < sc.nodes_per_cell; ++a) {
        Vec3 X(a & 1 ? 1.0 : -1.0, a & 2 ? 1.0 : -1.0, dim == 3 ? (a & 4 ? 1.0 : -1.0) : 0.0);
        for (int i = 0; i < dim; ++i) X[i] += 0.1 * u(rng);
        sc.add_master(X);
        sc.cells.push_back(a);
      }
      sc.add_slave(Vec3(0.1 * u(rng), 0.1 * u(rng), dim == 3 ? 0.1 * u(rng) : 0.0), 0.2);
      sc.build();  // reference = current positions
      sc.slave_cell = {0};
      double sum = 0.0;
      for (int a = 0; a < sc.nodes_per_cell; ++a) sum += sc.slave_weights.emplace_back(1.0 + 0.5 * u(rng));
      for (double& w : sc.slave_weights) w /= sum;
      Vec3 t(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
      sc.slave_tangent = {t.normalized()};
      sc.normal_penalty = 1.0e3;
      // Motion: current positions away from the reference, start of step in between.
      for (auto* x : {&sc.slave_x, &sc.master_x})
        for (auto& p : *x)
          for (int i = 0; i < dim; ++i) p[i] += 0.05 * u(rng);
      sc.slave_x_old = sc.slave_x;
      sc.master_x_old = sc.master_x;
      for (auto* x : {&sc.slave_x_old, &sc.master_x_old})
        for (auto& p : *x)
          for (int i = 0; i < dim; ++i) p[i] -= 0.03 * u(rng);
      ContactPairing pairing;
      scheme_->pair(sc.surfaces(), 0, pairing);
      ASSERT_EQ(pairing.facet, 0) << "the pairing is the slave node's cell";
      ContactKinematics k;
      ASSERT_TRUE(scheme_->kinematics(sc.surfaces(), 0, pairing, k));
      ASSERT_EQ(k.n_nodes, 1 + sc.nodes_per_cell);
      EXPECT_EQ(k.nodes[0].side, ContactNode::slave);
      for (int a = 1; a < k.n_nodes; ++a) EXPECT_EQ(k.nodes[static_cast<std::size_t>(a)].side, ContactNode::master);
      EXPECT_EQ(k.area, 0.2);
      const int n_dofs = k.n_nodes * dim;
      for (int j = 0; j < n_dofs; ++j) {
        double& x = sc.coordinate(k.nodes[static_cast<std::size_t>(j / dim)], j % dim);
        const double x0 = x;
        ContactKinematics side[2];
        for (int sign = 0; sign < 2; ++sign) {
          x = x0 + (sign == 0 ? kFdStep : -kFdStep);
          side[sign].n_tied = 0;
          ASSERT_TRUE(scheme_->kinematics(sc.surfaces(), 0, pairing, side[sign]));
        }
        x = x0;
        const Eigen::Vector3d dq = (values(side[0]) - values(side[1])) / (2.0 * kFdStep);
        const Eigen::Vector3d dt = (side[0].tied_gap - side[1].tied_gap) / (2.0 * kFdStep);
        for (int r = 0; r < 3; ++r) {
          EXPECT_NEAR(k.jacobian(r, j), dq[r], 1e-7) << "dim " << dim << " row " << r << " dof " << j;
          if (r < k.n_tied) {
            EXPECT_NEAR(k.tied_jacobian(r, j), dt[r], 1e-7) << "dim " << dim << " tie " << r << " dof " << j;
          }
        }
        for (int r = 0; r < 3; ++r)
          EXPECT_EQ(k.hessian[static_cast<std::size_t>(r)].topLeftCorner(n_dofs, n_dofs).cwiseAbs().maxCoeff(), 0.0)
              << "linear kinematics";
      }
      // No motion over the step: no slip.
      sc.slave_x_old = sc.slave_x;
      sc.master_x_old = sc.master_x;
      ASSERT_TRUE(scheme_->kinematics(sc.surfaces(), 0, pairing, k));
      EXPECT_EQ(k.slip_increment[0], 0.0);
    }
  }
}

// line_element's confining pressure from the soil (issue 16, item 3): with
// pressure: soil the law sees p_0 = the mean of -n . sigma . n over the
// directions n perpendicular to the root, here by quadrature around the
// perimeter (720 directions, exact for the quadratic integrand), for random
// stresses and tangents; 0 in tension; and the constant when asked for.
TEST(LineElementPressure, IsTheSoilStressAveragedAroundThePerimeter) {
  const auto* entry = plugins().manager.find(rhizo::PluginKind::contact_scheme, "line_element");
  ASSERT_NE(entry, nullptr);
  const auto make = [&](const std::map<std::string, rhizo::Parameters::Value>& given) {
    return plugins().manager.make_contact_scheme("line_element", rhizo::contract::make_parameters(entry->schema, given));
  };
  const auto soil = make({});
  const auto constant = make({{"pressure", std::string("constant")}, {"confining_pressure", 2.5e4}});
  std::mt19937 rng(77u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int dim : {2, 3}) {
    for (int trial = 0; trial < 8; ++trial) {
      ContactScene sc = embedded_scene(dim);
      for (int a = 0; a < sc.nodes_per_cell; ++a) {
        sc.add_master(Vec3(a & 1 ? 1.0 : -1.0, a & 2 ? 1.0 : -1.0, dim == 3 ? (a & 4 ? 1.0 : -1.0) : 0.0));
        sc.cells.push_back(a);
        sc.slave_weights.push_back(1.0 / sc.nodes_per_cell);
      }
      sc.add_slave(Vec3::Zero(), 0.2);
      sc.build();
      sc.slave_cell = {0};
      const Vec3 t = Vec3(u(rng), u(rng), dim == 3 ? u(rng) : 0.0).normalized();
      sc.slave_tangent = {t};
      sc.normal_penalty = 1.0e9;
      rhizo::Mat3 M;
      for (int i = 0; i < 9; ++i) M(i / 3, i % 3) = u(rng);
      // A compressive stress (negative definite, -1e5 .. -1e4 Pa) and its opposite in tension.
      const rhizo::Mat3 sigma = -5.0e4 * (M * M.transpose() + 0.2 * rhizo::Mat3::Identity());
      // The perimeter average: the normals perpendicular to t (3-D: a circle of them; plane strain:
      // the in-plane normal and e_z, the two lateral directions of the root).
      const Vec3 n1 = dim == 3 ? Vec3(t.unitOrthogonal()) : Vec3(-t[1], t[0], 0.0);
      const Vec3 n2 = dim == 3 ? Vec3(t.cross(n1)) : Vec3(0.0, 0.0, 1.0);
      double mean = 0.0;
      constexpr int kDirections = 720;
      for (int k = 0; k < kDirections; ++k) {
        const double th = 2.0 * std::numbers::pi * k / kDirections;
        const Vec3 n = std::cos(th) * n1 + std::sin(th) * n2;
        mean -= n.dot(sigma * n) / kDirections;
      }
      ContactPairing pairing;
      ContactKinematics k;
      sc.slave_stress = {sigma};
      soil->pair(sc.surfaces(), 0, pairing);
      ASSERT_TRUE(soil->kinematics(sc.surfaces(), 0, pairing, k));
      // The scheme prescribes the pressure and reports no gap (ContactScheme.h).
      EXPECT_TRUE(k.pressure_prescribed);
      EXPECT_EQ(k.gap, 0.0);
      EXPECT_NEAR(k.prescribed_pressure, mean, 1e-9 * std::abs(mean)) << "dim " << dim;
      sc.slave_stress = {-sigma};
      ASSERT_TRUE(soil->kinematics(sc.surfaces(), 0, pairing, k));
      EXPECT_EQ(k.prescribed_pressure, 0.0) << "no pressure in tension";
      ASSERT_TRUE(constant->kinematics(sc.surfaces(), 0, pairing, k));
      EXPECT_NEAR(k.prescribed_pressure, 2.5e4, 1e-9 * 2.5e4) << "pressure: constant ignores the soil";
    }
  }
  // confining_pressure given with pressure: soil is an input error, not ignored.
  EXPECT_THROW(make({{"confining_pressure", 1.0e4}}), rhizo::ParameterError);
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(Registered, ContactSchemeContract, ::testing::ValuesIn(scheme_names()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ContactSchemeContract);

// The registry itself: the built-in schemes are there (otherwise the suite
// above would silently be empty).
TEST(ContactSchemeRegistry, BuiltInSchemesAreRegistered) {
  ASSERT_TRUE(plugins().error.empty()) << "loading " << RHIZO_BUILD_PLUGIN_DIR << ": " << plugins().error;
  const std::vector<std::string> names = scheme_names();
  for (const char* expected : {"ntn", "nts", "nts_stabilised", "line_element"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end())
        << "'" << expected << "' is not registered from " << RHIZO_BUILD_PLUGIN_DIR;
}

}  // namespace
