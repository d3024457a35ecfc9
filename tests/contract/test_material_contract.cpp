// Contract tests for every registered constitutive model (design §7, style.md
// "Tests"). The plugins are loaded from the build tree with PluginManager, and
// each check below runs once per registered material name, so a new model is
// covered without anyone writing a test for it:
//
//   SchemaIsDocumented     every parameter has a doc string and units, a default
//                          lies in its range; every state variable is described.
//   TangentMatchesFiniteDifferences
//                          the analytic A = dP/dF against central differences
//                          (with one Richardson step, so that the reference is
//                          second order also where the response has a kink, e.g.
//                          on a Mohr-Coulomb edge; see fd_tangent_extrapolated),
//                          relative error < 1e-6 (scaled by max |A|), at every
//                          step of three random paths 1 -> F (det F > 0) and of
//                          the model's extra paths (ModelSetup::extra_targets).
//                          The new state of a step is the old state of the
//                          next, so path-dependent models are checked at
//                          plastic states.
//   ZeroIncrementLeavesStateUnchanged
//                          F_old = F returns the old state and the old stress,
//                          at the undeformed state (where P = 0 for a
//                          stress-free reference) and at the end of a path.
//   Objectivity            F -> Q F along a whole path gives P -> Q P, the
//                          correspondingly rotated tangent, and unchanged state
//                          invariants. Skipped when finite_strain() is false.
//   InadmissibleDeformationIsReported
//                          det F <= 0 gives Status::inadmissible and finite
//                          outputs (no NaN reaches the host).
//
// Parameters come from the table in known_models() for the models we know,
// otherwise from the schema (defaults; representative in-range values for
// required parameters).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "contract/ContractHelpers.h"
#include "rhizo/plugin/PluginManager.h"

namespace {

using rhizo::ConstitutiveModel;
using rhizo::ConstStateView;
using rhizo::Mat3;
using rhizo::Mat9;
using rhizo::MaterialInput;
using rhizo::MaterialOutput;
using rhizo::Parameters;
using rhizo::Status;
using rhizo::StateView;
using rhizo::Vec3;
namespace contract = rhizo::contract;

// --- test setup per model ----------------------------------------------------

struct ModelSetup {
  /// Realistic values; names the schema does not declare are ignored.
  std::map<std::string, Parameters::Value> parameters;
  /// False for models whose undeformed state carries stress (e.g. a
  /// hyperelastic pressure law p = p0 exp(-eps_v / kappa) has p = p0 at F = 1).
  bool stress_free_reference = true;
  /// Cauchy stress handed to initialise() (tension positive), as the host does
  /// with the body's initial stress. Zero (no initial stress) unless a model
  /// needs one, e.g. Cam-clay's p0 > 0. Keep it isotropic: the objectivity
  /// check rotates F but not this stress.
  Mat3 initial_stress = Mat3::Zero();
  /// Deformation targets walked in addition to the three random ones (by every
  /// path check), to reach the regimes of a path-dependent model that random
  /// paths miss: e.g. for mc_dp the Mohr-Coulomb edges, which only trial states
  /// with two equal principal stretches reach.
  std::vector<Mat3> extra_targets = {};
};

/// The symmetric stretch Q diag(l) Q^T: principal stretches l on axes rotated
/// by Q, so that equal stretches are repeated eigenvalues in a general basis.
Mat3 stretch(const Vec3& l, const Mat3& Q = Mat3::Identity()) { return Q * l.asDiagonal() * Q.transpose(); }

const ModelSetup& setup_for(const std::string& name) {
  static const std::map<std::string, ModelSetup> known = {
      // A barley root (design §3 example).
      {"neo_hookean", {{{"young_modulus", 5.0e7}, {"poisson_ratio", 0.3}}, true}},
      {"linear_elastic", {{{"young_modulus", 5.0e6}, {"poisson_ratio", 0.3}}, true}},
      // A sandy loam (design §3 example). The random paths end far outside
      // the yield surface (on the main plane or at the apex); the extra paths
      // end in each regime of the return mapping, in order: elastic, main
      // plane, compression edge (tau_1 = tau_2, principal axes and rotated),
      // extension edge (tau_2 = tau_3, principal axes and rotated), apex.
      // tests/unit/test_mc_dp.cpp (TangentMatchesFiniteDifferencesInEveryRegime)
      // walks the same stretches with these parameters and checks that each
      // path ends in its regime.
      {"mc_dp",
       {{{"young_modulus", 5.0e6},
         {"poisson_ratio", 0.3},
         {"cohesion", 1.0e3},
         {"friction_angle", 30.0},
         {"dilatancy_angle", 5.0}},
        true,
        Mat3::Zero(),
        {stretch({1.0 + 4e-5, 1.0 - 1e-5, 1.0 - 3e-5}), stretch({1.01, 0.995, 0.98}),
         stretch({1.004, 1.004, 0.98}), stretch({1.004, 1.004, 0.98}, contract::rotation(Vec3(1, 2, 3), 0.7)),
         stretch({1.015, 0.99, 0.99}), stretch({1.015, 0.99, 0.99}, contract::rotation(Vec3(-2, 1, 1), 1.1)),
         stretch({1.01, 1.012, 1.008})}}},
      // A lightly overconsolidated clay (OCR = p_c0 / p0 = 1.5) under an
      // isotropic initial stress p0 = 100 kPa; lambda = 0.2, kappa = 0.04, M = 1,
      // e0 = 1 (v0 = 2), constant G = 5 MPa.
      {"modified_cam_clay",
       {{{"lambda", 0.2},
         {"kappa", 0.04},
         {"critical_state_slope", 1.0},
         {"initial_void_ratio", 1.0},
         {"preconsolidation_pressure", 1.5e5},
         {"shear_modulus", 5.0e6}},
        false,
        -1.0e5 * Mat3::Identity()}},
  };
  static const ModelSetup fallback{};
  auto it = known.find(name);
  return it == known.end() ? fallback : it->second;
}

/// Values of external variables fed to every update.
double external_value(const std::string& name) {
  if (name == "temperature") return 293.15;  // [K]
  return 0.0;                                // suction [Pa] and anything else
}

// --- the plugins of the build tree ------------------------------------------

struct LoadedPlugins {
  rhizo::PluginManager manager;
  std::vector<std::string> warnings;
  std::string error;  ///< a load failure, reported by the registry test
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

std::vector<std::string> material_names() { return plugins().manager.names(rhizo::PluginKind::material); }

// --- one material at a time --------------------------------------------------

/// Result of one update along a path.
struct Step {
  MaterialInput in;
  std::vector<double> old_state, new_state;
  MaterialOutput out;
};

class MaterialContract : public ::testing::TestWithParam<std::string> {
protected:
  void SetUp() override {
    const std::string& name = GetParam();
    entry_ = plugins().manager.find(rhizo::PluginKind::material, name);
    ASSERT_NE(entry_, nullptr) << "material '" << name << "' vanished from the registry";
    const Parameters p = contract::make_parameters(entry_->schema, setup_for(name).parameters);
    std::ostringstream used;
    for (const auto& [key, value] : p.values()) {
      used << ' ' << key << '=';
      std::visit([&](const auto& v) { used << v; }, value);
    }
    RecordProperty("parameters", used.str());
    ASSERT_NO_THROW(model_ = plugins().manager.make_material(name, p)) << "parameters:" << used.str();
    ASSERT_NE(model_, nullptr);
    for (const std::string& var : model_->external_variables()) external_.push_back(external_value(var));
  }

  /// The host's start: declared initial values, then initialise() with the
  /// model's initial stress (zero unless the table gives one).
  std::vector<double> start_state() const {
    std::vector<double> s = contract::initial_state(model_->state_variables());
    model_->initialise(setup_for(GetParam()).initial_stress, StateView(s));
    return s;
  }

  MaterialInput input(const Mat3& F_old, const Mat3& F, double time) const {
    MaterialInput in;
    in.F_old = F_old;
    in.F = F;
    in.time = time;
    in.dt = 1.0;
    in.external = external_;
    return in;
  }

  /// Loads 1 -> F_end in n_steps equal increments of F, each step starting
  /// from the state the previous one returned. Fails the test on a non-ok status.
  std::vector<Step> walk(const Mat3& F_start, const Mat3& F_end, int n_steps) const {
    std::vector<Step> steps;
    std::vector<double> state = start_state();
    Mat3 F_old = F_start;
    for (int k = 1; k <= n_steps; ++k) {
      Step s;
      const Mat3 F = F_start + (static_cast<double>(k) / n_steps) * (F_end - F_start);
      s.in = input(F_old, F, static_cast<double>(k));
      s.old_state = state;
      s.new_state.assign(state.size(), 0.0);
      const Status st = model_->update(s.in, ConstStateView(s.old_state), StateView(s.new_state), s.out);
      EXPECT_EQ(st, Status::ok) << "step " << k << " of " << n_steps << " returned " << rhizo::to_string(st);
      if (st != Status::ok) break;
      steps.push_back(s);
      state = s.new_state;
      F_old = F;
    }
    return steps;
  }

  /// Three fixed random targets, so failures are reproducible, then the
  /// model's extra targets.
  std::vector<Mat3> targets() const {
    std::mt19937 rng(20240611);
    std::vector<Mat3> F;
    for (int i = 0; i < 3; ++i) F.push_back(contract::random_deformation_gradient(rng, 0.15));
    const std::vector<Mat3>& extra = setup_for(GetParam()).extra_targets;
    F.insert(F.end(), extra.begin(), extra.end());
    return F;
  }

  const rhizo::PluginEntry* entry_ = nullptr;
  std::shared_ptr<const ConstitutiveModel> model_;
  std::vector<double> external_;
};

constexpr int kPathSteps = 4;
constexpr double kFdStep = 1.0e-6;        // F = O(1): truncation ~1e-12, round-off ~1e-10 (x5 extrapolated)
constexpr double kFdTolerance = 1.0e-6;   // contract: relative error of the analytic tangent
constexpr double kRepeatTolerance = 1.0e-10;  // same input, same answer (local solver noise)
constexpr double kRotationTolerance = 1.0e-8;

double max_abs(const Mat3& T) { return T.cwiseAbs().maxCoeff(); }

TEST_P(MaterialContract, SchemaIsDocumented) {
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
  for (const rhizo::StateVariable& var : model_->state_variables()) {
    SCOPED_TRACE("state variable '" + var.name + "'");
    EXPECT_FALSE(var.name.empty());
    EXPECT_GT(var.size, 0);
    EXPECT_FALSE(var.description.empty()) << "no description";
    EXPECT_TRUE(var.initial.empty() || static_cast<int>(var.initial.size()) == var.size);
  }
}

TEST_P(MaterialContract, TangentMatchesFiniteDifferences) {
  double worst = 0.0;
  for (const Mat3& F_end : targets()) {
    const std::vector<Step> steps = walk(Mat3::Identity(), F_end, kPathSteps);
    ASSERT_EQ(static_cast<int>(steps.size()), kPathSteps);
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const Step& s = steps[k];
      Mat9 A_fd;
      try {
        A_fd = contract::fd_tangent_extrapolated(*model_, s.in, ConstStateView(s.old_state), kFdStep);
      } catch (const std::exception& e) {
        FAIL() << "step " << k + 1 << ": " << e.what();
      }
      const double err = contract::relative_error(s.out.A, A_fd);
      worst = std::max(worst, err);
      EXPECT_LT(err, kFdTolerance) << "step " << k + 1 << ", F =\n"
                                   << s.in.F << "\nanalytic A =\n"
                                   << s.out.A << "\nfinite differences =\n"
                                   << A_fd;
    }
  }
  RecordProperty("max_fd_tangent_error", std::to_string(worst));
  std::cout << "[ contract ] " << GetParam() << ": max relative FD tangent error " << worst << '\n';
}

TEST_P(MaterialContract, ZeroIncrementLeavesStateUnchanged) {
  // At the undeformed state.
  {
    const std::vector<double> old = start_state();
    std::vector<double> next(old.size(), -1.0);
    MaterialOutput out;
    const Status st = model_->update(input(Mat3::Identity(), Mat3::Identity(), 0.0), ConstStateView(old),
                                     StateView(next), out);
    ASSERT_EQ(st, Status::ok);
    for (std::size_t i = 0; i < old.size(); ++i)
      EXPECT_NEAR(next[i], old[i], kRepeatTolerance * std::max(1.0, std::abs(old[i]))) << "state entry " << i;
    if (setup_for(GetParam()).stress_free_reference) {
      EXPECT_LE(max_abs(out.P), 1e-12 * out.A.cwiseAbs().maxCoeff()) << "P at F = 1:\n" << out.P;
    }
  }
  // At the end of a path, where path-dependent models have evolved state.
  for (const Mat3& F_end : targets()) {
    const std::vector<Step> steps = walk(Mat3::Identity(), F_end, kPathSteps);
    ASSERT_EQ(static_cast<int>(steps.size()), kPathSteps);
    const Step& last = steps.back();
    std::vector<double> next(last.new_state.size(), -1.0);
    MaterialOutput out;
    const Status st =
        model_->update(input(last.in.F, last.in.F, last.in.time + 1.0), ConstStateView(last.new_state),
                       StateView(next), out);
    ASSERT_EQ(st, Status::ok);
    for (std::size_t i = 0; i < next.size(); ++i)
      EXPECT_NEAR(next[i], last.new_state[i], kRepeatTolerance * std::max(1.0, std::abs(last.new_state[i])))
          << "state entry " << i;
    EXPECT_LE(max_abs(out.P - last.out.P), kRepeatTolerance * std::max(max_abs(last.out.P), 1.0))
        << "P changed under a zero increment:\n"
        << last.out.P << "\n->\n"
        << out.P;
  }
}

/// Invariants of one state variable under a superposed rotation: scalars
/// themselves, the length of a 3-vector, the singular values of a 3x3 tensor
/// (unchanged whether it is material, spatial or two-point). Other sizes are
/// compared only if they are scalars packed together (size 1 each).
std::vector<double> state_invariants(const std::vector<rhizo::StateVariable>& vars, const std::vector<double>& s) {
  std::vector<double> inv;
  std::size_t at = 0;
  for (const auto& v : vars) {
    if (v.size == 1) {
      inv.push_back(s[at]);
    } else if (v.size == 3) {
      inv.push_back(Vec3(s[at], s[at + 1], s[at + 2]).norm());
    } else if (v.size == 9) {
      Mat3 T;
      for (int i = 0; i < 9; ++i) T(i / 3, i % 3) = s[at + static_cast<std::size_t>(i)];
      const Vec3 sv = Eigen::JacobiSVD<Mat3>(T).singularValues();
      inv.insert(inv.end(), sv.data(), sv.data() + 3);
    }
    at += static_cast<std::size_t>(v.size);
  }
  return inv;
}

TEST_P(MaterialContract, Objectivity) {
  if (!model_->finite_strain()) GTEST_SKIP() << GetParam() << " is a small-strain model (not objective)";
  const Mat3 Q = contract::rotation(Vec3(1.0, 2.0, 3.0), 0.7);
  const auto vars = model_->state_variables();
  for (const Mat3& F_end : targets()) {
    const std::vector<Step> plain = walk(Mat3::Identity(), F_end, kPathSteps);
    const std::vector<Step> rotated = walk(Q, Q * F_end, kPathSteps);
    ASSERT_EQ(plain.size(), rotated.size());
    for (std::size_t k = 0; k < plain.size(); ++k) {
      SCOPED_TRACE("step " + std::to_string(k + 1));
      const MaterialOutput& a = plain[k].out;
      const MaterialOutput& b = rotated[k].out;
      EXPECT_LE(max_abs(b.P - Q * a.P), kRotationTolerance * std::max(max_abs(a.P), 1.0))
          << "P(QF) =\n" << b.P << "\nQ P(F) =\n" << Q * a.P;
      EXPECT_LE(contract::relative_error(b.A, contract::rotate_tangent(a.A, Q)), kRotationTolerance);
      const auto ia = state_invariants(vars, plain[k].new_state);
      const auto ib = state_invariants(vars, rotated[k].new_state);
      for (std::size_t i = 0; i < ia.size(); ++i)
        EXPECT_NEAR(ib[i], ia[i], kRotationTolerance * std::max(1.0, std::abs(ia[i]))) << "state invariant " << i;
    }
  }
}

TEST_P(MaterialContract, InadmissibleDeformationIsReported) {
  const std::vector<std::pair<std::string, Mat3>> cases = {
      {"det F = 0 (flattened)", Eigen::Vector3d(1.0, 1.0, 0.0).asDiagonal()},
      {"det F < 0 (inverted)", Eigen::Vector3d(1.0, 1.0, -0.5).asDiagonal()},
      {"det F < 0 (reflection with shear)", (Mat3() << -1.0, 0.3, 0.0, 0.1, 1.2, 0.0, 0.0, 0.2, 0.9).finished()},
  };
  for (const auto& [what, F] : cases) {
    SCOPED_TRACE(what);
    const std::vector<double> old = start_state();
    std::vector<double> next(old.size(), 0.0);
    MaterialOutput out;
    const Status st = model_->update(input(Mat3::Identity(), F, 1.0), ConstStateView(old), StateView(next), out);
    EXPECT_EQ(st, Status::inadmissible) << "returned " << rhizo::to_string(st);
    EXPECT_TRUE(out.P.allFinite()) << out.P;
    EXPECT_TRUE(out.A.allFinite());
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(Registered, MaterialContract, ::testing::ValuesIn(material_names()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(MaterialContract);

// The registry itself: the build tree's plugins load cleanly and the built-in
// materials are there (otherwise the suite above would silently be empty).
TEST(MaterialRegistry, BuiltInMaterialsAreRegistered) {
  ASSERT_TRUE(plugins().error.empty()) << "loading " << RHIZO_BUILD_PLUGIN_DIR << ": " << plugins().error;
  for (const std::string& w : plugins().warnings) ADD_FAILURE() << "plugin load warning: " << w;
  const std::vector<std::string> names = material_names();
  for (const char* expected : {"neo_hookean", "linear_elastic", "mc_dp", "modified_cam_clay"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end())
        << "'" << expected << "' is not registered from " << RHIZO_BUILD_PLUGIN_DIR;
}

}  // namespace
