// Test-only interface law whose normal response is not the penalty's linear
// one, for the scheme-law contract (rhizo/sdk/InterfaceLaw.h; issue 15 item
// 4): p_N = eps_N g_N^2 / g_ref for g_N < 0 (g_ref = 1 um), friction
// |t_T| <= mu p_N with an elastic spring eps_T (2-D: one tangential
// component). Given a gap -p/eps_N, as line_element used to fake, it would
// report p^2 / (eps_N g_ref), not p; given a prescribed pressure, it must
// take it as is. tests/plugin_fixture/check_prescribed_pressure.py pulls an
// embedded root through it.
#include <cmath>
#include <memory>

#include "rhizo/sdk/Plugin.h"

namespace {

constexpr double kGapRef = 1.0e-6;  // [m]

class QuadraticNormalFriction final : public rhizo::InterfaceLaw {
public:
  explicit QuadraticNormalFriction(const rhizo::Parameters& p) : mu_(p.real("friction_coefficient")) {}

  std::vector<rhizo::StateVariable> state_variables() const override {
    return {{"tangential_traction", 1, "t_T [Pa]"}};
  }

  rhizo::Status update(const rhizo::InterfacePointInput& in, rhizo::ConstStateView old_state,
                       rhizo::StateView new_state, rhizo::InterfaceResponse& out) const override {
    out = rhizo::InterfaceResponse{};
    const double g = in.normal_gap;
    const bool closed = in.pressure_prescribed || g <= 0.0;
    if (!closed) {
      new_state[0] = 0.0;
      return rhizo::Status::ok;
    }
    const double p = in.pressure_prescribed ? in.prescribed_pressure : in.normal_penalty * g * g / kGapRef;
    out.normal_pressure = p;
    out.dpN_dgN = in.pressure_prescribed ? 0.0 : 2.0 * in.normal_penalty * g / kGapRef;
    const double trial = old_state[0] + in.tangential_penalty * in.slip_increment[0];
    const double limit = mu_ * p;
    if (in.force_stick || std::abs(trial) <= limit) {
      out.tangential_traction[0] = trial;
      out.dtT_dgT(0, 0) = in.tangential_penalty;
      out.status = rhizo::ContactStatus::stick;
    } else {
      const double s = trial > 0.0 ? 1.0 : -1.0;
      out.tangential_traction[0] = s * limit;
      out.dtT_dgN[0] = s * mu_ * out.dpN_dgN;
      out.status = rhizo::ContactStatus::slip;
    }
    new_state[0] = out.tangential_traction[0];
    return rhizo::Status::ok;
  }

private:
  double mu_;
};

void register_quadratic(rhizo::Registrar& r) {
  r.add_interface_law("fixture_quadratic_normal",
                      rhizo::ParameterSchema("test law: p_N = eps_N g_N^2 / 1 um, friction mu p_N")
                          .required("friction_coefficient", "mu", rhizo::Range::at_least(0.0), "-"),
                      [](const rhizo::Parameters& p) { return std::make_unique<QuadraticNormalFriction>(p); });
}

}  // namespace

RHIZO_PLUGIN(register_quadratic)
