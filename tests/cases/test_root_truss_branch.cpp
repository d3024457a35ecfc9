// A large pull increment on a finely divided embedded truss root must stay on
// the physical branch (fem/RootElement.h, truss_admissible): the
// Green-Lagrange truss carries the same force inverted, and its compressive
// force falls past lambda = 1/sqrt(3), so a Newton iterate could converge to a
// folded root. Seen with cases/studies/pullout_schemes/embedded_root.yaml at
// 90 cells and a 0.25 mm increment after full slip: 1 of 91 points slipping
// and 1.94 N instead of the slip limit. Reference: once every point slips, the
// pull force is the interface strength 2 pi r L (c + mu p_0) (shear lag,
// tests/cases/test_pullout_shear_lag.cpp), whatever the increment: with the
// case's r = 1.001 mm, L = 30 mm, c = 10 kPa, mu = 0.45, p_0 = 8331.9 Pa,
// 2.594284 N. Measured after the 0.25 mm increments: -5.0e-8; asserted 5e-7
// (the folded root gave -25 %).
#include <gtest/gtest.h>

#include <numbers>

#include "CaseRunner.h"

namespace rhizo::testing {
namespace {

TEST(RootTruss, LargeIncrementAfterFullSlipStaysOnThePhysicalBranch) {
  const CaseResult r = run_case(std::string(RHIZO_CASES_DIR) + "/studies/pullout_schemes/embedded_root.yaml",
                                {"bodies.root.root.cells_per_segment=90", "mesh.generate.0.cells=[1, 90]",
                                 "steps.1={name: pull_out, end_time: 1.5, dt: 0.25, dt_max: 0.25}"},
                                std::string(RHIZO_CASE_OUT) + "/root_truss_branch");
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  // Columns: pull_force, head_uy, normal_force, n_contact, n_slip.
  const double P = 2.0 * std::numbers::pi * 1.001e-3 * 0.03 * (1.0e4 + 0.45 * 8331.9);
  const auto& last = r.history.back();
  EXPECT_EQ(last[4], last[3]) << "every point slips";
  EXPECT_NEAR(last[0], P, 5e-7 * P) << "the slip limit, not a folded root";
}

}  // namespace
}  // namespace rhizo::testing
