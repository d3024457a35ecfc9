// Root bodies of 1-D elements and the line_element scheme (issue 5).
//
// 1. Pull-out of an axial truss root from a rigid soil (cases/pullout_line_element,
//    axisymmetric; the same with plane strain and a 3-D hex8 box) against the
//    shear-lag closed form (Cox 1952, Br. J. Appl. Phys. 3:72; interface-spring
//    form of fibre pull-out, Gao, Mai & Cotterell 1988, ZAMP 39:550):
//      beta^2 = 2 pi r k / (E A),  head stiffness K = E A beta tanh(beta L),
//      peak  P = 2 pi r L (c + mu p_0)  (every point slipping at the confining pressure p_0).
//    Measured (60 trusses): K -4.1e-4 (the RSML roots +6.4e-4), P 8e-14 .. 2.5e-8;
//    asserted K 5e-3, P 3e-7.
// 2. A cantilevered root beam (rotation-free, tests/cases/inputs/root_cantilever.yaml)
//    against Euler-Bernoulli theory, tip load P = 3 E I delta / L^3 (measured
//    -3.1e-4 with 40 elements, asserted 3e-3);
//    and at large deflection against the elastica of a cantilever under a
//    vertical tip load (Mattiasson 1981, IJNME 17:145, table 1): at
//    P L^2 / (E I) = 1 the tip deflects by w/L = 0.30172 and moves in by
//    u/L = 0.05643. Prescribing w gives P and u (measured -3.6e-4 and -3.5e-4,
//    asserted 4e-3; the table's 5 digits are good to 2e-5).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "CaseRunner.h"

namespace rhizo::testing {
namespace {

enum PullColumn { pull_force, head_uy, interface_force, n_contact, n_stick, n_slip };

struct PullVariant {
  const char* name;
  const char* file;
  std::vector<std::string> overrides;
};

void PrintTo(const PullVariant& v, std::ostream* os) { *os << v.name; }

class LineElementShearLag : public ::testing::TestWithParam<PullVariant> {};

TEST_P(LineElementShearLag, ElasticStiffnessAndPeakForce) {
  const PullVariant& v = GetParam();
  const CaseResult r = run_case(v.file, v.overrides, std::string(RHIZO_CASE_OUT) + "/line_element_" + v.name);
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  const double radius = 1.0e-3, L = 0.03, E = 5.0e7, k = 1.0e8, c = 1.0e4, mu = 0.45, p0 = 1.0e4;
  const double A = std::numbers::pi * radius * radius;
  const double beta = std::sqrt(2.0 * std::numbers::pi * radius * k / (E * A));
  const double K = E * A * beta * std::tanh(beta * L);
  const auto& first = r.history.front();
  ASSERT_EQ(first[n_stick], first[n_contact]);
  ASSERT_EQ(first[n_contact], 61.0) << "one contact point per root node";
  EXPECT_NEAR(first[pull_force] / first[head_uy], K, 5e-3 * K) << "beta L = " << beta * L;
  std::size_t peak = 0;
  for (std::size_t i = 0; i < r.history.size(); ++i)
    if (r.history[i][pull_force] > r.history[peak][pull_force]) peak = i;
  const auto& at = r.history[peak];
  ASSERT_EQ(at[n_slip], at[n_contact]) << "the peak must be the fully slipping state";
  const double P = 2.0 * std::numbers::pi * radius * L * (c + mu * p0);
  EXPECT_NEAR(at[pull_force], P, 3e-7 * P);
  EXPECT_NEAR(at[interface_force], at[pull_force], 1e-6 * P) << "the interface carries the whole pull";
  std::cout << "[ measured ] " << v.name << ": K " << first[pull_force] / first[head_uy] / K - 1 << ", P "
            << at[pull_force] / P - 1 << "\n";
}

INSTANTIATE_TEST_SUITE_P(
    Geometries, LineElementShearLag,
    ::testing::Values(PullVariant{"axisymmetric", RHIZO_CASES_DIR "/pullout_line_element/pullout.yaml", {}},
                      PullVariant{"plane_strain", RHIZO_CASES_DIR "/pullout_line_element/pullout.yaml",
                                  {"problem.geometry=plane_strain"}},
                      PullVariant{"solid_hex8", RHIZO_CASE_INPUTS "/pullout_line_element_3d.yaml", {}},
                      // The same roots read from RSML files (issue 16): a SmartRoot-style
                      // tracing in pixels (2-D) and an MRI-style file in cm (3-D).
                      PullVariant{"rsml_plane_strain", RHIZO_CASE_INPUTS "/pullout_rsml_2d.yaml", {}},
                      PullVariant{"rsml_solid_hex8", RHIZO_CASE_INPUTS "/pullout_rsml_3d.yaml", {}}),
    [](const ::testing::TestParamInfo<PullVariant>& info) { return std::string(info.param.name); });

// A root whose radius tapers linearly from 1.5 mm to 0.5 mm (RSML radius
// function, tests/data/rsml/tapered_3d.rsml): the fully slipping peak is
// the shear strength times the lateral surface, P = 2 pi (c + mu p_0) int r ds,
// which the per-point radius must reproduce (segment radii at the cells'
// middles integrate a linear taper exactly): with the mean radius 1 mm, the
// peak of the uniform root. Measured 6e-9 relative; asserted 1e-7.
TEST(RsmlRoot, TaperedRootPeakIsTheShearStrengthTimesItsSurface) {
  const CaseResult r = run_case(RHIZO_CASE_INPUTS "/pullout_rsml_3d.yaml",
                                {"bodies.root.root.rsml=../../data/rsml/tapered_3d.rsml"},
                                std::string(RHIZO_CASE_OUT) + "/rsml_tapered");
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  double peak = 0.0;
  for (const auto& row : r.history) peak = std::max(peak, row[pull_force]);
  const double c = 1.0e4, mu = 0.45, p0 = 1.0e4, L = 0.03, mean_radius = 1.0e-3;
  const double P = 2.0 * std::numbers::pi * (c + mu * p0) * mean_radius * L;
  EXPECT_NEAR(peak, P, 1e-7 * P);
}

// The root builder on a branched RSML system (tests/data/rsml/tapered_branched_3d.rsml):
// a lateral joins its parent at the parent's nearest node (one node, not two),
// a second-order lateral whose first point is a node of its parent shares it,
// and every segment takes the radius of the file's function at its middle.
TEST(RsmlRoot, BranchedSystemJoinsLateralsAtTheirParentsNodes) {
  CaseOptions options;
  options.overrides = {"bodies.root.root.rsml=../../data/rsml/tapered_branched_3d.rsml",
                       "bodies.root.root.element_size=1.0", "mesh.generate.0.origin=[-0.01, -0.04, -0.01]",
                       "mesh.generate.0.size=[0.02, 0.04, 0.02]"};
  options.output_directory = std::string(RHIZO_CASE_OUT) + "/rsml_branched";
  const Model model = read_case(RHIZO_CASE_INPUTS "/pullout_rsml_3d.yaml", options);
  const Body* root = nullptr;
  for (const Body& b : model.bodies)
    if (b.is_root()) root = &b;
  ASSERT_NE(root, nullptr);
  const RootSpec& spec = *root->root;
  EXPECT_EQ(spec.nodes.size(), 8u) << "4 on the tap root, 3 on the lateral, 1 on the second-order lateral";
  ASSERT_EQ(spec.segments.size(), 7u);
  ASSERT_EQ(spec.segment_radius.size(), 7u);
  const double expected[7] = {4.0 / 3.0e3, 1.0e-3, 2.0 / 3.0e3, 0.4e-3, 0.375e-3, 0.325e-3, 0.2e-3};
  for (int s = 0; s < 7; ++s) EXPECT_NEAR(spec.radius_of(s), expected[s], 1e-15) << "segment " << s;
  // The lateral's first segment starts at the tap root's node at y = -10 mm.
  const Vec3& joint = model.mesh.nodes[static_cast<std::size_t>(spec.segments[3][0])];
  EXPECT_NEAR((joint - Vec3(0.0, -0.01, 0.0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(spec.segments[3][0], spec.segments[0][1]);
  EXPECT_EQ(model.mesh.node_sets.at("root_tips").size(), 3u) << "the tap root's tip and both laterals' tips";
}

enum BeamColumn { tip_force, tip_uy, tip_ux };

constexpr double kE = 5.0e7, kR = 1.0e-3, kL = 0.1;
const double kEI = kE * 0.25 * std::numbers::pi * kR * kR * kR * kR;

TEST(RootBeam, CantileverTipLoadMatchesEulerBernoulli) {
  const CaseResult r = run_case(RHIZO_CASE_INPUTS "/root_cantilever.yaml", {},
                                std::string(RHIZO_CASE_OUT) + "/root_cantilever_small");
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  const auto& last = r.history.back();
  const double P = 3.0 * kEI * last[tip_uy] / (kL * kL * kL);
  EXPECT_NEAR(last[tip_force], P, 3e-3 * P);
  std::cout << "[ measured ] cantilever: P " << last[tip_force] / P - 1 << "\n";
}

TEST(RootBeam, LargeDeflectionMatchesElastica) {
  const double w = 0.30172 * kL;  // Mattiasson 1981 at P L^2 / (E I) = 1
  const CaseResult r = run_case(RHIZO_CASE_INPUTS "/root_cantilever.yaml",
                                {"boundary_conditions.2.displacement.y=" + std::to_string(w) + " * t", "steps.0.dt=0.05",
                                 "steps.0.dt_max=0.05"},
                                std::string(RHIZO_CASE_OUT) + "/root_cantilever_large");
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  const auto& last = r.history.back();
  const double P = kEI / (kL * kL);
  EXPECT_NEAR(last[tip_force], P, 4e-3 * P);
  EXPECT_NEAR(last[tip_ux], -0.05643 * kL, 4e-3 * 0.05643 * kL);
  std::cout << "[ measured ] elastica: P " << last[tip_force] / P - 1 << ", u " << last[tip_ux] / (-0.05643 * kL) - 1
            << "\n";
}

}  // namespace
}  // namespace rhizo::testing
