// External fields (`fields:`, design §3; issue 5) reaching the plugins'
// external variables, on the sliding block (cases/sliding_block) with the
// Mohr-Coulomb-Vilar law, c(s) = c' + s / (a + b s) (Vilar 2006, Can.
// Geotech. J. 43(10); design §5).
//
// Requirements:
//  - a law reads its field at each contact point's slave node, at the node's
//    reference position: with s = 2e4 x (an expression), every point slips at
//    its own limit mu p_N + c(s(x_i)), so T = mu N + sum_i c(s(x_i)) A_i, with
//    the slave nodes x_i = 0.5 + 0.1 i (i = 0..10) and tributary areas
//    A_i = 0.1 m2 (0.05 at the two ends), to 1e-6;
//  - an `hdf5` field (one value per mesh node, here 1e4 Pa everywhere,
//    tests/data/fields/make_suction.c) gives the threshold of a constant 1e4;
//  - a material that names an external variable gets it at every integration
//    point, at the point's reference position and the end-of-step time: a
//    test material records in.external[0] in its state, and at the end
//    (t = 4) it equals s(X_q, 4) for s = 1e3 (x + 2 y) + 10 t.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "CaseRunner.h"
#include "rhizo/fem/Shape.h"

namespace rhizo::testing {
namespace {

constexpr double kN = 1.0e4;
constexpr double kMu = 0.3, kCSat = 1.0e3, kCDry = 5.0e3, kPhi = 30.0;
enum Column { T, N, T_interface, n_contact, n_stick, n_slip, ux_top, ux_bottom };

double cohesion(double s) {
  const double a = 1.0 / std::tan(kPhi * std::numbers::pi / 180.0), b = 1.0 / (kCDry - kCSat);
  return kCSat + s / (a + b * s);
}

const std::string kLaw =
    "interfaces.block_on_base.law={model: mohr_coulomb_vilar, friction_coefficient: 0.3, cohesion_saturated: 1000, "
    "cohesion_dry: 5000, friction_angle_effective: 30}";

std::string case_file() { return std::string(RHIZO_CASES_DIR) + "/sliding_block/sliding_block.yaml"; }

std::size_t row_at(const CaseResult& r, double t) {
  for (std::size_t k = 0; k < r.times.size(); ++k)
    if (std::abs(r.times[k] - t) < 1e-9) return k;
  ADD_FAILURE() << "no increment ends at t = " << t;
  return 0;
}

/// A neo-Hookean material that also reads "suction" and records the value it
/// was given in its one state variable.
class RecordsSuction final : public ConstitutiveModel {
public:
  explicit RecordsSuction(std::shared_ptr<const ConstitutiveModel> inner) : inner_(std::move(inner)) {}
  std::vector<StateVariable> state_variables() const override { return {{"seen_suction", 1, "the suction given"}}; }
  std::vector<std::string> external_variables() const override { return {"suction"}; }
  void initialise(const Mat3&, StateView) const override {}
  Status update(const MaterialInput& in, ConstStateView, StateView new_state, MaterialOutput& out) const override {
    new_state[0] = in.external.size() == 1 ? in.external[0] : std::nan("");
    return inner_->update(in, {}, {}, out);
  }

private:
  std::shared_ptr<const ConstitutiveModel> inner_;
};

TEST(Fields, LawReadsAnExpressionAtEachSlaveNode) {
  const CaseResult r = run_case(case_file(), {kLaw, "fields={suction: {type: expression, value: \"2.0e4 * x\"}}"},
                                std::string(RHIZO_CASE_OUT) + "/fields_expression");
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  double expected = kMu * kN;
  for (int i = 0; i <= 10; ++i) {
    const double x = 0.5 + 0.1 * i, A = (i == 0 || i == 10) ? 0.05 : 0.1;
    expected += cohesion(2.0e4 * x) * A;
  }
  const auto& dragged = r.history[row_at(r, 2.0)];
  EXPECT_EQ(dragged[n_slip], 11);
  EXPECT_NEAR(dragged[T], expected, 1e-6 * expected);
}

TEST(Fields, Hdf5NodalValuesReachTheLaw) {
  const std::string file = std::string(RHIZO_CASE_INPUTS) + "/../../data/fields/suction_sliding_block.h5";
  const CaseResult r =
      run_case(case_file(), {kLaw, "fields={suction: {type: hdf5, file: " + file + ", dataset: suction}}"},
               std::string(RHIZO_CASE_OUT) + "/fields_hdf5");
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  const double expected = kMu * kN + cohesion(1.0e4);
  EXPECT_NEAR(r.history[row_at(r, 2.0)][T], expected, 1e-6 * expected);
}

TEST(Fields, MaterialReadsTheFieldAtItsIntegrationPoints) {
  const auto s = [](const Vec3& X, double t) { return 1.0e3 * (X[0] + 2.0 * X[1]) + 10.0 * t; };
  int block_body = -1;
  Mesh mesh;
  const CaseResult r = run_case(
      case_file(), {kLaw, "fields={suction: {type: expression, value: \"1.0e3 * (x + 2 * y) + 10 * t\"}}"},
      std::string(RHIZO_CASE_OUT) + "/fields_material", [&](Model& model) {
        for (std::size_t b = 0; b < model.bodies.size(); ++b)
          if (model.bodies[b].name == "block") {
            block_body = static_cast<int>(b);
            model.bodies[b].material = std::make_shared<RecordsSuction>(model.bodies[b].material);
          }
        mesh = model.mesh;
      });
  ASSERT_EQ(r.report.status, RunStatus::completed) << r.report.message;
  ASSERT_GE(block_body, 0);
  const double t_end = r.times.back();
  int checked = 0;
  for (const BlockStore& st : r.stores) {
    if (st.body != block_body) continue;
    const ElementBlock& blk = mesh.blocks[static_cast<std::size_t>(st.block)];
    const QuadratureRule& rule = quadrature(blk.type);
    const int nen = cell_n_nodes(blk.type);
    for (std::size_t k = 0; k < st.elements.size(); ++k) {
      const int* conn = blk.element(st.elements[k]);
      for (int q = 0; q < st.n_qp; ++q) {
        const ShapeValues sv = shape(blk.type, rule.xi[q]);
        Vec3 X = Vec3::Zero();
        for (int a = 0; a < nen; ++a) X += sv.N[a] * mesh.nodes[static_cast<std::size_t>(conn[a])];
        const double seen = st.state_old[(k * static_cast<std::size_t>(st.n_qp) + static_cast<std::size_t>(q)) *
                                         static_cast<std::size_t>(st.state_size)];
        EXPECT_NEAR(seen, s(X, t_end), 1e-9 * s(X, t_end)) << "element " << st.elements[k] << " point " << q;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 10 * 3 * 4) << "every integration point of the block's 30 quad4 elements";
}

}  // namespace
}  // namespace rhizo::testing
