// The `solver:` section's schemas and the settings they give.
#include "rhizo/solver/SolverSettings.h"

#include <cmath>

namespace rhizo {

const ParameterSchema& newton_schema() {
  static const ParameterSchema schema =
      ParameterSchema("Newton's method per increment (docs/theory/loads_and_solution.md)")
          .optional("relative_tolerance", 1e-8,
                    "converged when |R| <= relative_tolerance x the force scale (the largest first |R| of any "
                    "increment so far in the run), after at least one iteration",
                    Range::open(0, 1), "-")
          .optional("absolute_tolerance", 1e-10, "or when |R| <= absolute_tolerance", Range::at_least(0), "N")
          .optional_integer("max_iterations", 25, "Newton iterations per attempt, before the increment is cut back",
                            Range::closed(1, 1000))
          .optional_flag("line_search", true,
                         "safeguarded step: halve the Newton correction, up to 5 times, while the trial state is "
                         "inadmissible (e.g. det F <= 0) or its residual is not finite")
          .optional("displacement_tolerance", 1e-10,
                    "or when max|du| <= displacement_tolerance x max|u| (or <= 1e-13 x the mesh's "
                    "bounding-box diagonal): the correction is at the solution's round-off",
                    Range::open(0, 1), "-")
          .optional_integer("stick_iterations", 8,
                            "contact only: iteration budget of the stick phase of the two-phase contact iteration "
                            "(every closed point sticks), a predictor for the slip phase; it also stops when its "
                            "residual grows; past the budget the slip phase starts from the start of the increment; "
                            "0 skips it",
                            Range::closed(0, 1000))
          .choice("forcing", "auto", {"auto", "fixed", "eisenstat_walker"},
                  "relative tolerance of the iterative linear solves (Krylov, and GMRES on reused factors; "
                  "direct solves are exact either way): fixed = solver.linear.tolerance at every iteration; "
                  "eisenstat_walker = an inexact Newton, loose far from the solution, tight near it (Eisenstat & "
                  "Walker 1996); auto = "
                  "eisenstat_walker in 3-D, where the solves are iterative and it about halves their cost "
                  "(docs/performance.md §11e), fixed in 2-D, where they are direct and exact");
  return schema;
}

NewtonSettings newton_settings(const Parameters& p, int dim) {
  NewtonSettings s;
  s.relative_tolerance = p.real("relative_tolerance");
  s.absolute_tolerance = p.real("absolute_tolerance");
  s.max_iterations = p.integer("max_iterations");
  s.line_search = p.flag("line_search");
  s.displacement_tolerance = p.real("displacement_tolerance");
  s.stick_iterations = p.integer("stick_iterations");
  s.forcing = p.text("forcing");
  if (s.forcing == "auto") s.forcing = dim == 3 ? "eisenstat_walker" : "fixed";
  return s;
}

const ParameterSchema& linear_solver_schema() {
  static const ParameterSchema schema =
      ParameterSchema("The linear solve of each Newton iteration (docs/performance.md)")
          .choice("type", "auto", {"auto", "direct", "gmres", "cg"},
                  "auto: direct or gmres, by a measured cost model (see direct_threshold)")
          .choice("preconditioner", "auto", {"auto", "ilut", "riluk", "schwarz", "relaxation", "amg", "none"},
                  "of gmres and cg; amg: smoothed-aggregation multigrid (MueLu) with the rigid-body modes as "
                  "near-null space; auto = amg in 3-D (its Krylov iterations do not grow with the mesh: 15 at 1M "
                  "DOFs against 169 for riluk, docs/performance.md §19), else ilut. ilut becomes Schwarz(ILUT) on "
                  "more than one rank under type auto; cg takes riluk for ilut")
          .optional_flag("amg_reuse_transfers", true,
                         "amg: later setups on a graph keep the first one's prolongator and restriction (they then "
                         "cost about 60 % of a full one at 1M DOFs, docs/performance.md §19)")
          .optional("tolerance", 1e-10, "relative residual of the Krylov solves", Range::open(0, 1), "-")
          .optional_integer("max_iterations", 1000, "Krylov iterations", Range::closed(1, 1e6))
          .optional_integer("restart", 50, "GMRES restart length", Range::closed(1, 1e4))
          .optional("ilut_fill", 2.0, "ILUT level of fill", Range::at_least(1.0), "-")
          .optional("ilut_drop", 1e-6, "ILUT drop tolerance", Range::at_least(0.0), "-")
          .optional_integer("riluk_level", 1, "RILUK level of fill", Range::closed(0, 10))
          .optional_integer("schwarz_overlap", 1, "additive Schwarz overlap", Range::closed(0, 10))
          .choice("direct_solver", "mumps", {"mumps", "klu2"},
                  "mumps (multifrontal) or klu2 (no supernodes: slow past a few 10k DOFs in 3-D)")
          .choice("reuse_factors", "auto", {"auto", "true", "false"},
                  "MUMPS: keep an earlier LU and solve by GMRES preconditioned with it, factorising afresh past "
                  "reuse_max_iterations. auto = true in 3-D, where a factorisation is dear; false in 2-D, where "
                  "MUMPS refactorises faster than GMRES iterates on old factors")
          .optional_integer("reuse_max_iterations", 20, "GMRES iterations on reused factors before a fresh one",
                            Range::closed(1, 1000))
          .choice("factor_precision", "auto", {"auto", "double", "single"},
                  "MUMPS: the precision of the LU; single factors precondition GMRES. auto = single with "
                  "reuse_factors (on the 3-D pull-out they halve the factorisations and the GMRES time, "
                  "docs/performance.md §11g), else double")
          .optional("blr_tolerance", 0.0, "MUMPS block low-rank accuracy; 0 is full rank", Range::closed(0.0, 0.1),
                    "-")
          .optional_auto("direct_threshold",
                         "auto chooses the direct solver below this many global DOFs. auto = mumps: whichever of "
                         "the direct solver and gmres a cost model, fitted to measurements, predicts cheaper per "
                         "Newton iteration and, for the direct one, fits in half the memory; it changes its choice "
                         "once if the solves' Krylov iterations or reused-factor GMRES iterations show the other "
                         "cheaper (docs/theory/loads_and_solution.md, docs/performance.md §22). klu2: 25000 (2-D) "
                         "or 5000 (3-D)",
                         Range::at_least(0), "DOFs");
  return schema;
}

LinearSolverSettings linear_solver_settings(const Parameters& p, int dim) {
  LinearSolverSettings s;
  s.type = p.text("type");
  s.preconditioner = p.text("preconditioner");
  s.tolerance = p.real("tolerance");
  s.max_iterations = p.integer("max_iterations");
  s.restart = p.integer("restart");
  s.ilut_fill = p.real("ilut_fill");
  s.ilut_drop = p.real("ilut_drop");
  s.riluk_level = p.integer("riluk_level");
  s.schwarz_overlap = p.integer("schwarz_overlap");
  s.amg_reuse_transfers = p.flag("amg_reuse_transfers");
  s.direct_solver = p.text("direct_solver");
  const std::string reuse = p.text("reuse_factors");
  s.reuse_factors = reuse == "auto" ? dim == 3 : reuse == "true";
  s.reuse_max_iterations = p.integer("reuse_max_iterations");
  const std::string precision = p.text("factor_precision");
  s.factor_precision = precision != "auto" ? precision : s.reuse_factors ? "single" : "double";
  s.blr_tolerance = p.real("blr_tolerance");
  s.direct_threshold = p.given("direct_threshold") ? std::llround(p.real("direct_threshold")) : -1;
  return s;
}

const ParameterSchema& time_step_schema() {
  static const ParameterSchema schema =
      ParameterSchema("Increment control (docs/theory/loads_and_solution.md)")
          .optional("cutback", 0.5, "after a failed attempt, dt <- cutback x dt", Range::open(0, 1), "-")
          .optional("growth", 1.5,
                    "after a converged increment of at most target_iterations Newton iterations, dt <- "
                    "min(growth x dt, dt_max); after one of at most half as many, dt <- min(growth^2 x dt, dt_max)",
                    Range::at_least(1.0), "-")
          .optional_integer("target_iterations", 8,
                            "an increment of at most this many Newton iterations lets dt grow (see growth)",
                            Range::closed(1, 1000))
          .choice("extrapolation", "linear", {"linear", "none"},
                  "Newton's initial guess: linear extrapolates the previous increment of the same step to the "
                  "new time, u0 = u_n + (dt / dt_n)(u_n - u_n-1) (as Abaqus/Standard); none starts from u_n, the "
                  "last converged state")
          .optional("error_tolerance", 0.0,
                    "for materials and interface laws integrated explicitly (integration: implex): after a "
                    "converged increment dt is also limited to 0.9 tol / e times the increment's (shortened at "
                    "most fivefold per increment, never below dt_min), e the largest of the solids' "
                    "volume-weighted and each interface's area-weighted RMS explicit error relative to the "
                    "stress or traction (the solids' over the points that report an error, each interface's over "
                    "its closed points); 0: off "
                    "(docs/theory/loads_and_solution.md, \"Error-controlled steps\")",
                    Range::at_least(0.0), "-");
  return schema;
}

TimeStepSettings time_step_settings(const Parameters& p) {
  TimeStepSettings s;
  s.cutback = p.real("cutback");
  s.growth = p.real("growth");
  s.target_iterations = p.integer("target_iterations");
  s.extrapolation = p.text("extrapolation");
  s.error_tolerance = p.real("error_tolerance");
  return s;
}

}  // namespace rhizo
