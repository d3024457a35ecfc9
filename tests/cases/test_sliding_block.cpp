// Frictional-cohesive sliding block (cases/sliding_block): an elastic block
// pressed onto a rigid flat base by a uniform pressure p = 10 kPa over
// A = 1 m x 1 m, dragged sideways, pulled back a little, then dragged the
// other way. Mohr-Coulomb interface, mu = 0.3, c = 1 kPa.
// Closed form (thesis eq. 8 summed over the interface; design §7): once every
// point slips, the drag force is T_crit = mu N + c A = 0.3 * 1e4 + 1e3 = 4000 N,
// to round-off, because the tributary areas sum to A and the pressures to N.
#include <gtest/gtest.h>

#include <cmath>

#include "CaseRunner.h"

namespace rhizo::testing {
namespace {

constexpr double kN = 1.0e4;               // p A [N]
constexpr double kTcrit = 0.3 * kN + 1.0e3;  // mu N + c A [N]
enum Column { T, N, T_interface, n_contact, n_stick, n_slip, ux_top, ux_bottom };
constexpr int kPoints = 11;  // slave nodes (10 block cells on the interface)

CaseResult block(const std::string& scheme, std::vector<std::string> overrides = {}) {
  overrides.push_back("interfaces.block_on_base.scheme.type=" + scheme);
  // One output directory per test: ctest -j runs the tests of one scheme in
  // parallel processes, which must not write the same fields.h5.
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return run_case(std::string(RHIZO_CASES_DIR) + "/sliding_block/sliding_block.yaml", overrides,
                  std::string(RHIZO_CASE_OUT) + "/sliding_block_" + scheme + "_" + test.substr(0, test.find('/')));
}

std::size_t row_at(const CaseResult& r, double t) {
  for (std::size_t k = 0; k < r.times.size(); ++k)
    if (std::abs(r.times[k] - t) < 1e-9) return k;
  ADD_FAILURE() << "no increment ends at t = " << t;
  return 0;
}

class SlidingBlock : public ::testing::TestWithParam<const char*> {};

TEST_P(SlidingBlock, ThresholdStickOnUnloadingAndReversal) {
  const CaseResult r = block(GetParam());
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  // Pressed: all in contact and sticking, N = p A.
  const auto& pressed = r.history[row_at(r, 1.0)];
  EXPECT_EQ(pressed[n_contact], kPoints);
  EXPECT_EQ(pressed[n_stick], kPoints);
  EXPECT_NEAR(pressed[N], kN, 1e-9 * kN);
  // Dragged 1 mm (250 times the elastic slip (mu p + c) / eps_T = 4 um): all slip, T = T_crit.
  const auto& dragged = r.history[row_at(r, 2.0)];
  EXPECT_EQ(dragged[n_slip], kPoints);
  EXPECT_NEAR(dragged[T], kTcrit, 1e-6 * kTcrit) << "reaction on the dragged nodes";
  EXPECT_NEAR(dragged[T_interface], kTcrit, 1e-6 * kTcrit) << "interface resultant";
  // Pulled back 10 um: every point sticks again, the force drops, and the
  // interface keeps its frictional offset: the slave nodes move back by no
  // more than the pull-back (they stay ~0.9 mm from where they started; the
  // rest of the 1 mm drag is the shear of the block's bottom row).
  const auto& back = r.history[row_at(r, 3.0)];
  EXPECT_EQ(back[n_stick], kPoints);
  EXPECT_LT(back[T], dragged[T] - 0.01 * kTcrit);
  EXPECT_GT(back[T], 0.0);
  EXPECT_GT(back[ux_bottom], dragged[ux_bottom] - 1.0e-5) << "permanent offset after unloading";
  EXPECT_GT(back[ux_bottom], 0.85e-3);
  // Dragged the other way: T = -T_crit.
  const auto& reversed = r.history.back();
  EXPECT_EQ(reversed[n_slip], kPoints);
  EXPECT_NEAR(reversed[T], -kTcrit, 1e-6 * kTcrit);
}

TEST_P(SlidingBlock, JumpsFromStickToSlipInOneIncrement) {
  // The whole 1 mm drag in one increment: from stick (T = 0) straight to slip.
  const CaseResult r = block(GetParam(), {"steps.1.dt=1", "steps.1.dt_max=1"});
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  const auto& dragged = r.history[row_at(r, 2.0)];
  EXPECT_EQ(r.history[row_at(r, 1.0)][n_stick], kPoints);
  EXPECT_EQ(dragged[n_slip], kPoints);
  EXPECT_NEAR(dragged[T], kTcrit, 1e-6 * kTcrit);
  EXPECT_EQ(r.report.cutbacks, 0);
}

/// Quadratic convergence in the stick phase: the order
/// p = log(r_{k+1}/r_k) / log(r_k/r_{k-1}) over the last three residuals
/// above the round-off floor (100 times the final residual) is close to 2
/// (Dennis & Schnabel 1996, Thm 5.2.1). A 2 MPa press (20 % strain of the
/// block) is a nonlinear increment in which the interface sticks (it resists
/// the block's lateral expansion; only the two edge points slip). The slip
/// phase reaches round-off one iteration after its first quadratic step here,
/// too soon for an order estimate; its tangent is checked against finite
/// differences instead (test_contact_tangent.cpp).
double order(const std::vector<double>& res) {
  std::vector<double> seq;
  for (double x : res)
    if (x > 100.0 * res.back()) seq.push_back(x);
  if (seq.size() < 3) return 0.0;
  const std::size_t n = seq.size();
  return std::log(seq[n - 1] / seq[n - 2]) / std::log(seq[n - 2] / seq[n - 3]);
}

TEST_P(SlidingBlock, NewtonConvergesQuadraticallyInStick) {
  const CaseResult r = block(GetParam(), {"solver.newton.stick_iterations=0", "solver.newton.relative_tolerance=1e-15",
                                          "solver.newton.absolute_tolerance=1e-9",
                                          "boundary_conditions.2.traction.y=-2.0e6 * min(t, 1)"});
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  const std::size_t press = row_at(r, 0.5);
  ASSERT_GE(r.history[press][n_stick], kPoints - 2);
  EXPECT_GT(order(r.residuals[press]), 1.8);
}

INSTANTIATE_TEST_SUITE_P(Schemes, SlidingBlock, ::testing::Values("nts", "nts_stabilised"));

}  // namespace
}  // namespace rhizo::testing
