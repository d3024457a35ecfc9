// A large pull increment on a finely divided embedded truss root must stay on
// the physical branch (fem/RootElement.h, truss_admissible): the
// Green-Lagrange truss carries the same force inverted, and its compressive
// force falls past lambda = 1/sqrt(3), so a Newton iterate could converge to a
// folded root. Seen with cases/studies/pullout_schemes/embedded_root.yaml at
// 90 cells and a 0.25 mm increment after full slip: 1 of 91 points slipping
// and 1.94 N instead of the slip limit. Reference: once every point slips, the
// pull force is the interface strength 2 pi r L (c + mu p_0) (shear lag,
// tests/cases/test_pullout_shear_lag.cpp), whatever the increment.
#include <gtest/gtest.h>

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
  double at_limit = 0.0;
  for (std::size_t k = 0; k < r.times.size(); ++k)
    if (std::abs(r.times[k] - 1.0) < 1e-9) at_limit = r.history[k][0];
  ASSERT_GT(at_limit, 0.0);
  const auto& last = r.history.back();
  EXPECT_EQ(last[4], last[3]) << "every point slips";
  EXPECT_NEAR(last[0], at_limit, 1e-6 * at_limit) << "the slip limit, not a folded root";
}

}  // namespace
}  // namespace rhizo::testing
