// Loads that ramp over their step (issue 15 item 6; Abaqus's default for
// static steps, Abaqus Analysis User's Guide §34.1.2 "Amplitude curves": a
// load or boundary value given without an amplitude changes linearly over
// the step from its value at the end of the previous step).
// tests/cases/inputs/load_ramp.yaml, a linear-elastic block (small strain,
// so every response is linear in the load and the references are exact):
//  - a constant traction p on the top, first active in step 'load' (0 .. 1):
//    the base reaction is p A t at every increment (ramp), or p A from the
//    first increment with `amplitude: instant`;
//  - a constant displacement d of the top, first active in step 'hold'
//    (1 .. 2): u(t) = u(1) + (t - 1) (d - u(1)), from the top's displacement
//    at the end of 'load';
//  - an expression in t keeps its meaning (it is never ramped).
#include <gtest/gtest.h>

#include <cmath>

#include "CaseRunner.h"

namespace rhizo::testing {
namespace {

enum Column { base_fy, top_uy };
constexpr double kTraction = -1.0e4, kArea = 1.0, kTarget = -0.02;

CaseResult ramp_case(const std::string& tag, const std::vector<std::string>& overrides = {}) {
  return run_case(RHIZO_CASE_INPUTS "/load_ramp.yaml", overrides, std::string(RHIZO_CASE_OUT) + "/load_ramp_" + tag);
}

TEST(LoadRamp, ConstantValuesRampOverTheirFirstStep) {
  const CaseResult r = ramp_case("default");
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  ASSERT_EQ(r.times.size(), 8u);
  double u_end_of_load = 0.0;
  for (std::size_t k = 0; k < r.times.size(); ++k) {
    const double t = r.times[k];
    if (t <= 1.0 + 1e-12) {
      // The reaction balances the applied share of the traction: -(p A t).
      EXPECT_NEAR(r.history[k][base_fy], -kTraction * kArea * t, 1e-9 * std::abs(kTraction)) << "t = " << t;
      u_end_of_load = r.history[k][top_uy];
    } else {
      EXPECT_NEAR(r.history[k][top_uy], u_end_of_load + (t - 1.0) * (kTarget - u_end_of_load), 1e-12) << "t = " << t;
    }
  }
  EXPECT_LT(u_end_of_load, 0.0);
  EXPECT_NEAR(r.history.back()[top_uy], kTarget, 1e-12);
}

TEST(LoadRamp, InstantAmplitudeAppliesTheValueAtOnce) {
  const CaseResult r = ramp_case("instant", {"boundary_conditions.2.amplitude=instant",
                                             "boundary_conditions.3.amplitude=instant"});
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  for (std::size_t k = 0; k < r.times.size(); ++k) {
    if (r.times[k] <= 1.0 + 1e-12)
      EXPECT_NEAR(r.history[k][base_fy], -kTraction * kArea, 1e-9 * std::abs(kTraction)) << "t = " << r.times[k];
    else
      EXPECT_NEAR(r.history[k][top_uy], kTarget, 1e-12) << "t = " << r.times[k];
  }
}

TEST(LoadRamp, AnExpressionInTimeIsNotRamped) {
  // -1e4 (0.5 + 0.5 t): with a ramp on top it would start at 0; as written it is 0.5 p at t = 0.
  const CaseResult r = ramp_case("time", {"boundary_conditions.2.traction.y=-1.0e4 * (0.5 + 0.5 * t)"});
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  for (std::size_t k = 0; k < r.times.size() && r.times[k] <= 1.0 + 1e-12; ++k)
    EXPECT_NEAR(r.history[k][base_fy], -kTraction * (0.5 + 0.5 * r.times[k]), 1e-9 * std::abs(kTraction));
}

// A run that cannot go on with a load applied in full says so: cut-backs
// cannot reduce an instant, t-independent load (issue 15 item 6).
TEST(LoadRamp, AFailureUnderAnInstantLoadSaysThatDtCannotReduceIt) {
  const CaseResult r = ramp_case("instant_failure",
                                 {"bodies.block.material={model: neo_hookean, young_modulus: 1.0e6, poisson_ratio: 0.3}",
                                  "boundary_conditions.2.traction.y=-6.0e5", "boundary_conditions.2.amplitude=instant",
                                  "solver.newton.max_iterations=3", "steps.0.dt_min=0.25"});
  ASSERT_EQ(r.report.status, RunStatus::not_converged) << r.report.message;
  EXPECT_NE(r.report.message.find("the condition on 'top' has amplitude: instant"), std::string::npos)
      << r.report.message;
}

// The same finite-strain load (neo-Hookean, 0.6 E on the top) ramped, as by
// default: the run completes (it cannot with amplitude: instant, above). The
// base reaction at the end of the step is the traction times the reference
// area, a dead load (exact to the solver's tolerance).
TEST(LoadRamp, TheRampedFiniteStrainLoadCompletes) {
  const CaseResult r = ramp_case("finite_strain",
                                 {"bodies.block.material={model: neo_hookean, young_modulus: 1.0e6, poisson_ratio: 0.3}",
                                  "boundary_conditions.2.traction.y=-6.0e5", "boundary_conditions.3.displacement.y=-0.3"});
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  for (std::size_t k = 0; k < r.times.size(); ++k) {
    if (std::abs(r.times[k] - 1.0) < 1e-12) {
      EXPECT_NEAR(r.history[k][base_fy], 6.0e5 * kArea, 1e-6 * 6.0e5);
    }
  }
}

}  // namespace
}  // namespace rhizo::testing
