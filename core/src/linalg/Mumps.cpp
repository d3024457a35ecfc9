// MUMPS through its C API (dmumps_c); see Mumps.h. ICNTL/INFOG numbers are
// those of the MUMPS 5.5 users' guide (§5 control parameters, §8 errors).
#include "Mumps.h"

#include <dmumps_c.h>

#include <algorithm>
#include <stdexcept>

namespace rhizo::linalg {

struct Mumps::State {
  DMUMPS_STRUC_C id{};
  std::vector<int> rows, cols;
  std::vector<double> values;
  int rank = 0;
  bool analysed = false;
  bool factorised = false;
};

namespace {
// Fortran-style 1-based accessors for the control and information arrays.
int& icntl(DMUMPS_STRUC_C& id, int i) { return id.icntl[i - 1]; }
int infog(const DMUMPS_STRUC_C& id, int i) { return id.infog[i - 1]; }

constexpr int kInitialise = -1, kTerminate = -2, kAnalyse = 1, kFactorise = 2, kSolve = 3;
constexpr int kUseHost = 1;     // PAR: rank 0 takes part in the factorisation
constexpr int kUnsymmetric = 0; // SYM: frictional contact makes K unsymmetric
}  // namespace

Mumps::Mumps(MPI_Comm comm, long long n_global, std::vector<int> rows, std::vector<int> cols)
    : s_(std::make_unique<State>()) {
  if (rows.size() != cols.size()) throw std::invalid_argument("rhizo::Mumps: rows and cols differ in length");
  MPI_Comm_rank(comm, &s_->rank);
  DMUMPS_STRUC_C& id = s_->id;
  id.comm_fortran = static_cast<MUMPS_INT>(MPI_Comm_c2f(comm));
  id.par = kUseHost;
  id.sym = kUnsymmetric;
  id.job = kInitialise;
  dmumps_c(&id);
  if (infog(id, 1) < 0) throw std::runtime_error("rhizo::Mumps: initialisation failed, INFOG(1) = " +
                                                 std::to_string(infog(id, 1)));
  icntl(id, 1) = -1;  // no error, diagnostic or global output: rhizo reports failures itself
  icntl(id, 2) = -1;
  icntl(id, 3) = -1;
  icntl(id, 4) = 0;
  icntl(id, 7) = 7;    // sequential ordering: MUMPS chooses (METIS or SCOTCH nested dissection, AMD)
  icntl(id, 14) = 40;  // working-space relaxation, % over the analysis estimate (default 20)
  icntl(id, 18) = 3;   // distributed assembled matrix
  icntl(id, 20) = 0;   // dense centralised rhs
  icntl(id, 21) = 0;   // centralised solution
  s_->rows = std::move(rows);
  s_->cols = std::move(cols);
  s_->values.assign(s_->rows.size(), 0.0);
  id.n = static_cast<MUMPS_INT>(n_global);
  id.nnz_loc = static_cast<MUMPS_INT8>(s_->rows.size());
  id.irn_loc = s_->rows.data();
  id.jcn_loc = s_->cols.data();
  id.a_loc = s_->values.data();
}

Mumps::~Mumps() {
  s_->id.job = kTerminate;
  dmumps_c(&s_->id);
}

void Mumps::run(int job, const std::string& what) {
  DMUMPS_STRUC_C& id = s_->id;
  id.job = job;
  dmumps_c(&id);
  if (infog(id, 1) < 0)
    throw std::runtime_error("rhizo::Mumps: " + what + " failed, INFOG(1) = " + std::to_string(infog(id, 1)) +
                             ", INFOG(2) = " + std::to_string(infog(id, 2)));
}

bool Mumps::factorise(const double* values) {
  std::copy(values, values + s_->values.size(), s_->values.begin());
  if (!s_->analysed) {
    run(kAnalyse, "analysis");
    s_->analysed = true;
  }
  DMUMPS_STRUC_C& id = s_->id;
  // Delayed pivots can outgrow the analysis estimate (INFOG(1) = -8/-9/-14/
  // -15/-17/-20): retry with twice the relaxation, a few times.
  for (int attempt = 0;; ++attempt) {
    id.job = kFactorise;
    dmumps_c(&id);
    const int error = infog(id, 1);
    if (error >= 0) break;
    s_->factorised = false;
    if (error == -10) return false;  // numerically singular
    const bool space = error == -8 || error == -9 || error == -14 || error == -15 || error == -17 || error == -20;
    if (!space || attempt == 4)
      throw std::runtime_error("rhizo::Mumps: factorisation failed, INFOG(1) = " + std::to_string(error) +
                               ", INFOG(2) = " + std::to_string(infog(id, 2)));
    icntl(id, 14) *= 2;
  }
  s_->factorised = true;
  return true;
}

void Mumps::solve(std::vector<double>& rhs_on_root) {
  if (!s_->factorised) throw std::logic_error("rhizo::Mumps::solve: no factors (factorise() failed or not called)");
  DMUMPS_STRUC_C& id = s_->id;
  if (s_->rank == 0) {
    if (static_cast<long long>(rhs_on_root.size()) != id.n)
      throw std::invalid_argument("rhizo::Mumps::solve: rhs length differs from n");
    id.rhs = rhs_on_root.data();
    id.nrhs = 1;
    id.lrhs = id.n;
  }
  run(kSolve, "solve");
}

}  // namespace rhizo::linalg
