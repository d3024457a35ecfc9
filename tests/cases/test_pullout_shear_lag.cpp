// Pull-out of an elastic root from a rigid soil (cases/pullout_axisymmetric)
// against shear-lag theory (Cox 1952, Br. J. Appl. Phys. 3:72; in the
// interface-spring form of fibre pull-out, Gao, Mai & Cotterell 1988,
// ZAMP 39:550): a bar of axial stiffness E A embedded over a length L in an
// interface of shear stiffness k per unit area (here the tangential penalty)
// around its perimeter 2 pi r obeys E A u'' = 2 pi r k u, so
//   beta^2 = 2 pi r k / (E A),   head stiffness  K = E A beta tanh(beta L),
// and once the whole interface slips the force is P = 2 pi r L tau_max with
// tau_max = c + mu p the Mohr-Coulomb strength at the confining pressure p.
// The confining pressure is the closed form of the interference delta = 1 um
// against the rigid hole: the root (nu = 0) shrinks by p R / E and the
// penetration is p / eps_N, so p = eps_N delta / (1 + eps_N R / E) = 8331.9 Pa.
// Measured: K -1.72 % (60 x 2 root cells), P -1.6e-4 (both schemes);
// asserted K 5 %, P 2e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "CaseRunner.h"

namespace rhizo::testing {
namespace {

enum Column { pull_force, head_uy, interface_force, normal_force, n_contact, n_stick, n_slip };

class ShearLag : public ::testing::TestWithParam<const char*> {};

TEST_P(ShearLag, ElasticStiffnessAndPeakForce) {
  const CaseResult r = run_case(std::string(RHIZO_CASES_DIR) + "/pullout_axisymmetric/pullout.yaml",
                                {"interfaces.root_soil.scheme.type=" + std::string(GetParam())},
                                std::string(RHIZO_CASE_OUT) + "/pullout_axisymmetric_" + GetParam());
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  // The case's data: root radius (with its 1 um interference) and length,
  // Young's modulus, tangential penalty, cohesion, friction coefficient.
  const double radius = 1.001e-3, L = 0.03, E = 5.0e7, k = 1.0e8, c = 1.0e4, mu = 0.45;
  const double eps_N = 1.0e10, interference = 1.0e-6;
  const double A = std::numbers::pi * radius * radius;
  const double beta = std::sqrt(2.0 * std::numbers::pi * radius * k / (E * A));
  const double K = E * A * beta * std::tanh(beta * L);
  // Elastic: the first increment, all points sticking.
  const auto& first = r.history.front();
  ASSERT_EQ(first[n_stick], first[n_contact]);
  EXPECT_NEAR(first[pull_force] / first[head_uy], K, 0.05 * K) << "beta L = " << beta * L;
  // Peak: the largest force, reached with every contact point slipping.
  std::size_t peak = 0;
  for (std::size_t i = 0; i < r.history.size(); ++i)
    if (r.history[i][pull_force] > r.history[peak][pull_force]) peak = i;
  const auto& at = r.history[peak];
  ASSERT_EQ(at[n_slip], at[n_contact]) << "the peak must be the fully slipping state";
  // The confining pressure of the interference (above), over the contact
  // area: 2 pi r L less the half segment of the head node, which has left
  // the hole.
  const double p = eps_N * interference / (1.0 + eps_N * radius / E);
  const double contact_area = 2.0 * std::numbers::pi * radius * L * (1.0 - 0.5 / 60.0);
  const double P = contact_area * (c + mu * p);
  EXPECT_NEAR(at[normal_force], p * contact_area, 6e-3 * p * contact_area) << "measured -5.9e-4";
  EXPECT_NEAR(at[pull_force], P, 2e-3 * P);
  EXPECT_NEAR(at[interface_force], at[pull_force], 1e-8 * P) << "the interface carries the whole pull";
}

INSTANTIATE_TEST_SUITE_P(Schemes, ShearLag, ::testing::Values("nts", "nts_stabilised"));

}  // namespace
}  // namespace rhizo::testing
