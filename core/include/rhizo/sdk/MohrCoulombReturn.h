// rhizo/sdk/MohrCoulombReturn.h (installed: the SDK's Mohr-Coulomb interface return, for any law)
//
// The Mohr-Coulomb contact-point update shared by `mohr_coulomb` and
// `mohr_coulomb_vilar` (they differ only in where the cohesion c comes from),
// installed for any law that changes only the cohesion or the friction.
//
// Penalty-regularised Mohr-Coulomb friction with cohesion (thesis eqs. 8-12,
// design §5; the elasto-plastic analogy of Wriggers 2006, ch. 5):
//   normal     p_N = eps_N <-g_N>                        (g_N < 0: penetration)
//              or p_N = the scheme's prescribed pressure (an embedded root;
//              rhizo/sdk/InterfaceLaw.h): always closed, dp_N/dg_N = 0
//   trial      t_T^tr = t_T^n + eps_T dg_T               (t_T^n from the old state)
//   yield      f = |t_T^tr| - (mu p_N + c_eff)           (thesis eq. 8)
//   cohesion   c_eff = c min(1, p_N / p_c),  p_c = onset c  (see "Cohesion onset")
//   stick      f <= 0:  t_T = t_T^tr,  g_T^slip unchanged                (eqs. 9, 11)
//   slip       f > 0:   t_T = (mu p_N + c) n,  n = t_T^tr / |t_T^tr|    (eq. 10)
//                       g_T^slip += dgamma n,  dgamma = f / eps_T        (eq. 12)
// Since f > 0 needs |t_T^tr| > mu p_N + c >= 0, n is always defined in slip.
//
// Consistent tangent (derivatives w.r.t. the inputs of this call, the old
// state fixed):
//   contact  dp_N/dg_N = -eps_N   (0 with a prescribed pressure, and so dt_T/dg_N)
//   stick    dt_T/dg_N = 0,                    dt_T/d(dg_T) = eps_T I
//   slip     dt_T/dg_N = -(mu + dc_eff/dp_N) eps_N n   (through p_N),
//            dt_T/d(dg_T) = (mu p_N + c) / |t_T^tr| eps_T (I - n n^T)
//            (in 2-D, n_tangential = 1, I - n n^T = 0: a sliding point has no
//            tangential stiffness, only the coupling to g_N).
//   open     all zero.
//
// Sign conventions (rhizo/sdk/InterfaceLaw.h): p_N >= 0 is the compressive
// contact pressure; t_T is the tangential traction conjugate to the slip g_T,
// parallel to the elastic part of the slip it resists; the slave side feels
// -t_T (opposing its slip relative to the master), the master side +t_T.
//
// Contact is g_N <= 0: touching (g_N = 0) is contact, with zero pressure but
// the normal stiffness eps_N and the cohesion, so that bodies resting on each
// other are solvable from the first iteration (issue 4). An open gap
// (g_N > 0) carries no traction of any kind:
// no tension, and no cohesion (cohesion acts only while the point is in
// contact). Opening releases the tangential spring: the stored traction is
// reset to zero, so a point that re-closes starts in stick from zero traction.
// The plastic slip and the accumulated slip record frictional sliding only and
// are kept unchanged while the gap is open.
//
// Cohesion onset. With c_eff = c for any p_N >= 0 the slip limit jumps from
// c to 0 when a point opens, so a point at g_N = 0 under shear has no
// equilibrium Newton can find (the residual is discontinuous in u; seen on a
// pull-out from an elastic soil, where the pressure near the free surface
// falls to zero while the interface slips). The cohesion is therefore
// mobilised linearly with the contact pressure up to p_c = onset * c, and in
// full above it: the limit mu p_N + c_eff is then continuous in g_N. onset = 0
// is the discontinuous law of the thesis.
// Below p_c the ramp acts as Coulomb friction with mu + 1/onset (10.45 at the
// default), which Newton cannot follow where c is much larger than the
// pressure along a whole interface (docs/theory/contact.md, "Where the onset
// fails"). The alternative, `release` = k > 0 (opt-in, with onset 0): every
// closed point carries the full cohesion, and an opening point keeps an
// adhesive cohesion c (1 - g_N / g_c) over a short gap g_c = k c / eps_N,
// with no normal traction; beyond g_c it is open. The limit is continuous in
// g_N, and its slope c / g_c = eps_N / k couples the tangential traction to
// the gap as a friction coefficient 1/k would in contact.
//
// force_stick (the host's first Newton phase, design §4): a point in contact
// returns the stick response whatever f is; an open point stays open.
//
// State, per point (host-owned, double-buffered; 5 doubles):
//   tangential_traction (2)  t_T at the end of the step, local frame
//   plastic_slip        (2)  g_T^slip, the slip vector accumulated by eq. 12
//   accumulated_slip    (1)  sum of dgamma, the length of the frictional slip path
// In 2-D (n_tangential = 1) the second component of each vector stays zero.
// The law takes t_T^n as stored: keeping the local frame consistent from step
// to step is the scheme's and the host's business.
//
// The law does not use the area (tractions are stresses; the host multiplies
// by the area), nor time or dt (rate-independent).
//
// Inputs outside the domain (non-finite values, negative penalties,
// n_tangential not 1 or 2, state arrays too short) and results that overflow
// return Status::inadmissible with zero tractions and tangents and the old
// state copied to the new one, so no NaN reaches the host.
#pragma once

#include <cmath>
#include <vector>

#include "rhizo/sdk/Implex.h"
#include "rhizo/sdk/InterfaceLaw.h"
#include "rhizo/sdk/Parameters.h"
#include "rhizo/sdk/State.h"
#include "rhizo/sdk/Status.h"
#include "rhizo/sdk/Tensor.h"

namespace rhizo::mohr_coulomb {

// Offsets into the state of one point (see state_variables()).
constexpr int kTraction = 0;
constexpr int kPlasticSlip = 2;
constexpr int kAccumulatedSlip = 4;
constexpr int kStateSize = 5;

inline std::vector<StateVariable> state_variables() {
  return {
      {"tangential_traction", 2,
       "tangential traction t_T at the end of the step, local frame [Pa] (2-D: second entry 0); "
       "reset to 0 when the gap opens"},
      {"plastic_slip", 2, "plastic (frictional) slip vector g_T^slip, thesis eq. 12 [m] (2-D: second entry 0)"},
      {"accumulated_slip", 1, "length of the frictional slip path, sum of |dg_T^slip| [m]"},
  };
}

namespace detail {

inline bool all_finite(ConstStateView v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[static_cast<std::size_t>(i)])) return false;
  return true;
}

/// Zero response, old state carried over (when the old state is usable).
inline Status reject(ConstStateView old_state, StateView new_state, InterfaceResponse& out) {
  out = InterfaceResponse{};
  if (old_state.size() >= static_cast<std::size_t>(kStateSize) &&
      new_state.size() >= static_cast<std::size_t>(kStateSize)) {
    for (int i = 0; i < kStateSize; ++i) {
      const double v = old_state[static_cast<std::size_t>(i)];
      new_state[static_cast<std::size_t>(i)] = std::isfinite(v) ? v : 0.0;
    }
  }
  return Status::inadmissible;
}

}  // namespace detail

/// The two keys that regularise the cohesion at opening, shared by both laws:
/// cohesion_onset (the pressure ramp) and cohesion_release (the adhesive gap).
inline ParameterSchema& cohesion_regularisation(ParameterSchema& schema) {
  return schema
      .optional("cohesion_onset", 0.1,
                "the cohesion is mobilised linearly with the contact pressure up to p_N = cohesion_onset x "
                "cohesion, in full above it, so the slip limit is continuous when a point opens; 0 gives the "
                "discontinuous law. Below it the limit acts as friction mu + 1/cohesion_onset: where the cohesion "
                "is much larger than the pressure, use cohesion_onset 0 with cohesion_release",
                Range::closed(0.0, 1.0), "-")
      .optional("cohesion_release", 0.0,
                "k: an opening point keeps the cohesion c (1 - g_N / g_c) over the gap g_c = k c / eps_N, with no "
                "normal traction, so the slip limit is continuous at opening while every closed point carries "
                "the full cohesion (use it with cohesion_onset 0); 0: none",
                Range::at_least(0.0), "-");
}

/// `integration: implicit | implex`, shared by both laws (implex below).
inline ParameterSchema& integration_choice(ParameterSchema& schema) {
  return schema.choice("integration", "implicit", {"implicit", "implex"},
                       "implicit: the return's traction; implex: the trial traction minus the last step's slip "
                       "correction times min(1, dt / dt_last) (Oliver, Huespe & Cante 2008), while the return "
                       "updates the state: no stick/slip active set for Newton, a first-order error in dt");
}

/// The state that `integration: implex` adds after the return's kStateSize values.
constexpr int kImplexCorrection = kStateSize;  // 2: t_trial - t_T of the last step, local frame
constexpr int kImplexDt = kStateSize + 2;      // 1: its dt
inline std::vector<StateVariable> with_implex_state(std::vector<StateVariable> v) {
  v.push_back({"implex_correction", 2, "slip correction of the last step, t_trial - t_T, local frame [Pa]"});
  v.push_back({"implex_dt", 1, "time increment of the last step [s]"});
  return v;
}

/// IMPL-EX of the return (Oliver, Huespe & Cante 2008, Comput. Methods Appl.
/// Mech. Engrg. 197:1865, their contact/friction case; rhizo/sdk/Implex.h):
/// after update() has returned ok, a point in contact carries, instead of
/// the returned traction, the explicit one
///   t~ = t_trial - rho c_n,   c_n = t_trial,n - t_T,n,   rho = min(1, dt / dt_n),
/// with dt~/d(dg_T) = eps_T I and dt~/dg_N = 0: the slip correction of the
/// last step, extrapolated. The state keeps the return's traction, slip and
/// status, and this step's correction. An open point stays open (zero
/// traction, zero correction). The explicit error is |t~ - t_T| =
/// |c_{n+1} - rho c_n| (InterfaceResponse::explicit_error).
inline void implex(const InterfacePointInput& in, ConstStateView old_state, StateView new_state,
                   InterfaceResponse& out) {
  const auto at = [](int i) { return static_cast<std::size_t>(i); };
  const double rho = implex::ratio(in.dt, old_state[at(kImplexDt)]);
  new_state[at(kImplexDt)] = in.dt;
  new_state[at(kImplexCorrection)] = new_state[at(kImplexCorrection + 1)] = 0.0;
  if (out.status == ContactStatus::open) return;
  const int n = in.n_tangential;
  const Vec2 t_old(old_state[at(kTraction)], n == 1 ? 0.0 : old_state[at(kTraction + 1)]);
  const Vec2 dg = n == 1 ? Vec2(in.slip_increment[0], 0.0) : in.slip_increment;
  const Vec2 t_trial = t_old + in.tangential_penalty * dg;
  const Vec2 correction = t_trial - out.tangential_traction;
  const Vec2 correction_old(old_state[at(kImplexCorrection)], n == 1 ? 0.0 : old_state[at(kImplexCorrection + 1)]);
  new_state[at(kImplexCorrection)] = correction[0];
  new_state[at(kImplexCorrection + 1)] = correction[1];
  out.tangential_traction = t_trial - rho * correction_old;
  // |t~ - t_T| = |c_{n+1} - rho c_n|: exactly 0 at a point that sticks in
  // this step and the last (InterfaceResponse::explicit_error).
  out.explicit_error = (correction - rho * correction_old).norm();
  out.dtT_dgN.setZero();
  out.dtT_dgT.setZero();
  for (int i = 0; i < n; ++i) out.dtT_dgT(i, i) = in.tangential_penalty;
}

/// The return mapping above with friction coefficient `mu`, the cohesion
/// `cohesion` in force at this update (both >= 0), the cohesion onset ratio
/// `onset` >= 0 (p_c = onset * cohesion) and the cohesion release `release`
/// >= 0 (g_c = release * cohesion / eps_N; 0: none).
inline Status update(const InterfacePointInput& in, double mu, double cohesion, double onset, double release,
                     ConstStateView old_state, StateView new_state, InterfaceResponse& out) {
  using detail::reject;
  const int n = in.n_tangential;
  if (old_state.size() < static_cast<std::size_t>(kStateSize) ||
      new_state.size() < static_cast<std::size_t>(kStateSize) || (n != 1 && n != 2))
    return reject(old_state, new_state, out);

  const double g_N = in.normal_gap, eps_N = in.normal_penalty, eps_T = in.tangential_penalty;
  // A prescribed pressure (an embedded scheme, InterfaceLaw.h) replaces the
  // penalty's eps_N <-g_N>: the point is closed and p_N does not depend on
  // its motion.
  const bool prescribed = in.pressure_prescribed;
  if (prescribed && !(std::isfinite(in.prescribed_pressure) && in.prescribed_pressure >= 0.0))
    return reject(old_state, new_state, out);
  const Vec2 dg = n == 1 ? Vec2(in.slip_increment[0], 0.0) : in.slip_increment;
  if (!std::isfinite(g_N) || !dg.allFinite() || !(eps_N >= 0.0) || !(eps_T >= 0.0) || !std::isfinite(eps_N) ||
      !std::isfinite(eps_T) || !(mu >= 0.0) || !(cohesion >= 0.0) || !std::isfinite(mu) ||
      !std::isfinite(cohesion) || !(onset >= 0.0) || !std::isfinite(onset) || !(release >= 0.0) ||
      !std::isfinite(release) ||
      !detail::all_finite(old_state, kStateSize))
    return reject(old_state, new_state, out);

  const auto at = [](int i) { return static_cast<std::size_t>(i); };
  const Vec2 t_old(old_state[at(kTraction)], n == 1 ? 0.0 : old_state[at(kTraction + 1)]);
  for (int i = 0; i < kStateSize; ++i) new_state[at(i)] = old_state[at(i)];
  if (n == 1) {  // keep the unused components zero
    new_state[at(kTraction + 1)] = 0.0;
    new_state[at(kPlasticSlip + 1)] = 0.0;
  }
  out = InterfaceResponse{};

  // Open gap: no tension, no cohesion, the tangential spring is released.
  // The adhesive zone of an opening point (release > 0): 0 < g_N < g_c.
  const double g_c = release > 0.0 && eps_N > 0.0 ? release * cohesion / eps_N : 0.0;
  const bool adhesive = !prescribed && g_N > 0.0 && g_N < g_c;
  if (!prescribed && !(g_N <= 0.0) && !adhesive) {
    new_state[at(kTraction)] = 0.0;
    new_state[at(kTraction + 1)] = 0.0;
    out.status = ContactStatus::open;
    return Status::ok;
  }

  // Contact.
  const double p_N = prescribed ? in.prescribed_pressure : adhesive ? 0.0 : -eps_N * g_N;
  const double dp_dg = prescribed || adhesive ? 0.0 : -eps_N;
  const Vec2 t_trial = t_old + eps_T * dg;
  // Slip limit mu p_N + c_eff and its slope d(limit)/d(g_N); in the adhesive
  // zone c (1 - g_N / g_c).
  const double p_c = onset * cohesion;
  const bool ramp = !adhesive && p_N < p_c;
  const double limit = adhesive ? cohesion * (1.0 - g_N / g_c)
                                : mu * p_N + (ramp ? cohesion * p_N / p_c : cohesion);
  const double dlimit_dg = adhesive ? -cohesion / g_c : (mu + (ramp ? cohesion / p_c : 0.0)) * dp_dg;
  const double norm = n == 1 ? std::abs(t_trial[0]) : std::hypot(t_trial[0], t_trial[1]);
  if (!std::isfinite(p_N) || !t_trial.allFinite() || !std::isfinite(limit) || !std::isfinite(norm) ||
      !std::isfinite(mu * eps_N))
    return reject(old_state, new_state, out);

  out.normal_pressure = p_N;
  out.dpN_dgN = dp_dg;
  const double f = norm - limit;  // thesis eq. 8
  if (in.force_stick || f <= 0.0) {
    // Stick (eqs. 9, 11).
    out.tangential_traction = t_trial;
    for (int i = 0; i < n; ++i) out.dtT_dgT(i, i) = eps_T;
    out.status = ContactStatus::stick;
    new_state[at(kTraction)] = t_trial[0];
    new_state[at(kTraction + 1)] = t_trial[1];
    return Status::ok;
  }

  // Slip: radial return onto |t_T| = mu p_N + c (eqs. 10, 12).
  const Vec2 dir = t_trial / norm;
  const double ratio = limit / norm;  // in [0, 1)
  out.tangential_traction = limit * dir;
  out.dtT_dgN = dlimit_dg * dir;
  if (n == 2) out.dtT_dgT = ratio * eps_T * (Mat2::Identity() - dir * dir.transpose());
  out.status = ContactStatus::slip;
  // With eps_T = 0 there is no elastic spring to measure the slip by: the
  // traction is still returned onto the limit, the slip bookkeeping stays.
  const double dgamma = eps_T > 0.0 ? f / eps_T : 0.0;
  new_state[at(kTraction)] = out.tangential_traction[0];
  new_state[at(kTraction + 1)] = out.tangential_traction[1];
  new_state[at(kPlasticSlip)] += dgamma * dir[0];
  new_state[at(kPlasticSlip + 1)] += dgamma * dir[1];
  new_state[at(kAccumulatedSlip)] += dgamma;
  if (!std::isfinite(new_state[at(kPlasticSlip)]) || !std::isfinite(new_state[at(kPlasticSlip + 1)]) ||
      !std::isfinite(new_state[at(kAccumulatedSlip)]) || !out.dtT_dgT.allFinite())
    return reject(old_state, new_state, out);
  return Status::ok;
}

}  // namespace rhizo::mohr_coulomb
