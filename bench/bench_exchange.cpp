// The ghost exchange alone (docs/performance.md): the per-step calls of NodeExchange on the
// partition of a box mesh, each after a barrier, so that the time is the transfer itself and
// not the wait for a slower rank. An MPI program, not a Google Benchmark one:
//
//   mpirun -np 2 build/bench/bench_exchange [nx ny nz] [repetitions]
//
// prints, per call, the minimum and the median over the repetitions of rank 0's time, and the
// interface size (owned interface nodes and ghosts of rank 0 and rank 1 ...).
#include <mpi.h>

#include <Tpetra_Core.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "mesh/mesh.hpp"
#include "parallel/exchange.hpp"
#include "parallel/partition.hpp"

int main(int argc, char** argv) {
  Tpetra::ScopeGuard tpetra(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::array<int, 3> cells{40, 40, 20};
  int reps = 2000;
  if (argc >= 4)
    for (int d = 0; d < 3; ++d) cells[d] = std::atoi(argv[1 + d]);
  if (argc >= 5) reps = std::atoi(argv[4]);
  const grip::Mesh mesh = grip::make_box({0.04, 0.04, 0.02}, cells);
  const grip::LocalMesh lm = grip::distribute(mesh, rank, size);
  grip::NodeExchange ex(lm, false);
  const int n = lm.num_local();
  std::vector<double> f(3 * size_t(n), 1.0), u(3 * size_t(n), 2.0), v(3 * size_t(n), 3.0);
  std::vector<double> t_sum, t_ghosts;
  for (int r = 0; r < reps; ++r) {
    MPI_Barrier(MPI_COMM_WORLD);
    double t0 = MPI_Wtime();
    ex.sum_to_owned(f.data(), 3);
    t_sum.push_back(MPI_Wtime() - t0);
    std::fill(f.begin(), f.end(), 1.0);
    MPI_Barrier(MPI_COMM_WORLD);
    t0 = MPI_Wtime();
    ex.owned_to_ghosts({u.data(), v.data()}, 3);
    t_ghosts.push_back(MPI_Wtime() - t0);
  }
  const int iface = static_cast<int>(lm.interface.size());
  std::vector<int> sizes(size), owned(size);
  MPI_Gather(&iface, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  int n_owned_iface = 0;
  for (int i : lm.interface) n_owned_iface += i < lm.num_owned;
  MPI_Gather(&n_owned_iface, 1, MPI_INT, owned.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    auto report = [&](const char* name, std::vector<double>& t) {
      std::sort(t.begin(), t.end());
      std::printf("%-34s min %7.1f us   median %7.1f us\n", name, 1e6 * t.front(),
                  1e6 * t[t.size() / 2]);
    };
    std::printf("box %d x %d x %d on %d ranks, %d repetitions; interface nodes (owned + ghosts):",
                cells[0], cells[1], cells[2], size, reps);
    for (int p = 0; p < size; ++p) std::printf(" %d + %d", owned[p], sizes[p] - owned[p]);
    std::printf("\n");
    report("sum_to_owned(f, 3)", t_sum);
    report("owned_to_ghosts({u, v}, 3)", t_ghosts);
  }
  return 0;
}
