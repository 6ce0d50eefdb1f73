// Requirement: SurfaceHeat on 2 ranks (N_Vector_Parallel, spgmr with the
// column block-Jacobi preconditioner, lateral conduction through a caller-supplied ghost
// update) gives the surface temperatures of the 1-rank run. A hand-made strip of nx x ny nodes:
// rank 0 owns the columns i < nx/2, rank 1 the rest; each rank's ghosts are the other rank's
// first column of nodes next to the cut, exchanged with MPI_Sendrecv.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/support/record.hpp"
#include "thermal/thermal.hpp"

namespace {

using grip::thermal::SurfaceHeat;
using grip::thermal::SurfaceTopology;
using grip::thermal::ThermalSettings;

constexpr int nx = 12, ny = 5;
constexpr double h = 0.5e-3;

struct Part {
  SurfaceTopology surface;
  std::vector<int> global;  ///< local -> global node id i + nx j
};

// The part of the strip on `rank` of `size` (size 1: the whole strip, no ghosts).
Part make_part(int rank, int size) {
  const int cut = nx / 2;
  auto owned = [&](int i) { return size == 1 || (rank == 0 ? i < cut : i >= cut); };
  auto ghost = [&](int i) { return size == 2 && (rank == 0 ? i == cut : i == cut - 1); };
  Part p;
  std::vector<int> local(nx * ny, -1);
  for (int pass = 0; pass < 2; ++pass)  // owned first, then ghosts
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        if (pass == 0 ? owned(i) : ghost(i)) {
          local[i + nx * j] = static_cast<int>(p.global.size());
          p.global.push_back(i + nx * j);
          if (pass == 0) ++p.surface.n_owned;
        }
  p.surface.n_local = static_cast<int>(p.global.size());
  for (int g : p.global) p.surface.x.insert(p.surface.x.end(), {(g % nx) * h, (g / nx) * h, 0.0});
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int a = i + nx * j, q[4] = {a, a + 1, a + 1 + nx, a + nx};
      bool touches_owned = false, all_local = true;
      for (int g : q) touches_owned |= owned(g % nx), all_local &= local[g] >= 0;
      if (!touches_owned) continue;
      EXPECT_TRUE(all_local);
      for (int g : q) p.surface.quads.push_back(local[g]);
    }
  return p;
}

ThermalSettings settings(const char* solver) {
  ThermalSettings t;
  t.cells = 10;
  t.depth = 1e-3;
  t.grading = 1.3;
  t.h_conv = 500;
  t.T_air = 283;
  t.rtol = 1e-8;
  t.atol = 1e-8;
  t.linear_solver = solver;
  return t;
}

// A spot of flux that moves along the strip (so heat crosses the cut), half the strip out of
// contact with convection.
void forcing(SurfaceHeat& heat, const Part& p, int k) {
  std::vector<double> q(heat.num_owned());
  std::vector<unsigned char> contact(heat.num_owned());
  for (int n = 0; n < heat.num_owned(); ++n) {
    const int i = p.global[n] % nx, j = p.global[n] / nx;
    contact[n] = std::abs(i - (2 + k)) <= 2;
    q[n] = contact[n] ? 3e5 * (1 + 0.3 * j) : 0.0;
  }
  heat.set_forcing(q.data(), contact.data());
}

TEST(ThermalRanks, TwoRanksMatchOneRank) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ASSERT_EQ(size, 2);
  const int steps = 8;

  // reference: the whole strip on each process alone (serial vector), klu and spgmr
  std::vector<double> ref[2];
  double ref_energy_input = 0;
  const Part whole = make_part(0, 1);
  for (int s = 0; s < 2; ++s) {
    SurfaceHeat heat(settings(s == 0 ? "klu" : "spgmr"), whole.surface, MPI_COMM_SELF);
    for (int k = 0; k < steps; ++k) {
      forcing(heat, whole, k);
      heat.advance_to(2e-4 * (k + 1));
    }
    ref[s].assign(heat.surface_temperature(), heat.surface_temperature() + heat.num_owned());
    ref_energy_input = heat.energy().input;
  }

  // distributed: ghost update by MPI_Sendrecv of the ncomp values of the nodes next to the cut
  const Part mine = make_part(rank, 2);
  const int other = 1 - rank, cut = nx / 2;
  std::vector<int> send_nodes, ghost_nodes;  // local ids, ordered by j
  for (int n = 0; n < mine.surface.n_local; ++n) {
    const int i = mine.global[n] % nx;
    if (n < mine.surface.n_owned && i == (rank == 0 ? cut - 1 : cut)) send_nodes.push_back(n);
    if (n >= mine.surface.n_owned) ghost_nodes.push_back(n);
  }
  ASSERT_EQ(send_nodes.size(), static_cast<std::size_t>(ny));
  ASSERT_EQ(ghost_nodes.size(), static_cast<std::size_t>(ny));
  std::vector<double> send_buf, recv_buf;
  long calls = 0;
  auto ghost_update = [&](double* values, int ncomp) {
    ++calls;
    send_buf.resize(ny * ncomp);
    recv_buf.resize(ny * ncomp);
    for (int a = 0; a < ny; ++a)
      for (int c = 0; c < ncomp; ++c) send_buf[a * ncomp + c] = values[send_nodes[a] * ncomp + c];
    MPI_Sendrecv(send_buf.data(), ny * ncomp, MPI_DOUBLE, other, 7, recv_buf.data(), ny * ncomp,
                 MPI_DOUBLE, other, 7, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    for (int a = 0; a < ny; ++a)
      for (int c = 0; c < ncomp; ++c) values[ghost_nodes[a] * ncomp + c] = recv_buf[a * ncomp + c];
  };
  SurfaceHeat heat(settings("klu"), mine.surface, MPI_COMM_WORLD, ghost_update);
  EXPECT_EQ(heat.linear_solver(), grip::thermal::LinearSolver::spgmr);  // the MPI rule
  // `columns` keeps its solver on 2 ranks (the column blocks are local): run beside it
  SurfaceHeat cols(settings("columns"), mine.surface, MPI_COMM_WORLD, ghost_update);
  EXPECT_EQ(cols.linear_solver(), grip::thermal::LinearSolver::columns);
  for (int k = 0; k < steps; ++k) {
    forcing(heat, mine, k);
    heat.advance_to(2e-4 * (k + 1));
    forcing(cols, mine, k);
    cols.advance_to(2e-4 * (k + 1));
  }
  const auto st = heat.stats();
  EXPECT_EQ(st.solver, grip::thermal::LinearSolver::spgmr);
  EXPECT_EQ(cols.stats().solver, grip::thermal::LinearSolver::columns);
  EXPECT_GE(calls, st.rhs_evals + cols.stats().rhs_evals);  // one exchange per RHS (and J v)
  // 1-rank spgmr and 2-rank spgmr are the same algorithm up to the order of the reductions:
  // they agree to round-off amplified by the adaptive step control. Against klu the bound is
  // the sum of the two global time errors: 1e-4 K at rtol 1e-8 on T ~ 300 K (30 rtol T each,
  // as in the unit test), the rise being ~20 K.
  double d_spgmr = 0, d_klu = 0, rise = 0, d_cols = 0;
  for (int n = 0; n < heat.num_owned(); ++n) {
    const int g = mine.global[n];
    d_spgmr = std::max(d_spgmr, std::abs(heat.surface_temperature()[n] - ref[1][g]));
    d_klu = std::max(d_klu, std::abs(heat.surface_temperature()[n] - ref[0][g]));
    d_cols = std::max(d_cols, std::abs(cols.surface_temperature()[n] - ref[0][g]));
    EXPECT_NEAR(cols.surface_temperature()[n], ref[0][g], 1e-4) << "columns, node " << g;
    rise = std::max(rise, heat.surface_temperature()[n] - 293.15);
    EXPECT_NEAR(heat.surface_temperature()[n], ref[0][g], 1e-4) << "node " << g;
    EXPECT_NEAR(heat.surface_temperature()[n], ref[1][g], 1e-4) << "node " << g;
  }
  std::printf(
      "rank %d: max |2 ranks - 1 rank| = %.2e K (spgmr), %.2e K (klu), columns on 2 ranks - klu "
      "%.2e K; max rise %.2f K; steps %ld, ghost updates %ld\n",
      rank, d_spgmr, d_klu, d_cols, rise, st.steps, calls);
  EXPECT_GT(rise, 1.0);
  double d_local[3] = {d_spgmr, d_klu, d_cols}, d_all[3];
  MPI_Allreduce(d_local, d_all, 3, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  const char* tr = "thermal strip 12 x 5 on 2 ranks (ghosts by MPI_Sendrecv)";
  grip::test::record(tr, "max |2 ranks - 1 rank spgmr|", d_all[0], 1e-4)
      .unit("K")
      .note("same algorithm up to the order of the reductions");
  grip::test::record(tr, "max |2 ranks - 1 rank klu|", d_all[1], 1e-4)
      .unit("K")
      .note("sum of the two global time errors at rtol 1e-8");
  grip::test::record(tr, "max |2 ranks columns - 1 rank klu|", d_all[2], 1e-4)
      .unit("K")
      .note("sum of the two global time errors at rtol 1e-8");
  // energy over both ranks: the input equals the 1-rank one, and closes
  const auto e = heat.energy();
  double local[2] = {e.input, e.residual()}, total[2];
  MPI_Allreduce(local, total, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_NEAR(total[0], ref_energy_input, 1e-12 * ref_energy_input);
  EXPECT_NEAR(total[1], 0.0, 1e-6 * total[0]);
}

TEST(ThermalRanks, ARankWithoutSurfaceNodes) {
  // Rank 0 owns the whole strip, rank 1 none of it (its part of a mesh has no slave face): the
  // empty rank still joins every collective CVODE call; rank 0 matches the 1-rank spgmr run to
  // the same bound as above (1e-4 K).
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const Part whole = make_part(0, 1);
  std::vector<double> ref;
  {
    SurfaceHeat heat(settings("spgmr"), whole.surface, MPI_COMM_SELF);
    for (int k = 0; k < 4; ++k) {
      forcing(heat, whole, k);
      heat.advance_to(2e-4 * (k + 1));
    }
    ref.assign(heat.surface_temperature(), heat.surface_temperature() + heat.num_owned());
  }
  const Part mine = rank == 0 ? whole : Part{};
  long calls = 0;
  auto ghost_update = [&](double*, int) { ++calls; };  // nothing to exchange
  SurfaceHeat heat(settings("klu"), mine.surface, MPI_COMM_WORLD, ghost_update);
  for (int k = 0; k < 4; ++k) {
    forcing(heat, mine, k);
    heat.advance_to(2e-4 * (k + 1));
  }
  const auto st = heat.stats();
  EXPECT_EQ(heat.num_owned(), rank == 0 ? nx * ny : 0);
  double d_empty = 0;
  for (int n = 0; n < heat.num_owned(); ++n) {
    EXPECT_NEAR(heat.surface_temperature()[n], ref[n], 1e-4) << "node " << n;
    d_empty = std::max(d_empty, std::abs(heat.surface_temperature()[n] - ref[n]));
  }
  grip::test::record("thermal strip on 2 ranks, rank 1 without surface nodes",
                     "max |2 ranks - 1 rank spgmr| (rank 0)", d_empty, 1e-4)
      .unit("K");
  long all[2] = {calls, st.steps}, other[2];
  MPI_Allreduce(all, other, 2, MPI_LONG, MPI_MIN, MPI_COMM_WORLD);
  EXPECT_EQ(other[1], st.steps);  // both ranks took the same steps
  EXPECT_EQ(other[0], calls);     // and called the (possibly collective) exchange as often
  EXPECT_GE(calls, st.rhs_evals);
}

}  // namespace
