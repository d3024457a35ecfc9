// MUMPS through its C API (dmumps_c, smumps_c); see Mumps.h. ICNTL/INFOG
// numbers are those of the MUMPS 5.5 users' guide (§5 control parameters,
// §8 errors).
#include "Mumps.h"

#include <dmumps_c.h>
#include <smumps_c.h>
#ifdef RHIZO_HAVE_METIS
#include <metis.h>
#endif

#include <algorithm>
#include <climits>
#include <mutex>
#include <stdexcept>
#include <type_traits>

namespace rhizo::linalg {

/// What Mumps needs of either precision.
struct Mumps::Backend {
  virtual ~Backend() = default;
  virtual bool factorise(const double* values) = 0;
  virtual void solve(std::vector<double>& rhs_on_root) = 0;
  virtual double factor_flops() const = 0;
  virtual double factor_entries() const = 0;
};

namespace {
// The two precisions' C structures and entry points.
template <class Real> struct Api;
template <> struct Api<double> {
  using Struc = DMUMPS_STRUC_C;
  static void call(Struc* id) { dmumps_c(id); }
};
template <> struct Api<float> {
  using Struc = SMUMPS_STRUC_C;
  static void call(Struc* id) { smumps_c(id); }
};

// Fortran-style 1-based accessors for the control and information arrays.
template <class Struc> int& icntl(Struc& id, int i) { return id.icntl[i - 1]; }
template <class Struc> int infog(const Struc& id, int i) { return id.infog[i - 1]; }

constexpr int kInitialise = -1, kTerminate = -2, kAnalyse = 1, kFactorise = 2, kSolve = 3;
constexpr int kUseHost = 1;     // PAR: rank 0 takes part in the factorisation
constexpr int kUnsymmetric = 0; // SYM: frictional contact makes K unsymmetric

// MUMPS's main real array S (factors and the stack of active fronts) handed
// in as WK_USER, and kept between factorisations and between Mumps objects
// (a contact graph rebuild makes a new one). Left to MUMPS, S is allocated
// afresh at every factorisation, and first touching its pages took almost
// half of a factorisation at 207k DOFs (page faults; measured in
// docs/performance.md §11e). One object holds it at a time; another one
// alive at the same time lets MUMPS allocate its own.
struct Workspace {
  std::mutex m;
  std::unique_ptr<double[]> data;  // default-initialised: pages are touched by MUMPS, not here
  long long size = 0;              // in doubles; a float S of 2 x size entries fits too
  bool taken = false;
};
Workspace& workspace() {
  static Workspace w;
  return w;
}

/// Entries needed for S, from INFO(8) after the analysis (negative: millions).
template <class Struc> long long workspace_estimate(const Struc& id) {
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
/// One precision's MUMPS instance: the C structure, this rank's entries and
/// their values in that precision.
template <class Real>
struct Instance final : Mumps::Backend {
  typename Api<Real>::Struc id{};
  std::vector<int> rows, cols;
  std::vector<Real> values;
  std::vector<Real> rhs;          // the right-hand side in Real (rank 0)
  std::vector<int> pivot_order;   // PERM_IN, 1-based, rank 0 (METIS)
  int rank = 0;
  bool analysed = false;
  bool factorised = false;
  bool holds_workspace = false;

  Instance(MPI_Comm comm, long long n_global, std::vector<int> r, std::vector<int> c, double blr_tolerance)
      : rows(std::move(r)), cols(std::move(c)) {
    if (rows.size() != cols.size()) throw std::invalid_argument("rhizo::Mumps: rows and cols differ in length");
    MPI_Comm_rank(comm, &rank);
    id.comm_fortran = static_cast<MUMPS_INT>(MPI_Comm_c2f(comm));
    id.par = kUseHost;
    id.sym = kUnsymmetric;
    id.job = kInitialise;
    Api<Real>::call(&id);
    if (infog(id, 1) < 0)
      throw std::runtime_error("rhizo::Mumps: initialisation failed, INFOG(1) = " + std::to_string(infog(id, 1)));
    icntl(id, 1) = -1;  // no error, diagnostic or global output: rhizo reports failures itself
    icntl(id, 2) = -1;
    icntl(id, 3) = -1;
    icntl(id, 4) = 0;
    icntl(id, 7) = 7;    // sequential ordering: MUMPS chooses (METIS or SCOTCH nested dissection, AMD)
    icntl(id, 14) = 40;  // working-space relaxation, % over the analysis estimate (default 20)
    icntl(id, 18) = 3;   // distributed assembled matrix
    icntl(id, 20) = 0;   // dense centralised rhs
    icntl(id, 21) = 0;   // centralised solution
    if (blr_tolerance > 0.0) {
      icntl(id, 35) = 2;                             // BLR in the factorisation and in the solve
      id.cntl[6] = static_cast<Real>(blr_tolerance);  // CNTL(7): the low-rank dropping tolerance eps
    }
    values.assign(rows.size(), Real(0));
    id.n = static_cast<MUMPS_INT>(n_global);
    id.nnz_loc = static_cast<MUMPS_INT8>(rows.size());
    id.irn_loc = rows.data();
    id.jcn_loc = cols.data();
    id.a_loc = values.data();
#ifdef RHIZO_HAVE_METIS
    // Collective; every rank learns whether rank 0 got an order.
    pivot_order = metis_pivot_order(comm, static_cast<int>(n_global), rows, cols);
    int have_order = rank == 0 && !pivot_order.empty() ? 1 : 0;
    MPI_Bcast(&have_order, 1, MPI_INT, 0, comm);
    if (have_order != 0) {
      icntl(id, 7) = 1;  // the user's pivot order, PERM_IN (on the host)
      if (rank == 0) id.perm_in = pivot_order.data();
    }
#endif
  }

  ~Instance() override {
    id.job = kTerminate;
    Api<Real>::call(&id);
    if (holds_workspace) {
      Workspace& w = workspace();
      const std::lock_guard<std::mutex> lock(w.m);
      w.taken = false;
    }
  }
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  /// Points MUMPS at the shared workspace, at least `growth` x INFO(8).
  void attach_workspace(double growth) {
    Workspace& w = workspace();
    const std::lock_guard<std::mutex> lock(w.m);
    if (!holds_workspace) {
      if (w.taken) return;  // another Mumps holds it: MUMPS allocates S itself
      w.taken = true;
      holds_workspace = true;
    }
    const long long need = static_cast<long long>(static_cast<double>(workspace_estimate(id)) * growth);
    if (need > INT_MAX) {  // LWK_USER is a 32-bit count: let MUMPS allocate
      id.wk_user = nullptr;
      id.lwk_user = 0;
      return;
    }
    constexpr long long per_double = static_cast<long long>(sizeof(double) / sizeof(Real));
    const long long doubles = (need + per_double - 1) / per_double;
    if (w.size < doubles) {
      w.data.reset();  // free first: the old and new arrays need not fit together
      w.data.reset(new double[static_cast<std::size_t>(doubles)]);
      w.size = doubles;
    }
    id.wk_user = reinterpret_cast<Real*>(w.data.get());
    id.lwk_user = static_cast<MUMPS_INT>(std::min<long long>(w.size * per_double, INT_MAX));
  }

  void run(int job, const std::string& what) {
    id.job = job;
    Api<Real>::call(&id);
    if (infog(id, 1) < 0)
      throw std::runtime_error("rhizo::Mumps: " + what + " failed, INFOG(1) = " + std::to_string(infog(id, 1)) +
                               ", INFOG(2) = " + std::to_string(infog(id, 2)));
  }

  bool factorise(const double* v) override {
    std::transform(v, v + values.size(), values.begin(), [](double x) { return static_cast<Real>(x); });
    if (!analysed) {
      run(kAnalyse, "analysis");
      analysed = true;
    }
    // Delayed pivots can outgrow the analysis estimate (INFOG(1) = -8/-9/-14/
    // -15/-17/-20): retry with twice the relaxation (and workspace), a few times.
    double growth = 1.0;
    for (int attempt = 0;; ++attempt) {
      attach_workspace(growth);
      id.job = kFactorise;
      Api<Real>::call(&id);
      const int error = infog(id, 1);
      if (error >= 0) break;
      factorised = false;
      if (error == -10) return false;  // numerically singular
      const bool space = error == -8 || error == -9 || error == -14 || error == -15 || error == -17 || error == -20;
      if (!space || attempt == 4)
        throw std::runtime_error("rhizo::Mumps: factorisation failed, INFOG(1) = " + std::to_string(error) +
                                 ", INFOG(2) = " + std::to_string(infog(id, 2)));
      icntl(id, 14) *= 2;
      growth *= 2;
    }
    factorised = true;
    return true;
  }

  // RINFOG(3): the floating-point operations the elimination took (all ranks);
  // INFOG(29): the entries in the factors, in millions when negative.
  double factor_flops() const override { return static_cast<double>(id.rinfog[2]); }
  double factor_entries() const override {
    const int e = infog(id, 29);
    return e < 0 ? -1.0e6 * e : static_cast<double>(e);
  }

  void solve(std::vector<double>& rhs_on_root) override {
    if (!factorised) throw std::logic_error("rhizo::Mumps::solve: no factors (factorise() failed or not called)");
    if (rank == 0) {
      if (static_cast<long long>(rhs_on_root.size()) != id.n)
        throw std::invalid_argument("rhizo::Mumps::solve: rhs length differs from n");
      if constexpr (std::is_same_v<Real, double>) {
        id.rhs = rhs_on_root.data();
      } else {
        rhs.assign(rhs_on_root.begin(), rhs_on_root.end());  // rounded to Real
        id.rhs = rhs.data();
      }
      id.nrhs = 1;
      id.lrhs = id.n;
    }
    run(kSolve, "solve");
    if constexpr (!std::is_same_v<Real, double>)
      if (rank == 0) std::copy(rhs.begin(), rhs.end(), rhs_on_root.begin());
  }
};
}  // namespace

Mumps::Mumps(MPI_Comm comm, long long n_global, std::vector<int> rows, std::vector<int> cols, MumpsOptions options)
    : approximate_(options.single_precision || options.blr_tolerance > 0.0) {
  if (options.single_precision)
    b_ = std::make_unique<Instance<float>>(comm, n_global, std::move(rows), std::move(cols), options.blr_tolerance);
  else
    b_ = std::make_unique<Instance<double>>(comm, n_global, std::move(rows), std::move(cols), options.blr_tolerance);
}

Mumps::~Mumps() = default;

bool Mumps::factorise(const double* values) { return b_->factorise(values); }

void Mumps::solve(std::vector<double>& rhs_on_root) { b_->solve(rhs_on_root); }

double Mumps::factor_flops() const { return b_->factor_flops(); }

double Mumps::factor_entries() const { return b_->factor_entries(); }

}  // namespace rhizo::linalg
