// mohr_coulomb and mohr_coulomb_vilar at one contact point against closed forms
// (design §7: "sliding block (T_crit = mu N + c A exactly, return to stick on
// unloading)"; "MCV: c(0) = c', dc/ds(0) = 1/a, c(inf) = c_dry; sliding block at
// several suctions"). The laws are loaded from the build tree's plugin folder
// through PluginManager, as a user gets them.
//
// The closed forms. A point held at a constant gap g_N < 0 and driven by a
// tangential slip u is an elastic-perfectly-plastic spring (thesis eqs. 8-12;
// the elasto-plastic analogy of penalty-regularised Coulomb friction,
// Wriggers 2006, ch. 5):
//   p_N = eps_N |g_N|,   T = mu p_N + c   (the slip limit, thesis eq. 8)
//   t_T = eps_T (u - g_slip),  |t_T| <= T, and g_slip moves only while |t_T| = T.
// So under monotonic loading from rest t_T = min(eps_T u, T); on unloading
// from u_max it sticks with t_T = T - eps_T (u_max - u) and g_slip = u_max - T/eps_T,
// the permanent offset where t_T = 0; reversed far enough it slips at t_T = -T.
// Over the whole point (area A, normal force N = p_N A) the sliding force is
// T A = mu N + c A, the sliding-block threshold.
// For Vilar's hyperbolic cohesion (O. M. Vilar 2006, Can. Geotech. J. 43(10),
// 1088-1095): c(s) = c' + s / (a + b s), a = 1/tan(phi'), b = 1/(c_dry - c'),
// hence c(0) = c', dc/ds(0) = 1/a, and c_dry - c(s) = (c_dry - c') a / (a + b s).
// Every expected value below follows from these by hand; none is a recorded run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "rhizo/plugin/PluginManager.h"

namespace {

using rhizo::ContactStatus;
using rhizo::InterfaceLaw;
using rhizo::InterfacePointInput;
using rhizo::InterfaceResponse;
using rhizo::Mat2;
using rhizo::Parameters;
using rhizo::Vec2;

constexpr double kMu = 0.45;      // friction coefficient [-]
constexpr double kC = 200.0;      // cohesion [Pa]
constexpr double kEpsN = 1.0e10;  // normal penalty [Pa/m] (design §3 example)
constexpr double kEpsT = 1.0e9;   // tangential penalty [Pa/m]
constexpr double kGap = -1.0e-6;  // [m] -> p_N = 1e4 Pa
constexpr double kPN = kEpsN * 1.0e-6;
constexpr double kT = kMu * kPN + kC;  // slip limit: 4700 Pa
constexpr double kTight = 1.0e-13;     // closed forms hold to round-off (measured 1.1e-15)

// Vilar parameters (design §3 example): c' = 200 Pa, c_dry = 3000 Pa, phi' = 30 deg.
constexpr double kCSat = 200.0, kCDry = 3000.0, kPhi = 30.0;
const double kA = 1.0 / std::tan(kPhi * std::numbers::pi / 180.0);  // sqrt(3)
constexpr double kB = 1.0 / (kCDry - kCSat);
double vilar(double s) { return kCSat + s / (kA + kB * s); }

// The worst relative error met by the round-off checks (rel = kTight), printed
// at the end of the suite.
double worst_tight_error = 0.0;
int n_tight_checks = 0;

bool within_relative(double actual, double expected, double rel) {
  const double err = std::abs(actual - expected) / std::max(std::abs(expected), 1e-300);
  if (rel == kTight) {
    worst_tight_error = std::max(worst_tight_error, err);
    ++n_tight_checks;
  }
  return err <= rel;
}
// |actual - expected| <= rel |expected|
#define EXPECT_REL(actual, expected, rel) EXPECT_PRED3(within_relative, actual, expected, rel)
#define ASSERT_REL(actual, expected, rel) ASSERT_PRED3(within_relative, actual, expected, rel)

class InterfaceLaws : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    manager_ = new rhizo::PluginManager;
    manager_->load_directories({RHIZO_BUILD_PLUGIN_DIR});
  }
  static void TearDownTestSuite() {
    std::cout << "[ closed forms ] worst relative error of " << n_tight_checks
              <<  " round-off checks (tolerance 1e-13): " << worst_tight_error << '\n';
    delete manager_;
    manager_ = nullptr;
  }
  void SetUp() override {
    for (const char* name : {"mohr_coulomb", "mohr_coulomb_vilar"})
      ASSERT_NE(manager_->find(rhizo::PluginKind::interface_law, name), nullptr)
          << name << " is not registered from " << RHIZO_BUILD_PLUGIN_DIR;
  }

  /// onset = 0: the thesis's law, full cohesion at any contact pressure (the
  /// closed forms below); the onset ramp has its own test.
  static std::shared_ptr<const InterfaceLaw> mohr_coulomb(double mu = kMu, double c = kC, double onset = 0.0,
                                                          double release = 0.0) {
    Parameters p = defaults("mohr_coulomb");
    p.set("cohesion_release", release);
    p.set("friction_coefficient", mu);
    p.set("cohesion", c);
    p.set("cohesion_onset", onset);
    return manager_->make_interface_law("mohr_coulomb", p);
  }
  static std::shared_ptr<const InterfaceLaw> vilar_law(double mu = kMu) {
    Parameters p = vilar_defaults();
    p.set("friction_coefficient", mu);
    p.set("friction_angle_effective", kPhi);
    p.set("cohesion_dry", kCDry);
    return manager_->make_interface_law("mohr_coulomb_vilar", p);
  }
  /// The schema's values with nothing marked as given, as the host starts.
  static Parameters defaults(const std::string& law) {
    Parameters p;
    for (const auto& spec : manager_->find(rhizo::PluginKind::interface_law, law)->schema.specs())
      if (!spec.required) p.set(spec.name, spec.default_value, false);
    return p;
  }
  static Parameters vilar_defaults() {
    Parameters p = defaults("mohr_coulomb_vilar");
    p.set("cohesion_saturated", kCSat);
    p.set("cohesion_onset", 0.0);
    return p;
  }

  static rhizo::PluginManager* manager_;
};

rhizo::PluginManager* InterfaceLaws::manager_ = nullptr;

/// One contact point: the host's double-buffered state, stepped by hand.
class Point {
public:
  Point(std::shared_ptr<const InterfaceLaw> law, int n_tangential)
      : law_(std::move(law)), n_(n_tangential) {
    for (const auto& v : law_->state_variables()) {
      offsets_.emplace_back(v.name, static_cast<int>(state_.size()));
      state_.insert(state_.end(), static_cast<std::size_t>(v.size), 0.0);
    }
  }

  /// One converged step: returns the response and commits the new state.
  InterfaceResponse step(double gap, const Vec2& slip, double suction = 0.0, bool force_stick = false) {
    InterfacePointInput in;
    in.normal_gap = gap;
    in.slip_increment = slip;
    in.n_tangential = n_;
    in.normal_penalty = kEpsN;
    in.tangential_penalty = kEpsT;
    in.area = 1.0e-6;
    in.force_stick = force_stick;
    in.dt = 1.0;  // rate-independent laws ignore it; integration: implex takes dt / dt_last = 1
    const double external[1] = {suction};
    if (!law_->external_variables().empty()) in.external = std::span<const double>(external, 1);
    std::vector<double> next(state_.size(), 0.0);
    InterfaceResponse out;
    EXPECT_EQ(law_->update(in, rhizo::ConstStateView(state_), rhizo::StateView(next), out), rhizo::Status::ok);
    state_ = next;
    return out;
  }
  InterfaceResponse step(double gap, double slip, double suction = 0.0, bool force_stick = false) {
    return step(gap, Vec2(slip, 0.0), suction, force_stick);
  }

  double state(const std::string& name, int component = 0) const {
    for (const auto& [n, at] : offsets_)
      if (n == name) return state_[static_cast<std::size_t>(at + component)];
    ADD_FAILURE() << "no state variable '" << name << "'";
    return std::numeric_limits<double>::quiet_NaN();
  }
  Vec2 plastic_slip() const { return Vec2(state("plastic_slip", 0), state("plastic_slip", 1)); }

private:
  std::shared_ptr<const InterfaceLaw> law_;
  int n_;
  std::vector<double> state_;
  std::vector<std::pair<std::string, int>> offsets_;
};

// --- mohr_coulomb ---------------------------------------------------------------

// Requirement (integration: implex, rhizo/sdk/MohrCoulombReturn.h; Oliver,
// Huespe & Cante 2008): a point in contact carries the trial traction minus
// the last step's slip correction (t_trial - t_T of the implicit return),
// with the stick tangent eps_T I and no dependence on g_N; the state is the
// implicit law's exactly; an open point carries nothing. In steady sliding
// (equal slip increments) the correction repeats, so from the second slip
// step on the explicit traction is the limit mu p_N + c itself; in the first
// it is the trial traction (no correction yet), and on unloading it lags by
// one correction. The reported explicit error (InterfaceResponse::
// explicit_error, read by solver.time_step.error_tolerance) is the distance
// to the implicit traction, exactly 0 while the point sticks with no
// correction to extrapolate; the implicit law reports none.
TEST_F(InterfaceLaws, ImplexTractionIsTheTrialMinusTheLastSlipCorrection) {
  Parameters p = defaults("mohr_coulomb");
  p.set("friction_coefficient", kMu);
  p.set("cohesion", kC);
  p.set("cohesion_onset", 0.0);
  p.set("integration", std::string("implex"));
  const auto implex_law = manager_->make_interface_law("mohr_coulomb", p);
  Parameters pv = vilar_defaults();
  pv.set("friction_coefficient", kMu);
  pv.set("friction_angle_effective", kPhi);
  pv.set("cohesion_dry", kCDry);
  pv.set("integration", std::string("implex"));
  for (int n : {1, 2}) {
    SCOPED_TRACE(n == 1 ? "2-D" : "3-D");
    const Vec2 dir = n == 1 ? Vec2(1.0, 0.0) : Vec2(0.6, 0.8);
    Point exact(mohr_coulomb(), n), point(implex_law, n);
    const double du = 1.0e-6;  // trial increments of 1000 Pa; the limit kT is reached in step 5
    Vec2 correction = Vec2::Zero();
    for (int k = 1; k <= 10; ++k) {
      SCOPED_TRACE("step " + std::to_string(k));
      const Vec2 slip = (k <= 8 ? du : -du) * dir;  // slide, then unload
      const Vec2 t_old(point.state("tangential_traction", 0), point.state("tangential_traction", 1));
      const InterfaceResponse ref = exact.step(kGap, slip);
      const InterfaceResponse r = point.step(kGap, slip);
      const Vec2 t_trial = t_old + kEpsT * slip;
      EXPECT_LE((r.tangential_traction - (t_trial - correction)).norm(), kTight * kT);
      EXPECT_EQ(r.status, ref.status);
      EXPECT_REL(r.normal_pressure, ref.normal_pressure, kTight);
      for (int i = 0; i < n; ++i) EXPECT_EQ(r.dtT_dgT(i, i), kEpsT);
      EXPECT_EQ(r.dtT_dgT(0, n - 1) * (n - 1), 0.0);
      EXPECT_EQ(r.dtT_dgN.norm(), 0.0);
      for (const char* name : {"tangential_traction", "plastic_slip"})
        for (int i = 0; i < 2; ++i) EXPECT_EQ(point.state(name, i), exact.state(name, i)) << name;
      EXPECT_EQ(point.state("accumulated_slip"), exact.state("accumulated_slip"));
      if (k >= 7 && k <= 8) {  // steady sliding: the correction of the step before is this one's
        EXPECT_LE((r.tangential_traction - ref.tangential_traction).norm(), kTight * kT);
      }
      EXPECT_LE(std::abs(r.explicit_error - (r.tangential_traction - ref.tangential_traction).norm()), kTight * kT);
      EXPECT_EQ(ref.explicit_error, 0.0);
      if (ref.status == ContactStatus::stick && correction.norm() == 0.0) {
        EXPECT_EQ(r.explicit_error, 0.0);
      }
      if (k == 9) {
        EXPECT_GT(r.explicit_error, 0.1 * kT) << "unloading lags by one correction";
      }
      correction = t_trial - ref.tangential_traction;
    }
    const InterfaceResponse open = point.step(1.0e-6, du * dir);
    EXPECT_EQ(open.status, ContactStatus::open);
    EXPECT_EQ(open.tangential_traction.norm(), 0.0);
    EXPECT_EQ(open.explicit_error, 0.0);
    // mohr_coulomb_vilar shares the scheme: its implex state has the same two extra entries.
    EXPECT_EQ(manager_->make_interface_law("mohr_coulomb_vilar", pv)->state_variables().size(),
              implex_law->state_variables().size());
  }
}

// Requirement: under monotonic loading from rest, t_T = min(eps_T u, mu p_N + c):
// stick up to the limit, then slip exactly on it, with g_slip = u - T/eps_T.
TEST_F(InterfaceLaws, MonotonicLoadingSlipsAtMuPNPlusC) {
  for (int n : {1, 2}) {
    SCOPED_TRACE(n == 1 ? "2-D" : "3-D");
    const Vec2 dir = n == 1 ? Vec2(1.0, 0.0) : Vec2(0.6, 0.8);
    Point point(mohr_coulomb(), n);
    const double du = 1.0e-6;  // trial increments of 1000 Pa
    for (int k = 1; k <= 10; ++k) {
      SCOPED_TRACE("u = " + std::to_string(k) + " um");
      const double u = k * du;
      const InterfaceResponse r = point.step(kGap, du * dir);
      EXPECT_REL(r.normal_pressure, kPN, kTight);
      if (kEpsT * u <= kT) {  // k <= 4
        EXPECT_EQ(r.status, ContactStatus::stick);
        EXPECT_REL(r.tangential_traction.norm(), kEpsT * u, kTight);
        EXPECT_EQ(point.plastic_slip().norm(), 0.0);
      } else {
        EXPECT_EQ(r.status, ContactStatus::slip);
        EXPECT_REL(r.tangential_traction.norm(), kT, kTight);
        EXPECT_LE((r.tangential_traction - kT * dir).norm(), kTight * kT);
        EXPECT_REL(point.plastic_slip().norm(), u - kT / kEpsT, kTight);
        EXPECT_REL(point.state("accumulated_slip"), u - kT / kEpsT, kTight);
      }
    }
  }
}

// Requirement: the slip limit is mu p_N + c at every normal pressure (sliding
// block: T A = mu N + c A), reached in one step from rest (a single step from
// stick to full slip, thesis eq. 12: dgamma = (|t_tr| - T) / eps_T).
TEST_F(InterfaceLaws, SingleStepFromRestToFullSlip) {
  const double area = 1.0e-6;  // [m2]
  for (double gap : {-1.0e-8, -1.0e-6, -1.0e-4}) {
    SCOPED_TRACE("g_N = " + std::to_string(gap));
    const double p = -kEpsN * gap, T = kMu * p + kC;
    Point point(mohr_coulomb(), 1);
    const double du = 1.0e-3;  // trial 1e6 Pa, beyond every limit here
    const InterfaceResponse r = point.step(gap, du);
    EXPECT_EQ(r.status, ContactStatus::slip);
    EXPECT_REL(r.tangential_traction[0], T, kTight);
    EXPECT_REL(r.tangential_traction[0] * area, kMu * (p * area) + kC * area, kTight);  // mu N + c A
    EXPECT_REL(point.state("plastic_slip"), du - T / kEpsT, kTight);
    // 2-D slip tangent: no tangential stiffness, coupling dt_T/dg_N = -mu eps_N.
    EXPECT_EQ(r.dtT_dgT(0, 0), 0.0);
    EXPECT_REL(r.dtT_dgN[0], -kMu * kEpsN, kTight);
    EXPECT_REL(r.dpN_dgN, -kEpsN, kTight);
  }
}

// Requirement (3-D): from a stick traction t_n = (1000, 0) Pa, one step
// dg = (0, 1e-4) m gives t_tr = (1000, 1e5), the return t = T t_tr/|t_tr|, the
// plastic slip (|t_tr| - T)/eps_T along t_tr/|t_tr| (thesis eqs. 10, 12), and
// the tangent T/|t_tr| eps_T (I - n n^T), dt/dg_N = -mu eps_N n.
TEST_F(InterfaceLaws, SingleStepToSlipIn3DReturnsRadially) {
  Point point(mohr_coulomb(), 2);
  const InterfaceResponse r0 = point.step(kGap, Vec2(1.0e-6, 0.0));
  ASSERT_EQ(r0.status, ContactStatus::stick);
  const InterfaceResponse r = point.step(kGap, Vec2(0.0, 1.0e-4));
  const Vec2 trial(1000.0, 1.0e5);
  const Vec2 n = trial.normalized();
  EXPECT_EQ(r.status, ContactStatus::slip);
  EXPECT_LE((r.tangential_traction - kT * n).norm(), kTight * kT);
  EXPECT_LE((point.plastic_slip() - (trial.norm() - kT) / kEpsT * n).norm(), kTight * 1.0e-4);
  const Mat2 expected_dtT_dgT = kT / trial.norm() * kEpsT * (Mat2::Identity() - n * n.transpose());
  EXPECT_LE((r.dtT_dgT - expected_dtT_dgT).norm(), kTight * kEpsT);
  EXPECT_LE((r.dtT_dgN - (-kMu * kEpsN) * n).norm(), kTight * kEpsN);
}

// Requirement: unloading from sliding sticks at once, t_T = T - eps_T (u_max - u),
// and leaves the permanent slip offset g_slip = u_max - T/eps_T, where t_T = 0.
TEST_F(InterfaceLaws, UnloadingSticksWithPermanentSlipOffset) {
  Point point(mohr_coulomb(), 1);
  const double u_max = 1.0e-5;
  for (int k = 0; k < 10; ++k) point.step(kGap, u_max / 10);
  const double offset = u_max - kT / kEpsT;  // 5.3 um
  ASSERT_REL(point.state("plastic_slip"), offset, kTight);
  double u = u_max;
  const double du = -0.1 * kT / kEpsT;  // ten steps of 0.47 um back to the offset
  for (int k = 1; k <= 10; ++k) {
    u += du;
    SCOPED_TRACE("u = " + std::to_string(u));
    const InterfaceResponse r = point.step(kGap, du);
    EXPECT_EQ(r.status, ContactStatus::stick);
    EXPECT_NEAR(r.tangential_traction[0], kT - kEpsT * (u_max - u), kTight * kT);
    EXPECT_REL(r.dtT_dgT(0, 0), kEpsT, kTight);
    EXPECT_REL(point.state("plastic_slip"), offset, kTight);
  }
  // At u = offset the traction is zero: the permanent slip.
  EXPECT_NEAR(point.state("tangential_traction"), 0.0, 1.0e-9 * kT);
}

// Requirement: reversing the slip, the point sticks over a slip of 2T/eps_T
// and then slides the other way on t_T = -T, with g_slip = u + T/eps_T.
TEST_F(InterfaceLaws, ReversalOfSlidingDirection) {
  Point point(mohr_coulomb(), 1);
  double u = 0.0;
  for (int k = 0; k < 10; ++k) {  // sliding forwards at +T up to u = 10 um
    point.step(kGap, 1.0e-6);
    u += 1.0e-6;
  }
  const double stick_range = 2.0 * kT / kEpsT;                         // 9.4 um
  const double du = -1.0e-6;
  double back = 0.0;
  for (int k = 1; k <= 20; ++k) {
    u += du;
    back -= du;
    SCOPED_TRACE("reversed by " + std::to_string(back * 1e6) + " um");
    const InterfaceResponse r = point.step(kGap, du);
    if (back <= stick_range) {
      EXPECT_EQ(r.status, ContactStatus::stick);
      EXPECT_NEAR(r.tangential_traction[0], kT - kEpsT * back, kTight * kT);
    } else {
      EXPECT_EQ(r.status, ContactStatus::slip);
      EXPECT_REL(r.tangential_traction[0], -kT, kTight);
      EXPECT_NEAR(point.state("plastic_slip"), u + kT / kEpsT, kTight * 1.0e-5);
    }
  }
  // Accumulated slip is the path length: 5.3 um forwards, then backwards
  // 20 um - 9.4 um of stick = 10.6 um.
  EXPECT_NEAR(point.state("accumulated_slip"), (1.0e-5 - kT / kEpsT) + (2.0e-5 - stick_range), 1.0e-12 * 1.0e-5);
}

// Requirement: cohesion acts only in contact. An open gap (g_N > 0, and the
// touching gap g_N = 0) carries nothing, however far it slides; barely in
// contact the limit is c + mu p_N; without friction the limit is c at every
// pressure; opening releases the tangential spring, so re-contact starts in
// stick from zero traction.
TEST_F(InterfaceLaws, CohesionOnlyInContact) {
  {
    Point point(mohr_coulomb(), 2);
    const InterfaceResponse r = point.step(1.0e-9, Vec2(1.0e-3, -2.0e-3));
    EXPECT_EQ(r.status, ContactStatus::open);
    EXPECT_EQ(r.normal_pressure, 0.0);
    EXPECT_EQ(r.tangential_traction.norm(), 0.0);
  }
  {
    // Touching (g_N = 0) is contact (issue 4: bodies resting on each other are
    // solvable from the first iteration): no pressure, but the normal
    // stiffness and the cohesion.
    Point point(mohr_coulomb(), 2);
    const InterfaceResponse r = point.step(0.0, Vec2(1.0e-3, -2.0e-3));
    EXPECT_EQ(r.status, ContactStatus::slip);
    EXPECT_EQ(r.normal_pressure, 0.0);
    EXPECT_EQ(r.dpN_dgN, -kEpsN);
    EXPECT_REL(r.tangential_traction.norm(), kC, kTight);
  }
  {
    Point point(mohr_coulomb(), 1);
    const double gap = -1.0e-15;  // p_N = 1e-5 Pa
    const InterfaceResponse r = point.step(gap, 1.0e-3);
    EXPECT_EQ(r.status, ContactStatus::slip);
    EXPECT_REL(r.tangential_traction[0], kC + kMu * kEpsN * 1.0e-15, kTight);
  }
  for (double gap : {-1.0e-6, -1.0e-4}) {
    Point point(mohr_coulomb(0.0, kC), 1);
    const InterfaceResponse r = point.step(gap, 1.0e-3);
    EXPECT_EQ(r.status, ContactStatus::slip);
    EXPECT_REL(r.tangential_traction[0], kC, kTight);
    EXPECT_EQ(r.dtT_dgN[0], 0.0);  // mu = 0: the limit does not depend on p_N
  }
  {
    Point point(mohr_coulomb(), 1);
    point.step(kGap, 1.0e-4);  // sliding at T
    const InterfaceResponse open = point.step(1.0e-6, 0.0);
    EXPECT_EQ(open.status, ContactStatus::open);
    EXPECT_EQ(point.state("tangential_traction"), 0.0);
    EXPECT_REL(point.state("plastic_slip"), 1.0e-4 - kT / kEpsT, kTight);  // kept
    const InterfaceResponse again = point.step(kGap, 1.0e-6);
    EXPECT_EQ(again.status, ContactStatus::stick);
    EXPECT_REL(again.tangential_traction[0], kEpsT * 1.0e-6, kTight);
  }
}

// Requirement: cohesion_release k (with onset 0) keeps the full cohesion at
// every closed point and, at an opening point, an adhesive cohesion
// c (1 - g_N / g_c) over g_c = k c / eps_N with no normal traction; the
// point is open beyond g_c. The limit is continuous in g_N, and its slope in
// the adhesive zone is the tangent's dt_T/dg_N = -c/g_c (central differences,
// to round-off: the limit is linear in g_N).
TEST_F(InterfaceLaws, CohesionReleaseIsAnAdhesiveZoneOfOpening) {
  const double k = 10.0, g_c = k * kC / kEpsN;  // 2e-7 m
  const auto law = mohr_coulomb(kMu, kC, 0.0, k);
  {
    Point point(law, 1);  // closed, however small the pressure: full cohesion
    const InterfaceResponse r = point.step(-1.0e-15, 1.0e-3);
    EXPECT_EQ(r.status, ContactStatus::slip);
    EXPECT_REL(r.tangential_traction[0], kC + kMu * kEpsN * 1.0e-15, kTight);
  }
  for (double f : {0.0, 0.25, 0.5, 0.9}) {
    SCOPED_TRACE("g_N = " + std::to_string(f) + " g_c");
    Point point(law, 1);
    const InterfaceResponse r = point.step(f * g_c, 1.0e-3);
    EXPECT_EQ(r.status, ContactStatus::slip);
    EXPECT_EQ(r.normal_pressure, 0.0);
    EXPECT_EQ(r.dpN_dgN, f == 0.0 ? -kEpsN : 0.0);
    EXPECT_REL(r.tangential_traction[0], kC * (1.0 - f), kTight);
    if (f > 0.0) {
      EXPECT_REL(r.dtT_dgN[0], -kC / g_c, kTight);
      // Central differences of t_T in g_N, from the same (virgin) old state.
      const double h = 1.0e-3 * g_c;
      Point plus(law, 1), minus(law, 1);
      const double fd = (plus.step(f * g_c + h, 1.0e-3).tangential_traction[0] -
                         minus.step(f * g_c - h, 1.0e-3).tangential_traction[0]) /
                        (2.0 * h);
      // The limit is linear in g_N there: measured 5.7e-14 (round-off).
      EXPECT_REL(fd, r.dtT_dgN[0], 1e-12);
    }
  }
  {
    Point point(law, 1);
    const InterfaceResponse r = point.step(1.01 * g_c, 1.0e-3);
    EXPECT_EQ(r.status, ContactStatus::open);
    EXPECT_EQ(r.tangential_traction.norm(), 0.0);
  }
  {
    // A sliding point that opens into the zone without slipping keeps its
    // spring and is capped at the adhesive limit.
    Point point(law, 1);
    point.step(kGap, 1.0e-4);  // sliding at mu p_N + c
    const InterfaceResponse r = point.step(0.5 * g_c, 0.0);
    EXPECT_EQ(r.status, ContactStatus::slip);
    EXPECT_REL(r.tangential_traction[0], 0.5 * kC, kTight);
  }
}

// Requirement: force_stick (the host's first Newton phase) returns the stick
// response beyond the limit; the next update without it slips onto the limit.
TEST_F(InterfaceLaws, ForceStickThenFrictionPhase) {
  Point point(mohr_coulomb(), 1);
  const InterfaceResponse forced = point.step(kGap, 1.0e-4, 0.0, true);
  EXPECT_EQ(forced.status, ContactStatus::stick);
  EXPECT_REL(forced.tangential_traction[0], kEpsT * 1.0e-4, kTight);
  EXPECT_REL(forced.dtT_dgT(0, 0), kEpsT, kTight);
  EXPECT_EQ(point.state("plastic_slip"), 0.0);
  const InterfaceResponse free = point.step(kGap, 0.0);
  EXPECT_EQ(free.status, ContactStatus::slip);
  EXPECT_REL(free.tangential_traction[0], kT, kTight);
  EXPECT_REL(point.state("plastic_slip"), 1.0e-4 - kT / kEpsT, kTight);
}

// --- mohr_coulomb_vilar ------------------------------------------------------------

/// The cohesion of the MCV law at suction s, read as the slip traction of a
/// frictionless (mu = 0) point, one step from rest far beyond the limit.
double cohesion_at(const std::shared_ptr<const InterfaceLaw>& law, double s) {
  Point point(law, 1);
  const InterfaceResponse r = point.step(kGap, 1.0e-3, s);
  EXPECT_EQ(r.status, ContactStatus::slip);
  return r.tangential_traction[0];
}

// Requirement: c(0) = c'; a negative suction (positive pore pressure) counts as 0.
TEST_F(InterfaceLaws, VilarCohesionAtZeroSuctionIsSaturated) {
  const auto law = vilar_law(0.0);
  EXPECT_REL(cohesion_at(law, 0.0), kCSat, kTight);
  EXPECT_REL(cohesion_at(law, -5.0e4), kCSat, kTight);
}

// Requirement: dc/ds(0) = 1/a = tan(phi'). Forward difference, h = 1e-3 Pa:
// (c(h) - c(0))/h = 1/(a + b h), relative truncation b h / a = 2.1e-7.
TEST_F(InterfaceLaws, VilarInitialSlopeIsOneOverA) {
  const auto law = vilar_law(0.0);
  const double h = 1.0e-3;
  const double slope = (cohesion_at(law, h) - cohesion_at(law, 0.0)) / h;
  EXPECT_REL(slope, 1.0 / kA, 1.0e-6);
  EXPECT_REL(slope, std::tan(kPhi * std::numbers::pi / 180.0), 1.0e-6);
  std::cout << "[ mcv ] dc/ds(0) = " << slope << ", 1/a = " << 1.0 / kA
            << ", relative error " << std::abs(slope * kA - 1.0) << '\n';
}

// Requirement: c -> c_dry as s -> inf, as c_dry - c(s) = (c_dry - c') a / (a + b s).
TEST_F(InterfaceLaws, VilarCohesionTendsToDryValue) {
  const auto law = vilar_law(0.0);
  for (double s : {1.0e5, 1.0e8, 1.0e12}) {
    SCOPED_TRACE("s = " + std::to_string(s));
    const double c = cohesion_at(law, s);
    EXPECT_REL(c, vilar(s), kTight);
    EXPECT_REL(kCDry - c, (kCDry - kCSat) * kA / (kA + kB * s), 1.0e-6);  // a difference of two O(c) numbers
    EXPECT_LT(c, kCDry);
  }
  EXPECT_LT((kCDry - cohesion_at(law, 1.0e12)) / kCDry, 1.0e-8);
}

// Requirement: the sliding-block limit at three suctions is mu p_N + c(s); the
// (a, b) parameter pair gives the same law as (phi', c_dry).
TEST_F(InterfaceLaws, VilarThresholdAtThreeSuctions) {
  Parameters ab = vilar_defaults();
  ab.set("friction_coefficient", kMu);
  ab.set("inverse_initial_slope", kA);
  ab.set("inverse_cohesion_gain", kB);
  const auto by_angle = vilar_law(), by_ab = manager_->make_interface_law("mohr_coulomb_vilar", ab);
  for (double s : {5.0e3, 2.0e4, 1.0e5}) {
    SCOPED_TRACE("s = " + std::to_string(s));
    for (const auto& law : {by_angle, by_ab}) {
      Point point(law, 2);
      const Vec2 dir(0.6, -0.8);
      const InterfaceResponse below = point.step(kGap, 0.9 * (kMu * kPN + vilar(s)) / kEpsT * dir, s);
      EXPECT_EQ(below.status, ContactStatus::stick);
      const InterfaceResponse r = point.step(kGap, 1.0e-4 * dir, s);
      EXPECT_EQ(r.status, ContactStatus::slip);
      EXPECT_REL(r.tangential_traction.norm(), kMu * kPN + vilar(s), kTight);
    }
  }
}

// Requirement (design §5): when the suction drops during stick (wetting) and
// the strength mu p_N + c(s) falls below the stick traction, the point slips
// in that update, with no further slip increment, onto the new limit;
// plastic slip grows by (|t| - T(s))/eps_T. A rise in suction (drying) keeps
// it in stick. Under force_stick it waits for the second phase.
TEST_F(InterfaceLaws, VilarSuctionDropDuringStickTriggersSlip) {
  for (int n : {1, 2}) {
    SCOPED_TRACE(n == 1 ? "2-D" : "3-D");
    const Vec2 dir = n == 1 ? Vec2(1.0, 0.0) : Vec2(0.8, 0.6);
    Point point(vilar_law(), n);
    const double s_wet = 0.0, s_moist = 2.0e4, s_dry = 5.0e4;
    const double t_stick = 6000.0;  // < mu p_N + c(5e4) = 7252 Pa, > mu p_N + c' = 4700 Pa
    ASSERT_LT(t_stick, kMu * kPN + vilar(s_dry));
    ASSERT_GT(t_stick, kMu * kPN + vilar(s_wet));
    InterfaceResponse r = point.step(kGap, t_stick / kEpsT * dir, s_dry);
    ASSERT_EQ(r.status, ContactStatus::stick);
    // Drying further: stronger, still stick, traction unchanged.
    r = point.step(kGap, Vec2::Zero(), 1.0e5);
    EXPECT_EQ(r.status, ContactStatus::stick);
    EXPECT_REL(r.tangential_traction.norm(), t_stick, kTight);
    // Wetting to 20 kPa: T = 6954 Pa, still above 6000 Pa, stick.
    r = point.step(kGap, Vec2::Zero(), s_moist);
    EXPECT_EQ(r.status, ContactStatus::stick);
    // Host's first phase at s = 0: held in stick.
    r = point.step(kGap, Vec2::Zero(), s_wet, true);
    EXPECT_EQ(r.status, ContactStatus::stick);
    EXPECT_REL(r.tangential_traction.norm(), t_stick, kTight);
    // Friction phase at s = 0: slips at once onto T = mu p_N + c' = 4700 Pa.
    r = point.step(kGap, Vec2::Zero(), s_wet);
    EXPECT_EQ(r.status, ContactStatus::slip);
    const double T_wet = kMu * kPN + vilar(s_wet);
    EXPECT_REL(r.tangential_traction.norm(), T_wet, kTight);
    EXPECT_LE((r.tangential_traction - T_wet * dir).norm(), kTight * T_wet);
    EXPECT_REL(point.plastic_slip().norm(), (t_stick - T_wet) / kEpsT, 1.0e-9);
    // Converged: the same suction and no increment stick on the limit.
    r = point.step(kGap, Vec2::Zero(), s_wet);
    EXPECT_NE(r.status, ContactStatus::open);
    EXPECT_REL(r.tangential_traction.norm(), T_wet, kTight);
  }
}

// Requirement: the parameter rules of mohr_coulomb_vilar give a ParameterError
// that names the offending key: exactly one of the pairs
// (friction_angle_effective, cohesion_dry) and (a, b), and c_dry > c'.
TEST_F(InterfaceLaws, VilarParameterErrorsNameTheKey) {
  struct Case {
    const char* what;
    std::vector<std::pair<std::string, double>> given;
    std::string key, phrase;
  };
  const std::vector<Case> cases = {
      {"both pairs", {{"friction_angle_effective", 30}, {"cohesion_dry", 3000}, {"inverse_initial_slope", 1.7}, {"inverse_cohesion_gain", 1e-3}},
       "inverse_initial_slope", "not both"},
      {"one of each pair", {{"cohesion_dry", 3000}, {"inverse_cohesion_gain", 1e-3}}, "inverse_cohesion_gain", "cannot be combined with 'cohesion_dry'"},
      {"neither pair", {}, "friction_angle_effective",
       "give either (friction_angle_effective, cohesion_dry) or (inverse_initial_slope, inverse_cohesion_gain)"},
      {"angle without cohesion_dry", {{"friction_angle_effective", 30}}, "cohesion_dry", "missing 'cohesion_dry'"},
      {"cohesion_dry without angle", {{"cohesion_dry", 3000}}, "friction_angle_effective",
       "missing 'friction_angle_effective'"},
      {"a without b", {{"inverse_initial_slope", 1.7}}, "inverse_cohesion_gain", "missing 'inverse_cohesion_gain'"},
      {"b without a", {{"inverse_cohesion_gain", 1e-3}}, "inverse_initial_slope", "missing 'inverse_initial_slope'"},
      {"cohesion_dry below c'", {{"friction_angle_effective", 30}, {"cohesion_dry", 100}}, "cohesion_dry",
       "must exceed 'cohesion_saturated' = 200"},
      {"cohesion_dry equal to c'", {{"friction_angle_effective", 30}, {"cohesion_dry", 200}}, "cohesion_dry",
       "must exceed"},
      {"zero angle", {{"friction_angle_effective", 0}, {"cohesion_dry", 3000}}, "friction_angle_effective",
       "(0, 90)"},
      {"zero a", {{"inverse_initial_slope", 0}, {"inverse_cohesion_gain", 1e-3}}, "inverse_initial_slope", "must be positive"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    Parameters p = vilar_defaults();
    p.set("friction_coefficient", kMu);
    for (const auto& [key, value] : c.given) p.set(key, value);
    try {
      manager_->make_interface_law("mohr_coulomb_vilar", p);
      ADD_FAILURE() << "expected a ParameterError";
    } catch (const rhizo::ParameterError& e) {
      EXPECT_EQ(e.parameter(), c.key) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.phrase), std::string::npos) << e.what();
    }
  }
  // b = 0 given with a: the linear limit c = c' + s/a, accepted.
  Parameters linear = vilar_defaults();
  linear.set("friction_coefficient", 0.0);
  linear.set("inverse_initial_slope", 2.0);
  linear.set("inverse_cohesion_gain", 0.0);
  const auto law = manager_->make_interface_law("mohr_coulomb_vilar", linear);
  EXPECT_REL(cohesion_at(law, 1.0e4), kCSat + 1.0e4 / 2.0, kTight);
}

// Cohesion onset (rhizo/sdk/MohrCoulombReturn.h): the cohesion
// grows linearly with the contact pressure up to p_c = onset c, so the slip
// limit mu p_N + c_eff goes continuously to 0 as a point opens, with slope
// d(limit)/d(p_N) = mu + c / p_c below p_c.
TEST_F(InterfaceLaws, CohesionOnsetMakesTheSlipLimitContinuous) {
  const double onset = 0.1, p_c = onset * kC;
  for (double p : {0.0, 0.25 * p_c, 0.5 * p_c, p_c, 4.0 * p_c}) {
    Point point(mohr_coulomb(kMu, kC, onset), 1);
    const InterfaceResponse r = point.step(-p / kEpsN, 1.0e-2);  // far beyond the elastic slip: slips
    ASSERT_EQ(r.status, ContactStatus::slip) << p;
    const double c_eff = kC * std::min(1.0, p / p_c);
    EXPECT_NEAR(r.tangential_traction[0], kMu * p + c_eff, kTight * kC) << p;
    if (p < p_c) {
      EXPECT_REL(r.dtT_dgN[0], -(kMu + kC / p_c) * kEpsN, kTight);
    }
  }
}

}  // namespace
