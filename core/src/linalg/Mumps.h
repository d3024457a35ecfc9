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
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mpi.h>

namespace rhizo::linalg {

class Mumps {
public:
  /// `rows`, `cols`: 1-based global indices of this rank's entries, in the
  /// order in which factorise() will receive their values. Collective.
  Mumps(MPI_Comm comm, long long n_global, std::vector<int> rows, std::vector<int> cols);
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

private:
  struct State;
  std::unique_ptr<State> s_;
  void run(int job, const std::string& what);
  /// Points MUMPS at the shared workspace, at least `growth` x INFO(8).
  void attach_workspace(double growth);
};

}  // namespace rhizo::linalg
