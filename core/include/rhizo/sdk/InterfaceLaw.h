// Interface law plugin interface (contact point), design §2 kind 2 and §5.
//
// In the local frame of a contact point: normal gap g_N (g_N < 0 is
// penetration), tangential slip increment dg_T over the step (1 component in
// 2-D, 2 in 3-D), the penalties of the scheme, the area the point carries and
// external variables (suction). Out: tractions (tension positive, so a
// compressive contact pressure is t_N < 0... see below), their derivatives,
// the contact status and the new state.
//
// Convention: `normal_pressure` p_N >= 0 is the compressive contact pressure
// (p_N = eps_N <-g_N>), `tangential_traction` t_T is the frictional traction;
// the slave side feels it in the direction that opposes slip (as -t_T, below).
//
// The signs, precisely. t_T is reported as the traction conjugate to the slip
// g_T: the interface's virtual work per unit area is -p_N delta g_N + t_T . delta g_T
// (thesis eq. 2 with t_N = -p_N), so t_T is parallel to the elastic part of
// the slip it resists (from a traction-free stick state, t_T = eps_T dg_T) and
// dtT_dgT = +eps_T I in stick. With the master normal n and the slip
// directions tau_a, the force on the slave side is A (p_N n - t_T,a tau_a),
// which pushes it out of penetration and opposes its slip relative to the
// master; the master side receives the opposite force.
// Derivatives are w.r.t. the inputs of the call (old state fixed):
// dtT_dgT(i, j) = d t_T[i] / d dg_T[j]. Only the leading n_tangential entries
// of slip_increment, tangential_traction, dtT_dgN and dtT_dgT are meaningful;
// a law sets the others to zero.
// A law never knows which scheme calls it (design §2).
//
// The normal response belongs to one side only (issue 15). A surface scheme
// (nts, ntn) measures a gap and the law turns it into a pressure with its own
// normal response. An embedded scheme (line_element) has no gap: the soil
// around the root sets the pressure, and the scheme prescribes it. Then
// `pressure_prescribed` is true, `prescribed_pressure` >= 0 is the contact
// pressure, and `normal_gap` is 0 and means nothing. A law must then report
// normal_pressure = prescribed_pressure with dpN_dgN = 0 and dtT_dgN = 0 (the
// pressure does not depend on the point's motion), treat the point as
// closed, and use that pressure in its slip limit. The interface-law
// contract suite checks this for every registered law.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "rhizo/sdk/State.h"
#include "rhizo/sdk/Status.h"
#include "rhizo/sdk/Tensor.h"

namespace rhizo {

enum class ContactStatus { open = 0, stick = 1, slip = 2 };

struct InterfacePointInput {
  double normal_gap = 0.0;
  Vec2 slip_increment = Vec2::Zero();  ///< only the first n_tangential components are used
  int n_tangential = 1;                ///< 1 in 2-D, 2 in 3-D
  double normal_penalty = 0.0;         ///< eps_N [Pa/m]
  double tangential_penalty = 0.0;     ///< eps_T [Pa/m]
  double area = 0.0;                   ///< tributary area the point carries [m2]
  bool pressure_prescribed = false;    ///< the scheme sets the contact pressure (above)
  double prescribed_pressure = 0.0;    ///< p_N >= 0 when pressure_prescribed [Pa]
  bool force_stick = false;            ///< first phase of the two-phase Newton (design §4)
  double time = 0.0;
  double dt = 0.0;
  std::span<const double> external;    ///< values of external_variables(), same order
};

struct InterfaceResponse {
  double normal_pressure = 0.0;                 ///< p_N >= 0 [Pa]
  Vec2 tangential_traction = Vec2::Zero();      ///< t_T [Pa]
  double dpN_dgN = 0.0;                         ///< dp_N / dg_N
  Vec2 dtT_dgN = Vec2::Zero();                  ///< dt_T / dg_N (through the slip limit)
  Mat2 dtT_dgT = Mat2::Zero();                  ///< dt_T / d(dg_T)
  ContactStatus status = ContactStatus::open;
  /// For a law that integrates explicitly in time (IMPL-EX,
  /// rhizo/sdk/Implex.h): the norm of the difference between the traction
  /// it returns and the implicit return's of the same update [Pa]; 0 for an
  /// implicit law. With solver.time_step.error_tolerance the host keeps the
  /// area-weighted RMS of this over the interface's closed points, relative
  /// to that of their traction (p_N, t_T), near the tolerance, beside
  /// MaterialOutput::explicit_error (docs/theory/loads_and_solution.md,
  /// "Error-controlled steps"). Form it from the slip corrections, so that
  /// it is exactly 0 at a point that sticks in this step and the last.
  double explicit_error = 0.0;
};

class InterfaceLaw {
public:
  virtual ~InterfaceLaw() = default;
  virtual std::vector<StateVariable> state_variables() const { return {}; }
  virtual std::vector<std::string> external_variables() const { return {}; }
  /// The response at one point. With solver.threads > 1 the host calls it
  /// concurrently for different points, so it must not write to anything but
  /// its arguments (no mutable members, no non-const statics).
  virtual Status update(const InterfacePointInput& in, ConstStateView old_state, StateView new_state,
                        InterfaceResponse& out) const = 0;
};

}  // namespace rhizo
