// A distributed LinearSystem gives the serial closed-form answer.
//
// -u'' = 1 on (0, 1), u(0) = u(1) = 0, on 2-node elements: the nodal values
// are exactly u = x (1 - x) / 2 (the Galerkin solution of a 1-D Laplacian is
// nodally exact), so any difference above 1e-10 is an assembly, Dirichlet or
// solver error. The partition is deliberately awkward:
//   - DOF ownership interleaves in runs of three (DOF i belongs to rank
//     (i / 3) mod size), so owned DOFs are not contiguous;
//   - element e is assembled by rank (e + 1) mod size, so most elements touch
//     DOFs owned by another rank (on 2 ranks, rank 0 assembles element 2,
//     whose DOF 3 rank 1 owns), and a rank may assemble an element none of
//     whose DOFs it owns;
//   - with 42 elements the fixed DOF 42 (rank 0 on 2 ranks) has a neighbour,
//     DOF 41, owned by rank 1, so the column elimination needs the mask from
//     the other rank.
// Run: mpirun -np 2 rhizo_mpi_linear_system (any rank count works).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rhizo/common/Communicator.h"
#include "rhizo/linalg/LinearSystem.h"

namespace {

int g_failures = 0;

void check(const rhizo::Communicator& comm, bool ok, const std::string& what) {
  // Every rank reports; the verdict is global so that all ranks agree.
  const bool all_ok = comm.min(ok ? 1 : 0) == 1;
  if (!all_ok) ++g_failures;
  if (comm.is_root()) std::printf("%s %s\n", all_ok ? "ok  " : "FAIL", what.c_str());
}

rhizo::LinearSolverSettings solver(const std::string& type, const std::string& preconditioner,
                                   const std::string& schwarz_subdomain = "ilut") {
  rhizo::LinearSolverSettings s;
  s.type = type;
  s.preconditioner = preconditioner;
  s.schwarz_subdomain = schwarz_subdomain;
  s.tolerance = 1e-12;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  rhizo::MpiSession mpi(argc, argv);
  const rhizo::Communicator comm;
  const int n_elem = 42;
  const long long n_dofs = n_elem + 1;
  const double h = 1.0 / n_elem;

  std::vector<long long> owned;
  for (long long i = 0; i < n_dofs; ++i)
    if ((i / 3) % comm.size() == comm.rank()) owned.push_back(i);
  std::vector<std::vector<long long>> elements;
  for (long long e = 0; e < n_elem; ++e)
    if ((e + 1) % comm.size() == comm.rank()) elements.push_back({e, e + 1});

  bool cross_rank = false;  // does this rank assemble an element with a DOF it does not own?
  for (const auto& e : elements)
    for (long long d : e) cross_rank = cross_rank || (d / 3) % comm.size() != comm.rank();
  check(comm, comm.size() == 1 || comm.max(cross_rank ? 1 : 0) == 1, "elements touch DOFs owned by other ranks");

  rhizo::LinearSystem system(comm, n_dofs, owned, elements);
  check(comm, comm.sum(static_cast<long long>(system.n_owned())) == n_dofs, "owned DOFs add up to n_global");

  const double k[4] = {1.0 / h, -1.0 / h, -1.0 / h, 1.0 / h};
  const double r[2] = {h / 2, h / 2};
  const std::vector<long long> fixed = {0, n_elem};  // only the owned ones are used

  rhizo::LinearSolverSettings klu2 = solver("direct", "none");
  klu2.direct_solver = "klu2";
  for (const auto& settings : {solver("direct", "none"), klu2, solver("gmres", "ilut"), solver("gmres", "riluk"),
                               solver("gmres", "schwarz"), solver("cg", "riluk"), solver("cg", "schwarz"),
                               solver("auto", "ilut")}) {
    system.begin_assembly();
    for (const auto& e : elements) system.add(e, k, r);
    system.finish_assembly();

    // Reactions: the assembled rhs before the Dirichlet conditions.
    const std::vector<double> rhs = system.gather_rhs();
    bool rhs_ok = rhs.size() == static_cast<std::size_t>(n_dofs);
    for (long long i = 0; rhs_ok && i < n_dofs; ++i)
      rhs_ok = std::abs(rhs[i] - ((i == 0 || i == n_elem) ? h / 2 : h)) < 1e-15;

    system.apply_dirichlet(fixed);
    const double norm = system.rhs_norm();

    std::vector<double> u;
    const rhizo::LinearSolveReport report = system.solve(settings, u);
    double error = 0.0;
    for (long long i = 0; i < n_dofs; ++i) {
      const double x = static_cast<double>(i) * h;
      error = std::max(error, std::abs(u[i] - 0.5 * x * (1.0 - x)));
    }
    // Every rank holds the same replicated solution.
    std::vector<double> spread = u;
    comm.sum_in_place(spread);
    double replicated = 0.0;
    for (long long i = 0; i < n_dofs; ++i) replicated = std::max(replicated, std::abs(spread[i] - comm.size() * u[i]));

    const std::string tag = report.method + " (" + std::to_string(report.iterations) + " iterations)";
    check(comm, rhs_ok, tag + ": gather_rhs is the assembled load");
    check(comm, std::abs(norm - std::sqrt((n_elem - 1) * h * h)) < 1e-14, tag + ": rhs_norm skips fixed DOFs");
    check(comm, report.converged, tag + ": converged");
    check(comm, error < 1e-10, tag + ": |u - x(1-x)/2| = " + std::to_string(error) + " < 1e-10");
    check(comm, replicated < 1e-15, tag + ": solution replicated on every rank");
  }

  // The eliminated matrix: rows and columns 0 and n_elem are unit vectors.
  const std::vector<double> a = system.dense_matrix();
  bool eliminated = true;
  for (long long j = 0; j < n_dofs; ++j)
    for (long long fixed_dof : fixed) {
      const double expect = j == fixed_dof ? 1.0 : 0.0;
      eliminated = eliminated && a[fixed_dof * n_dofs + j] == expect && a[j * n_dofs + fixed_dof] == expect;
    }
  eliminated = eliminated && a[(n_elem - 1) * n_dofs + n_elem - 1] == 2.0 / h;
  check(comm, eliminated, "dense_matrix: fixed rows and columns eliminated across ranks");

  if (comm.is_root()) std::printf("%d failure(s) on %d rank(s)\n", g_failures, comm.size());
  return g_failures == 0 ? 0 : 1;
}
