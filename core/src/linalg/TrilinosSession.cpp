// Kokkos and Tpetra lifetime for MpiSession (see TrilinosSession.h).
#include "TrilinosSession.h"

#include <dlfcn.h>
#include <mpi.h>

#include <algorithm>
#include <cstdlib>
#include <thread>

#include <Tpetra_Core.hpp>

namespace rhizo::linalg {

namespace {
bool g_started_tpetra = false;

/// Limits OpenBLAS, when it is this process's BLAS (MUMPS factorises dense
/// fronts with it), to the cores left to each rank of this node, so that
/// ranks and BLAS threads do not oversubscribe the cores. The reference BLAS
/// is single-threaded and has no such symbol; OPENBLAS_NUM_THREADS, when set,
/// is left to rule.
void limit_blas_threads() {
  using SetThreads = void (*)(int);
  auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (set == nullptr || std::getenv("OPENBLAS_NUM_THREADS") != nullptr) return;  // the user's choice stands
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int ranks_here = 1;
  MPI_Comm_size(node, &ranks_here);
  MPI_Comm_free(&node);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  set(std::max(1, cores / std::max(1, ranks_here)));
}
}  // namespace

void start_trilinos(int& argc, char**& argv) {
  if (Tpetra::isInitialized()) return;
  // MPI is already initialised, so Tpetra only wraps MPI_COMM_WORLD and
  // initialises Kokkos (and will finalise only Kokkos).
  Tpetra::initialize(&argc, &argv);
  g_started_tpetra = true;
  limit_blas_threads();
}

void stop_trilinos() {
  if (!g_started_tpetra) return;
  Tpetra::finalize();
  g_started_tpetra = false;
}

}  // namespace rhizo::linalg
