// Contact stability on a coarse, kinked master (cases/stability_kinked; design
// §5, issue 4): a soft block is pressed onto a rigid polygonal bump and then
// dragged 0.4 m across it. A slave node starts right above the bump's apex, a
// convex vertex that turns by 15 degrees.
//
// Requirement: nts_stabilised presses and drags the block with no cut-back
// and at most 12 Newton iterations per increment (measured: 0 cut-backs, at
// most 11), while the classic nts, on the same mesh and steps, does not get
// through the press (measured: 8 cut-backs, stopped at t = 0.026 of the
// press). The reason is the classic scheme's normal at a convex vertex: the
// apex node, once it penetrates, lies where both segments contain its
// closest-point projection, and the scheme pairs it with the one of smaller
// |g_N|, so its normal, and with it the direction of its contact force, jumps
// by the vertex angle from one Newton iteration to the next; the residual is
// not continuous there and Newton cycles (Zavarise & De Lorenzis 2009, CMAME
// 198, on the special cases of the node-to-segment algorithm; Wriggers 2006
// §9.3 on the non-smooth normal of the node-to-segment element). The smooth
// normal field of nts_stabilised is continuous at the vertex
// (docs/theory/contact_schemes.md §4.1).
//
// Also measured (docs/verification.md, "Contact stability on a kinked
// master"): with the block shifted by half a slave spacing, so that no node
// sits on the apex, both schemes complete with no cut-back; that variant is
// not asserted as a difference, because there is none.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "CaseRunner.h"

namespace rhizo::testing {
namespace {

/// The scheme as it is (guard = false: no host-side ping-pong guard, so the
/// scheme's own pairing decides), or with the host's guard (the default).
CaseResult kinked(const std::string& scheme, bool guard = false) {
  return run_case(std::string(RHIZO_CASES_DIR) + "/stability_kinked/stability_kinked.yaml",
                  {"interfaces.block_on_bump.scheme.type=" + scheme,
                   std::string("interfaces.block_on_bump.scheme.ping_pong_guard=") + (guard ? "true" : "false")},
                  std::string(RHIZO_CASE_OUT) + "/stability_kinked_" + scheme + (guard ? "_guard" : ""));
}

/// Newton iterations of the worst converged increment: the residual history
/// holds one initial residual per phase (stick, slip) and one per iteration.
int max_iterations_per_increment(const CaseResult& r) {
  int worst = 0;
  for (const auto& residuals : r.residuals) worst = std::max(worst, static_cast<int>(residuals.size()) - 2);
  return worst;
}

TEST(StabilityKinked, StabilisedCompletesWithoutCutBacksWhereClassicFails) {
  const CaseResult stabilised = kinked("nts_stabilised");
  ASSERT_EQ(stabilised.report.status, RunStatus::completed) << stabilised.report.message;
  EXPECT_EQ(stabilised.report.cutbacks, 0);
  // REGRESSION bound (docs/verification.md, "Regressions"): a recorded count.
  EXPECT_LE(max_iterations_per_increment(stabilised), 12);
  ASSERT_FALSE(stabilised.times.empty());
  EXPECT_NEAR(stabilised.times.back(), 2.0, 1e-12) << "the whole slide";

  const CaseResult classic = kinked("nts");
  EXPECT_NE(classic.report.status, RunStatus::completed) << "the classic scheme got through the press this time";
  EXPECT_GE(classic.report.cutbacks, 4);  // REGRESSION bound: the recorded count
  EXPECT_TRUE(classic.times.empty() || classic.times.back() < 1.0) << "it stops in the press, at the apex vertex";
}

// The host's ping-pong guard (on by default) gets the classic scheme through
// the same scene. Measured: 24 increments, 218 Newton iterations and no
// cut-back, against 190 iterations for the stabilised scheme. Before Newton's
// 2-cycle backtrack was recognised at both iterates of a cycle
// (core/src/solver/Solver.cpp), the classic scheme needed 3 cut-backs here
// (27 increments, 297 iterations); the count is not asserted.
TEST(StabilityKinked, HostGuardRescuesTheClassicScheme) {
  const CaseResult classic = kinked("nts", /*guard=*/true);
  ASSERT_EQ(classic.report.status, RunStatus::completed) << classic.report.message;
  const CaseResult stabilised = kinked("nts_stabilised", /*guard=*/true);
  ASSERT_EQ(stabilised.report.status, RunStatus::completed) << stabilised.report.message;
  EXPECT_EQ(stabilised.report.cutbacks, 0);
}

}  // namespace
}  // namespace rhizo::testing
