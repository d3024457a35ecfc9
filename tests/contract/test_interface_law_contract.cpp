// Contract tests for every registered interface law (design §7, style.md
// "Tests"). The plugins are loaded from the build tree with PluginManager, and
// each check runs once per registered interface-law name, so a new law is
// covered without anyone writing a test for it:
//
//   SchemaIsDocumented     a description; every parameter has a doc string and
//                          units, a default lies in its range; every state and
//                          external variable is named and described.
//   TangentMatchesFiniteDifferences
//                          d(p_N, t_T)/d(g_N, dg_T) against central
//                          differences, relative error < 1e-6 row by row, at
//                          every step of a load path (contact, sliding, turning,
//                          unloading, opening, re-contact, zero increment, the
//                          host's force_stick phase) in 2-D (n_tangential = 1)
//                          and 3-D (n_tangential = 2). The new state of a step
//                          is the old state of the next, so open, stick and
//                          slip states with a history are all checked; for the
//                          laws in the table below the statuses along the path
//                          are asserted, so each regime is known to be covered.
//   ZeroIncrementLeavesStateUnchanged
//                          dg_T = 0 at the same g_N from each converged state of
//                          the path returns that state and its tractions.
//   OpenGapCarriesNoTraction
//                          g_N > 0 gives p_N = 0, t_T = 0, zero derivatives and
//                          status open, from a virgin and from a sliding state,
//                          whatever the slip increment, also under force_stick.
//   ExtremeInputsGiveFiniteOutputs
//                          huge, tiny, zero and non-finite gaps, slips, penalties,
//                          old states and external variables: the outputs are
//                          always finite, p_N >= 0 and the new state finite when
//                          the status is ok, and a non-finite input is never ok.
//
// Parameters come from the table in setup_for() for the laws we know,
// otherwise from the schema (defaults; representative in-range values for
// required parameters).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "contract/ContractHelpers.h"
#include "rhizo/plugin/PluginManager.h"

namespace {

using rhizo::ConstStateView;
using rhizo::ContactStatus;
using rhizo::InterfaceLaw;
using rhizo::InterfacePointInput;
using rhizo::InterfaceResponse;
using rhizo::Parameters;
using rhizo::Status;
using rhizo::StateView;
using rhizo::Vec2;
namespace contract = rhizo::contract;

// --- test setup per law ------------------------------------------------------

struct LawSetup {
  /// Realistic values; names the schema does not declare are ignored.
  std::map<std::string, Parameters::Value> parameters;
  /// Expected status at each step of load_path() (empty: not asserted).
  std::vector<ContactStatus> path_statuses;
};

constexpr ContactStatus kOpen = ContactStatus::open;
constexpr ContactStatus kStick = ContactStatus::stick;
constexpr ContactStatus kSlip = ContactStatus::slip;

const LawSetup& setup_for(const std::string& name) {
  // The statuses follow from the closed forms with p_N = eps_N |g_N| and the
  // slip limit mu p_N + c: 4700 Pa at g_N = -1e-6 m, 6950 Pa at -1.5e-6 m for
  // mohr_coulomb; plus c(s) - c' = 2254 Pa at s = 20 kPa for mohr_coulomb_vilar.
  static const std::vector<ContactStatus> frictional = {kStick, kSlip, kSlip, kStick, kOpen,
                                                        kStick, kStick, kStick};
  static const std::map<std::string, LawSetup> known = {
      // A barley root in a sandy loam (design §3 example).
      {"mohr_coulomb", {{{"friction_coefficient", 0.45}, {"cohesion", 200.0}}, frictional}},
      {"mohr_coulomb_vilar",
       {{{"friction_coefficient", 0.45},
         {"cohesion_saturated", 200.0},
         {"cohesion_dry", 3000.0},
         {"friction_angle_effective", 30.0}},
        frictional}},
  };
  static const LawSetup fallback{};
  auto it = known.find(name);
  return it == known.end() ? fallback : it->second;
}

/// Values of external variables fed to every update.
double external_value(const std::string& name) {
  if (name == "suction") return 2.0e4;       // [Pa], a moist soil
  if (name == "temperature") return 293.15;  // [K]
  return 0.0;
}

constexpr double kNormalPenalty = 1.0e10;      // eps_N [Pa/m], design §3 example
constexpr double kTangentialPenalty = 1.0e9;   // eps_T [Pa/m]
constexpr double kFdStep = 1.0e-12;            // [m]; gaps and slips are O(1e-6 m): relative 1e-6
constexpr double kFdTolerance = 1.0e-6;        // contract: relative error of the analytic tangent
constexpr double kRepeatTolerance = 1.0e-10;   // same input, same answer

// --- the plugins of the build tree ------------------------------------------

struct LoadedPlugins {
  rhizo::PluginManager manager;
  std::vector<std::string> warnings;
  std::string error;
};

LoadedPlugins& plugins() {
  static LoadedPlugins loaded = [] {
    LoadedPlugins p;
    try {
      p.warnings = p.manager.load_directories({RHIZO_BUILD_PLUGIN_DIR});
    } catch (const std::exception& e) {
      p.error = e.what();
    }
    return p;
  }();
  return loaded;
}

std::vector<std::string> law_names() { return plugins().manager.names(rhizo::PluginKind::interface_law); }

const char* status_name(ContactStatus s) {
  switch (s) {
    case ContactStatus::open: return "open";
    case ContactStatus::stick: return "stick";
    case ContactStatus::slip: return "slip";
  }
  return "?";
}

/// One step of a load path: the kinematics the scheme hands the law.
struct Load {
  double gap = 0.0;
  Vec2 slip = Vec2::Zero();
  bool force_stick = false;
};

/// The load path in 2-D (n = 1) or 3-D (n = 2); the slip turns by 90 degrees
/// between the first two steps in 3-D, so the old traction and the increment
/// are not parallel.
std::vector<Load> load_path(int n) {
  const Vec2 d1 = n == 1 ? Vec2(1.0, 0.0) : Vec2(0.6, 0.8);
  const Vec2 d2 = n == 1 ? Vec2(-1.0, 0.0) : Vec2(-0.8, 0.6);
  return {
      {-1.0e-6, 1.0e-6 * d1, false},   // contact, small slip increment: stick
      {-1.0e-6, 1.0e-5 * d2, false},   // large increment, turned: slip
      {-1.5e-6, 2.0e-5 * d1, false},   // more pressure, turned again: slip
      {-1.5e-6, -2.0e-6 * d1, false},  // step back: unloading in stick
      {1.0e-6, 1.0e-6 * d2, false},    // the gap opens
      {-1.0e-6, 5.0e-7 * d2, false},   // re-contact: stick from zero traction
      {-1.0e-6, Vec2::Zero(), false},  // zero increment
      {-1.0e-6, 1.0e-4 * d1, true},    // far beyond the limit, host's stick phase
  };
}

/// d(p_N, t_T) / d(g_N, dg_T), (1 + n) x (1 + n).
using Jacobian = Eigen::MatrixXd;

Jacobian analytic_jacobian(const InterfaceResponse& r, int n) {
  Jacobian J = Jacobian::Zero(1 + n, 1 + n);
  J(0, 0) = r.dpN_dgN;
  for (int i = 0; i < n; ++i) {
    J(1 + i, 0) = r.dtT_dgN[i];
    for (int j = 0; j < n; ++j) J(1 + i, 1 + j) = r.dtT_dgT(i, j);
  }
  return J;
}

/// max over rows of max_j |A_ij - B_ij| / max(max_j |A_ij|, max_j |B_ij|, floor):
/// p_N's row (O(eps_N)) would otherwise hide errors in t_T's rows.
double row_relative_error(const Jacobian& A, const Jacobian& B, double floor) {
  double worst = 0.0;
  for (int i = 0; i < A.rows(); ++i) {
    const double scale = std::max({A.row(i).cwiseAbs().maxCoeff(), B.row(i).cwiseAbs().maxCoeff(), floor});
    worst = std::max(worst, (A.row(i) - B.row(i)).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

std::string describe(const Jacobian& J) {
  std::ostringstream os;
  os << J;
  return os.str();
}

bool all_finite(const InterfaceResponse& r) {
  return std::isfinite(r.normal_pressure) && r.tangential_traction.allFinite() && std::isfinite(r.dpN_dgN) &&
         r.dtT_dgN.allFinite() && r.dtT_dgT.allFinite();
}

// --- one law at a time -------------------------------------------------------

struct Step {
  InterfacePointInput in;
  std::vector<double> old_state, new_state;
  InterfaceResponse out;
};

class InterfaceLawContract : public ::testing::TestWithParam<std::string> {
protected:
  void SetUp() override {
    const std::string& name = GetParam();
    entry_ = plugins().manager.find(rhizo::PluginKind::interface_law, name);
    ASSERT_NE(entry_, nullptr) << "interface law '" << name << "' vanished from the registry";
    const Parameters p = contract::make_parameters(entry_->schema, setup_for(name).parameters);
    std::ostringstream used;
    for (const auto& [key, value] : p.values()) {
      used << ' ' << key << '=';
      std::visit([&](const auto& v) { used << v; }, value);
    }
    RecordProperty("parameters", used.str());
    ASSERT_NO_THROW(law_ = plugins().manager.make_interface_law(name, p)) << "parameters:" << used.str();
    ASSERT_NE(law_, nullptr);
    for (const std::string& var : law_->external_variables()) external_.push_back(external_value(var));
  }

  std::vector<double> start_state() const { return contract::initial_state(law_->state_variables()); }

  InterfacePointInput input(const Load& load, int n) const {
    InterfacePointInput in;
    in.normal_gap = load.gap;
    in.slip_increment = load.slip;
    if (n == 1) in.slip_increment[1] = 0.0;
    in.n_tangential = n;
    in.normal_penalty = kNormalPenalty;
    in.tangential_penalty = kTangentialPenalty;
    in.area = 1.0e-6;  // [m2], a node on a root of 1 mm diameter
    in.force_stick = load.force_stick;
    in.time = 1.0;
    in.dt = 0.1;
    in.external = external_;
    return in;
  }

  /// Walks load_path(n) from the initial state. Fails the test on a non-ok status.
  std::vector<Step> walk(int n) const {
    std::vector<Step> steps;
    std::vector<double> state = start_state();
    int k = 0;
    for (const Load& load : load_path(n)) {
      ++k;
      Step s;
      s.in = input(load, n);
      s.old_state = state;
      s.new_state.assign(state.size(), 0.0);
      const Status st = law_->update(s.in, ConstStateView(s.old_state), StateView(s.new_state), s.out);
      EXPECT_EQ(st, Status::ok) << "step " << k << " returned " << rhizo::to_string(st);
      if (st != Status::ok) break;
      steps.push_back(s);
      state = s.new_state;
    }
    return steps;
  }

  /// Central differences of (p_N, t_T) in (g_N, dg_T) at s.in, the old state fixed.
  Jacobian fd_jacobian(const Step& s, std::string& problem) const {
    const int n = s.in.n_tangential;
    Jacobian J = Jacobian::Zero(1 + n, 1 + n);
    std::vector<double> scratch(s.new_state.size());
    for (int j = 0; j <= n; ++j) {
      Eigen::VectorXd side[2];
      for (int k = 0; k < 2; ++k) {
        InterfacePointInput in = s.in;
        const double h = k == 0 ? kFdStep : -kFdStep;
        if (j == 0)
          in.normal_gap += h;
        else
          in.slip_increment[j - 1] += h;
        InterfaceResponse r;
        const Status st = law_->update(in, ConstStateView(s.old_state), StateView(scratch), r);
        if (st != Status::ok) problem += "perturbed update returned " + std::string(rhizo::to_string(st)) + "; ";
        if (r.status != s.out.status)
          problem += std::string("perturbation crosses a regime boundary (") + status_name(s.out.status) + " -> " +
                     status_name(r.status) + "); ";
        side[k] = Eigen::VectorXd(1 + n);
        side[k][0] = r.normal_pressure;
        for (int i = 0; i < n; ++i) side[k][1 + i] = r.tangential_traction[i];
      }
      J.col(j) = (side[0] - side[1]) / (2.0 * kFdStep);
    }
    return J;
  }

  const rhizo::PluginEntry* entry_ = nullptr;
  std::shared_ptr<const InterfaceLaw> law_;
  std::vector<double> external_;
};

TEST_P(InterfaceLawContract, SchemaIsDocumented) {
  const rhizo::ParameterSchema& schema = entry_->schema;
  EXPECT_FALSE(schema.description().empty()) << "the schema needs a one-line description";
  for (const rhizo::ParameterSpec& spec : schema.specs()) {
    SCOPED_TRACE("parameter '" + spec.name + "'");
    EXPECT_FALSE(spec.doc.empty()) << "no documentation";
    EXPECT_FALSE(spec.units.empty()) << "no units (use \"-\" for dimensionless)";
    if (!spec.required && (spec.type == rhizo::ParameterType::real || spec.type == rhizo::ParameterType::integer)) {
      EXPECT_TRUE(spec.range.contains(std::get<double>(spec.default_value)))
          << "default " << std::get<double>(spec.default_value) << " outside " << spec.range.to_string();
    }
    if (spec.type == rhizo::ParameterType::choice) {
      const auto& def = std::get<std::string>(spec.default_value);
      EXPECT_NE(std::find(spec.choices.begin(), spec.choices.end(), def), spec.choices.end())
          << "default '" << def << "' is not one of the choices";
    }
  }
  for (const rhizo::StateVariable& var : law_->state_variables()) {
    SCOPED_TRACE("state variable '" + var.name + "'");
    EXPECT_FALSE(var.name.empty());
    EXPECT_GT(var.size, 0);
    EXPECT_FALSE(var.description.empty()) << "no description";
    EXPECT_TRUE(var.initial.empty() || static_cast<int>(var.initial.size()) == var.size);
  }
  for (const std::string& var : law_->external_variables()) EXPECT_FALSE(var.empty()) << "unnamed external variable";
}

TEST_P(InterfaceLawContract, TangentMatchesFiniteDifferences) {
  double worst = 0.0;
  std::map<std::string, double> worst_by_status;  // "open", "stick", "slip" in 2-D and 3-D
  const double floor = 1.0e-6 * std::max(kNormalPenalty, kTangentialPenalty);
  const std::vector<ContactStatus>& expected = setup_for(GetParam()).path_statuses;
  for (int n : {1, 2}) {
    SCOPED_TRACE(n == 1 ? "2-D (n_tangential = 1)" : "3-D (n_tangential = 2)");
    const std::vector<Step> steps = walk(n);
    ASSERT_EQ(steps.size(), load_path(n).size());
    std::string visited;
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const Step& s = steps[k];
      SCOPED_TRACE("step " + std::to_string(k + 1) + " (" + status_name(s.out.status) + ")");
      visited += std::string(k ? " " : "") + status_name(s.out.status);
      if (!expected.empty()) {
        EXPECT_EQ(std::string(status_name(s.out.status)), std::string(status_name(expected[k])));
      }
      std::string problem;
      const Jacobian fd = fd_jacobian(s, problem);
      EXPECT_TRUE(problem.empty()) << problem;
      const Jacobian analytic = analytic_jacobian(s.out, n);
      const double err = row_relative_error(analytic, fd, floor);
      worst = std::max(worst, err);
      double& w = worst_by_status[std::string(status_name(s.out.status)) + (n == 1 ? " 2-D" : " 3-D")];
      w = std::max(w, err);
      EXPECT_LT(err, kFdTolerance) << "analytic d(p_N, t_T)/d(g_N, dg_T) =\n"
                                   << describe(analytic) << "\nfinite differences =\n"
                                   << describe(fd);
      // Components beyond n_tangential are zero (InterfaceLaw.h).
      for (int i = n; i < 2; ++i) {
        EXPECT_EQ(s.out.tangential_traction[i], 0.0);
        EXPECT_EQ(s.out.dtT_dgN[i], 0.0);
        EXPECT_EQ(s.out.dtT_dgT(i, 0), 0.0);
        EXPECT_EQ(s.out.dtT_dgT(0, i), 0.0);
        EXPECT_EQ(s.out.dtT_dgT(i, i), 0.0);
      }
    }
    std::cout << "[ contract ] " << GetParam() << (n == 1 ? " 2-D" : " 3-D") << " path: " << visited << '\n';
  }
  RecordProperty("max_fd_tangent_error", std::to_string(worst));
  std::cout << "[ contract ] " << GetParam() << ": max relative FD tangent error " << worst << " (";
  for (const auto& [regime, err] : worst_by_status)
    std::cout << regime << ' ' << err << (regime == worst_by_status.rbegin()->first ? ")\n" : ", ");
}

TEST_P(InterfaceLawContract, ZeroIncrementLeavesStateUnchanged) {
  for (int n : {1, 2}) {
    SCOPED_TRACE(n == 1 ? "2-D" : "3-D");
    const std::vector<Step> steps = walk(n);
    ASSERT_EQ(steps.size(), load_path(n).size());
    for (std::size_t k = 0; k < steps.size(); ++k) {
      SCOPED_TRACE("from the state after step " + std::to_string(k + 1));
      const Step& last = steps[k];
      InterfacePointInput in = last.in;
      in.slip_increment = Vec2::Zero();
      std::vector<double> next(last.new_state.size(), -1.0);
      InterfaceResponse out;
      const Status st = law_->update(in, ConstStateView(last.new_state), StateView(next), out);
      ASSERT_EQ(st, Status::ok);
      for (std::size_t i = 0; i < next.size(); ++i)
        EXPECT_NEAR(next[i], last.new_state[i], kRepeatTolerance * std::max(1.0, std::abs(last.new_state[i])))
            << "state entry " << i;
      const double scale = std::max({1.0, last.out.normal_pressure, last.out.tangential_traction.norm()});
      EXPECT_NEAR(out.normal_pressure, last.out.normal_pressure, kRepeatTolerance * scale);
      EXPECT_LE((out.tangential_traction - last.out.tangential_traction).norm(), kRepeatTolerance * scale)
          << "t_T " << last.out.tangential_traction.transpose() << " -> " << out.tangential_traction.transpose();
    }
  }
}

TEST_P(InterfaceLawContract, OpenGapCarriesNoTraction) {
  // A sliding state to open from (step 3 of the path), and a virgin one.
  const std::vector<Step> steps = walk(2);
  ASSERT_GE(steps.size(), 3u);
  const std::vector<std::vector<double>> olds = {start_state(), steps[2].new_state};
  for (std::size_t o = 0; o < olds.size(); ++o)
    for (int n : {1, 2})
      for (double gap : {1.0e-300, 1.0e-9, 1.0e-6, 1.0e-2, 1.0e3})
        for (double slip : {0.0, 1.0e-6, 1.0e-2})
          for (bool force_stick : {false, true}) {
            SCOPED_TRACE("old state " + std::to_string(o) + ", n = " + std::to_string(n) +
                         ", g_N = " + std::to_string(gap) + ", |dg_T| = " + std::to_string(slip) +
                         (force_stick ? ", force_stick" : ""));
            const InterfacePointInput in = input({gap, Vec2(0.6, -0.8) * slip, force_stick}, n);
            std::vector<double> next(olds[o].size(), 0.0);
            InterfaceResponse out;
            ASSERT_EQ(law_->update(in, ConstStateView(olds[o]), StateView(next), out), Status::ok);
            EXPECT_EQ(out.status, ContactStatus::open);
            EXPECT_EQ(out.normal_pressure, 0.0);
            EXPECT_EQ(out.tangential_traction.norm(), 0.0);
            EXPECT_EQ(out.dpN_dgN, 0.0);
            EXPECT_EQ(out.dtT_dgN.norm(), 0.0);
            EXPECT_EQ(out.dtT_dgT.norm(), 0.0);
          }
}

// The scheme-law contract (rhizo/sdk/InterfaceLaw.h): when an embedded scheme
// prescribes the contact pressure, the law reports that pressure, closed,
// with no dependence on the gap (the gap passed is 0, and a nonsense one must
// not matter). For a law whose normal response is the penalty's (every
// built-in one: the gap -p/eps_N gives it p), the tangential response must
// also be the one at that gap; a law with another normal response is held
// to the first part only.
TEST_P(InterfaceLawContract, PrescribedPressureIsTheLawsPressure) {
  for (int n : {1, 2})
    for (double p : {0.0, 1.0e2, 1.0e4, 3.0e5})
      for (double slip : {0.0, 1.0e-7, 1.0e-3})
        for (double gap : {0.0, 1.0e-3, -1.0e-3}) {
          SCOPED_TRACE("n = " + std::to_string(n) + ", p = " + std::to_string(p) + ", |dg_T| = " +
                       std::to_string(slip) + ", g_N = " + std::to_string(gap));
          InterfacePointInput in = input({gap, Vec2(0.6, -0.8) * slip, false}, n);
          in.pressure_prescribed = true;
          in.prescribed_pressure = p;
          std::vector<double> old_state = start_state(), next(old_state.size(), 0.0);
          InterfaceResponse out;
          ASSERT_EQ(law_->update(in, ConstStateView(old_state), StateView(next), out), Status::ok);
          EXPECT_NE(out.status, ContactStatus::open);
          EXPECT_EQ(out.normal_pressure, p);
          EXPECT_EQ(out.dpN_dgN, 0.0);
          EXPECT_EQ(out.dtT_dgN.norm(), 0.0);
          // The same point driven by a penalty gap that carries p.
          InterfacePointInput by_gap = input({-p / kNormalPenalty, in.slip_increment, false}, n);
          std::vector<double> next_gap(old_state.size(), 0.0);
          InterfaceResponse ref;
          ASSERT_EQ(law_->update(by_gap, ConstStateView(old_state), StateView(next_gap), ref), Status::ok);
          if (!(std::abs(ref.normal_pressure - p) <= 1.0e-12 * std::max(1.0, p))) continue;
          const double scale = std::max(1.0, ref.tangential_traction.norm());
          EXPECT_LE((out.tangential_traction - ref.tangential_traction).norm(), 1.0e-12 * scale);
          EXPECT_LE((out.dtT_dgT - ref.dtT_dgT).norm(), 1.0e-12 * std::max(1.0, ref.dtT_dgT.norm()));
        }
}

TEST_P(InterfaceLawContract, ExtremeInputsGiveFiniteOutputs) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double big = 1.0e300, tiny = 1.0e-300;
  const std::vector<Step> steps = walk(2);
  ASSERT_GE(steps.size(), 3u);
  std::vector<double> huge_state = start_state();
  for (double& v : huge_state) v = big;
  const std::vector<std::vector<double>> olds = {start_state(), steps[2].new_state, huge_state};
  const std::vector<double> gaps = {-big, -1.0, -tiny, 0.0, tiny, big, nan, inf, -inf};
  const std::vector<double> slips = {0.0, tiny, -big, big, nan, inf};
  const std::vector<double> penalties = {0.0, tiny, 1.0e10, big, nan};
  std::vector<std::vector<double>> externals = {external_};
  for (double e : {0.0, -1.0e5, big, -big, nan})
    externals.push_back(std::vector<double>(external_.size(), e));
  if (external_.empty()) externals.resize(1);

  int n_calls = 0, n_ok = 0;
  for (const auto& old : olds)
    for (int n : {1, 2})
      for (double gap : gaps)
        for (double slip : slips)
          for (double eps_N : penalties)
            for (double eps_T : penalties)
              for (const auto& ext : externals)
                for (bool force_stick : {false, true}) {
                  InterfacePointInput in = input({gap, Vec2(slip, -0.5 * slip), force_stick}, n);
                  in.normal_penalty = eps_N;
                  in.tangential_penalty = eps_T;
                  in.external = ext;
                  std::vector<double> next(old.size(), 0.0);
                  InterfaceResponse out;
                  const Status st = law_->update(in, ConstStateView(old), StateView(next), out);
                  ++n_calls;
                  const bool finite_input = std::isfinite(gap) && std::isfinite(slip) && std::isfinite(eps_N) &&
                                            std::isfinite(eps_T);
                  std::ostringstream what;
                  what << "n = " << n << ", g_N = " << gap << ", dg_T = " << slip << ", eps_N = " << eps_N
                       << ", eps_T = " << eps_T << ", old state [0] = " << (old.empty() ? 0.0 : old[0])
                       << ", external [0] = " << (ext.empty() ? 0.0 : ext[0])
                       << (force_stick ? ", force_stick" : "") << ": status " << rhizo::to_string(st);
                  ASSERT_TRUE(all_finite(out)) << what.str() << ", p_N = " << out.normal_pressure
                                               << ", t_T = " << out.tangential_traction.transpose();
                  if (!finite_input) {
                    ASSERT_NE(st, Status::ok) << what.str() << ": a non-finite input must not be accepted";
                    continue;
                  }
                  if (st != Status::ok) continue;
                  ++n_ok;
                  ASSERT_GE(out.normal_pressure, 0.0) << what.str();
                  for (double v : next) ASSERT_TRUE(std::isfinite(v)) << what.str() << ": non-finite new state";
                }
  std::cout << "[ contract ] " << GetParam() << ": " << n_calls << " extreme updates, " << n_ok << " ok, "
            << n_calls - n_ok << " rejected, all outputs finite\n";
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(Registered, InterfaceLawContract, ::testing::ValuesIn(law_names()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(InterfaceLawContract);

// The registry itself: the build tree's plugins load cleanly and the built-in
// laws are there (otherwise the suite above would silently be empty).
TEST(InterfaceLawRegistry, BuiltInLawsAreRegistered) {
  ASSERT_TRUE(plugins().error.empty()) << "loading " << RHIZO_BUILD_PLUGIN_DIR << ": " << plugins().error;
  for (const std::string& w : plugins().warnings) ADD_FAILURE() << "plugin load warning: " << w;
  const std::vector<std::string> names = law_names();
  for (const char* expected : {"mohr_coulomb", "mohr_coulomb_vilar"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end())
        << "'" << expected << "' is not registered from " << RHIZO_BUILD_PLUGIN_DIR;
}

}  // namespace
