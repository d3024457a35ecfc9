// Single-element triaxial tests of modified_cam_clay through `rhizo run`
// (issue 3): one hexahedron, isotropic initial stress p0, displacement
// expressions, the volume-averaged stress history.
// Closed forms (design §6; Borja & Tamagnini 1998 with this elasticity):
//  - undrained: p_f = p0 (R/2)^Lambda, Lambda = (lambda - kappa)/lambda,
//    R = p_c0/p0, q_f = M p_f (exact at one material point);
//  - drained (constant cell pressure, q = 3 (p - p0)): p_f = 3 p0/(3 - M),
//    q_f = M p_f, approached asymptotically as the axial strain grows.
#include <gtest/gtest.h>

#include <cmath>

#include "CaseRunner.h"

namespace rhizo::testing {
namespace {

struct PQ {
  double p, q;
};
PQ invariants(const std::vector<double>& h) {  // columns sxx, syy, szz; axis y
  return {-(h[0] + h[1] + h[2]) / 3.0, h[0] - h[1]};
}

constexpr double p0 = 1.0e5, M = 1.2, lambda = 0.2, kappa = 0.04;

TEST(CamClayTriaxial, UndrainedCriticalStateNormallyAndHeavilyOverconsolidated) {
  for (double R : {1.0, 10.0}) {
    const CaseResult r = run_case(std::string(RHIZO_CASE_INPUTS) + "/mcc_undrained.yaml",
                                  {"bodies.soil.material.preconsolidation_pressure=" + std::to_string(R * p0)},
                                  std::string(RHIZO_CASE_OUT) + "/mcc_undrained_R" + std::to_string(int(R)));
    ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
    const double pf = p0 * std::pow(R / 2.0, (lambda - kappa) / lambda);
    const PQ f = invariants(r.history.back());
    // Measured (100 increments): 2.6e-11 and 6.8e-10 in p, 6.5e-12 and 1.7e-10 in q.
    EXPECT_NEAR(f.p, pf, 1e-8 * pf) << "R = " << R;
    EXPECT_NEAR(f.q, M * pf, 1e-8 * M * pf) << "R = " << R;
  }
}

TEST(CamClayTriaxial, DrainedEndsOnTheCriticalStateLine) {
  const CaseResult r = run_case(std::string(RHIZO_CASE_INPUTS) + "/mcc_drained.yaml", {},
                                std::string(RHIZO_CASE_OUT) + "/mcc_drained");
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  const double pf = 3 * p0 / (3 - M);
  for (const auto& h : r.history) {
    const PQ s = invariants(h);
    EXPECT_NEAR(s.q, 3 * (s.p - p0), 1e-6 * p0) << "the drained stress path q = 3 (p - p0)";
  }
  const PQ f = invariants(r.history.back());
  // After 40 % axial strain the state is within 1 % of the critical state and
  // still approaching it.
  EXPECT_NEAR(f.p, pf, 1e-2 * pf);
  EXPECT_NEAR(f.q, M * pf, 1e-2 * M * pf);
  const PQ before = invariants(r.history[r.history.size() - 10]);
  EXPECT_LT(std::abs(f.q / f.p - M), std::abs(before.q / before.p - M));
}

}  // namespace
}  // namespace rhizo::testing
