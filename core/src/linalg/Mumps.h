// Private to core/src/linalg: MUMPS (Amestoy et al. 2001), a multifrontal
// sparse LU that factorises dense fronts with BLAS-3, through its C API.
// For 3-D finite-element matrices it is an order of magnitude faster than
// KLU2, which has no supernodes (measured: docs/performance.md §11).
//
// The matrix is given in distributed assembled form (ICNTL(18) = 3): every
// rank passes the entries of its owned rows with 1-based global indices. The
// pattern is fixed for the life of the object (LinearSystem's graph does not
// change), so the analysis (ordering, symbolic factorisation) runs once and
// each factorise() is numeric only. The right-hand side and the solution are
// centralised on rank 0 (ICNTL(20) = ICNTL(21) = 0). With METIS the pivot
// order is METIS's nested dissection (Debian's MUMPS has no METIS or SCOTCH
// built in and would use PORD), and the real workspace S is reused between
// factorisations (WK_USER) instead of being allocated and faulted in anew.
// Two ways to make the LU cheaper and approximate, a preconditioner for GMRES
// rather than a solver (GMRES-based mixed-precision refinement: Amestoy,
// Buttari, Higham, L'Excellent, Mary & Vieuble, "Combining sparse approximate
// factorizations with mixed-precision iterative refinement", ACM Trans. Math.
// Softw., 2023):
// - single precision: the values are rounded to float and factorised by
//   smumps, which halves the memory traffic of the factorisation and of each
//   triangular solve; the residual and GMRES stay in double;
// - block low rank with tolerance eps > 0 (Amestoy et al. 2015, SIAM J. Sci.
//   Comput. 37(3) A1451): the off-diagonal blocks of each front are
//   compressed at accuracy eps, and the solve uses the compressed factors
//   (ICNTL(35) = 2, CNTL(7) = eps).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mpi.h>

namespace rhizo::linalg {

struct MumpsOptions {
  bool single_precision = false;  ///< factorise a float copy (smumps)
  double blr_tolerance = 0.0;     ///< 0: full-rank LU, else the low-rank accuracy eps
};

class Mumps {
public:
  /// `rows`, `cols`: 1-based global indices of this rank's entries, in the
  /// order in which factorise() will receive their values. Collective.
  Mumps(MPI_Comm comm, long long n_global, std::vector<int> rows, std::vector<int> cols, MumpsOptions options = {});
  ~Mumps();
  Mumps(const Mumps&) = delete;
  Mumps& operator=(const Mumps&) = delete;

  /// Numeric LU of the entries `values` (same order as the constructor's
  /// rows/cols). Returns false if the matrix is singular; throws on other
  /// MUMPS errors. Collective.
  bool factorise(const double* values);
  /// Solves with the last factors. `rhs_on_root`: length n_global on rank 0
  /// (ignored elsewhere), overwritten by the solution. Collective.
  void solve(std::vector<double>& rhs_on_root);
  /// Whether the factors are approximate (single precision or block low rank).
  bool approximate() const { return approximate_; }
  /// Of the last factorisation, the same on every rank: the floating-point
  /// operations of the elimination (MUMPS RINFOG(3)) and the entries of the
  /// factors (INFOG(29)). Counts, not timings: the renewal rule of
  /// LinearSolvers.cpp decides on them, so that a run does not depend on
  /// the machine's load.
  double factor_flops() const;
  double factor_entries() const;

  struct Backend;  ///< smumps or dmumps behind one interface (Mumps.cpp)

private:
  std::unique_ptr<Backend> b_;
  bool approximate_ = false;
};

}  // namespace rhizo::linalg
