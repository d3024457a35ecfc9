// MUMPS through its C API (dmumps_c); see Mumps.h. ICNTL/INFOG numbers are
// those of the MUMPS 5.5 users' guide (§5 control parameters, §8 errors).
#include "Mumps.h"

#include <dmumps_c.h>
#ifdef RHIZO_HAVE_METIS
#include <metis.h>
#endif

#include <algorithm>
#include <climits>
#include <mutex>
#include <stdexcept>

namespace rhizo::linalg {

struct Mumps::State {
  DMUMPS_STRUC_C id{};
  std::vector<int> rows, cols;
  std::vector<double> values;
  std::vector<int> pivot_order;  // PERM_IN, 1-based, rank 0 (METIS)
  int rank = 0;
  bool analysed = false;
  bool factorised = false;
  bool holds_workspace = false;
};

namespace {
// Fortran-style 1-based accessors for the control and information arrays.
int& icntl(DMUMPS_STRUC_C& id, int i) { return id.icntl[i - 1]; }
int infog(const DMUMPS_STRUC_C& id, int i) { return id.infog[i - 1]; }

constexpr int kInitialise = -1, kTerminate = -2, kAnalyse = 1, kFactorise = 2, kSolve = 3;
constexpr int kUseHost = 1;     // PAR: rank 0 takes part in the factorisation
constexpr int kUnsymmetric = 0; // SYM: frictional contact makes K unsymmetric

// MUMPS's main real array S (factors and the stack of active fronts) handed
// in as WK_USER, and kept between factorisations and between Mumps objects
// (a contact graph rebuild makes a new one). Left to MUMPS, S is allocated
// afresh at every factorisation, and first touching its pages cost about 16 s
// of a 36 s factorisation at 207k DOFs on this machine (1.5M page faults;
// docs/performance.md §11e). One object holds it at a time; another one
// alive at the same time lets MUMPS allocate its own.
struct Workspace {
  std::mutex m;
  std::unique_ptr<double[]> data;  // default-initialised: pages are touched by MUMPS, not here
  long long size = 0;
  bool taken = false;
};
Workspace& workspace() {
  static Workspace w;
  return w;
}

/// Entries needed for S, from INFO(8) after the analysis (negative: millions).
long long workspace_estimate(const DMUMPS_STRUC_C& id) {
  const long long info8 = id.info[7];
  return info8 >= 0 ? info8 : -info8 * 1000000LL;
}

#ifdef RHIZO_HAVE_METIS
/// Nested-dissection pivot order (METIS_NodeND) of the pattern of A + A^T,
/// gathered on rank 0, as MUMPS's PERM_IN: the 1-based position of each
/// variable in the pivot order (METIS's iperm). METIS compresses the
/// vertices of one node (identical adjacency) itself. Collective; the result
/// is on rank 0, empty elsewhere.
std::vector<int> metis_pivot_order(MPI_Comm comm, int n, const std::vector<int>& rows, const std::vector<int>& cols) {
  int size = 1, rank = 0;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &rank);
  const int local = static_cast<int>(rows.size());
  std::vector<int> counts(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size) + 1, 0);
  MPI_Gather(&local, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  for (int r = 0; r < size; ++r) offsets[static_cast<std::size_t>(r) + 1] = offsets[static_cast<std::size_t>(r)] + counts[static_cast<std::size_t>(r)];
  std::vector<int> all_rows, all_cols;
  if (rank == 0) {
    all_rows.resize(static_cast<std::size_t>(offsets.back()));
    all_cols.resize(all_rows.size());
  }
  MPI_Gatherv(rows.data(), local, MPI_INT, all_rows.data(), counts.data(), offsets.data(), MPI_INT, 0, comm);
  MPI_Gatherv(cols.data(), local, MPI_INT, all_cols.data(), counts.data(), offsets.data(), MPI_INT, 0, comm);
  if (rank != 0) return {};
  // CSR of the symmetrised graph without self-loops (counting sort by row).
  std::vector<idx_t> xadj(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t k = 0; k < all_rows.size(); ++k)
    if (all_rows[k] != all_cols[k]) {
      ++xadj[static_cast<std::size_t>(all_rows[k])];
      ++xadj[static_cast<std::size_t>(all_cols[k])];
    }
  for (int i = 0; i < n; ++i) xadj[static_cast<std::size_t>(i) + 1] += xadj[static_cast<std::size_t>(i)];
  std::vector<idx_t> adjncy(static_cast<std::size_t>(xadj.back()));
  std::vector<idx_t> fill(xadj.begin(), xadj.end() - 1);
  for (std::size_t k = 0; k < all_rows.size(); ++k)
    if (all_rows[k] != all_cols[k]) {
      const int r = all_rows[k] - 1, c = all_cols[k] - 1;
      adjncy[static_cast<std::size_t>(fill[static_cast<std::size_t>(r)]++)] = c;
      adjncy[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = r;
    }
  // Drop the duplicates (an unsymmetric pattern lists most pairs twice).
  std::vector<idx_t> xadj_unique(static_cast<std::size_t>(n) + 1, 0);
  idx_t out = 0;
  for (int i = 0; i < n; ++i) {
    auto begin = adjncy.begin() + xadj[static_cast<std::size_t>(i)], end = adjncy.begin() + xadj[static_cast<std::size_t>(i) + 1];
    std::sort(begin, end);
    const auto last = std::unique(begin, end);
    out = static_cast<idx_t>(std::copy(begin, last, adjncy.begin() + out) - adjncy.begin());
    xadj_unique[static_cast<std::size_t>(i) + 1] = out;
  }
  idx_t nv = n;
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_NUMBERING] = 0;
  std::vector<idx_t> perm(static_cast<std::size_t>(n)), iperm(static_cast<std::size_t>(n));
  if (METIS_NodeND(&nv, xadj_unique.data(), adjncy.data(), nullptr, options, perm.data(), iperm.data()) != METIS_OK)
    return {};  // MUMPS orders itself
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = static_cast<int>(iperm[static_cast<std::size_t>(i)]) + 1;
  return order;
}
#endif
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
#ifdef RHIZO_HAVE_METIS
  // Collective; every rank learns whether rank 0 got an order.
  s_->pivot_order = metis_pivot_order(comm, static_cast<int>(n_global), s_->rows, s_->cols);
  int have_order = s_->rank == 0 && !s_->pivot_order.empty() ? 1 : 0;
  MPI_Bcast(&have_order, 1, MPI_INT, 0, comm);
  if (have_order != 0) {
    icntl(id, 7) = 1;  // the user's pivot order, PERM_IN (on the host)
    if (s_->rank == 0) id.perm_in = s_->pivot_order.data();
  }
#endif
}

Mumps::~Mumps() {
  s_->id.job = kTerminate;
  dmumps_c(&s_->id);
  if (s_->holds_workspace) {
    Workspace& w = workspace();
    const std::lock_guard<std::mutex> lock(w.m);
    w.taken = false;
  }
}

void Mumps::attach_workspace(double growth) {
  DMUMPS_STRUC_C& id = s_->id;
  Workspace& w = workspace();
  const std::lock_guard<std::mutex> lock(w.m);
  if (!s_->holds_workspace) {
    if (w.taken) return;  // another Mumps holds it: MUMPS allocates S itself
    w.taken = true;
    s_->holds_workspace = true;
  }
  const long long need = static_cast<long long>(static_cast<double>(workspace_estimate(id)) * growth);
  if (need > INT_MAX) {  // LWK_USER is a 32-bit count: let MUMPS allocate
    id.wk_user = nullptr;
    id.lwk_user = 0;
    return;
  }
  if (w.size < need) {
    w.data.reset();  // free first: the old and new arrays need not fit together
    w.data.reset(new double[static_cast<std::size_t>(need)]);
    w.size = need;
  }
  id.wk_user = w.data.get();
  id.lwk_user = static_cast<MUMPS_INT>(w.size);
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
  // -15/-17/-20): retry with twice the relaxation (and workspace), a few times.
  double growth = 1.0;
  for (int attempt = 0;; ++attempt) {
    attach_workspace(growth);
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
    growth *= 2;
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
