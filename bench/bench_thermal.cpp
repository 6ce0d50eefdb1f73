// Thermal cost per coupling: SurfaceHeat::advance_to over 1 ms of a
// square surface of n x n nodes (0.5 mm spacing), 20 graded cells per column (the scene
// defaults: depth 2 mm, grading 1.2, rtol 1e-6, atol 1e-8), under a rolling contact: a band
// of 2e5 W/m^2 a quarter of the surface wide moves by one node every coupling interval of
// 0.1 ms (10 syncs, each a set_forcing + advance_to). Run by solver (klu, band, spgmr,
// columns) and n. BM_ThermalTolerance: the cost and the error of the surface temperature
// against an rtol = atol = 1e-10 run, by rtol (atol 1e-8 K), columns, 50 x 50.
// The band solver stores N (2 ml + mu + 1) doubles with ml = mu = 21 (n + 1): it is run on
// small surfaces only (100 x 100 would need 10.7 GB).
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "thermal/thermal.hpp"

namespace {

using grip::thermal::SurfaceHeat;
using grip::thermal::SurfaceTopology;
using grip::thermal::ThermalSettings;

SurfaceTopology patch(int n, double h) {
  SurfaceTopology s;
  s.n_local = s.n_owned = n * n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) s.x.insert(s.x.end(), {i * h, j * h, 0.0});
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = i + n * j;
      s.quads.insert(s.quads.end(), {a, a + 1, a + 1 + n, a + n});
    }
  return s;
}

const char* solver_name(int64_t i) {
  return i == 0 ? "klu" : i == 1 ? "band" : i == 2 ? "spgmr" : "columns";
}

// 10 syncs of the rolling band; returns the surface temperatures at 1 ms
std::vector<double> roll_1ms(SurfaceHeat& heat, int n) {
  std::vector<double> q(n * n);
  std::vector<unsigned char> contact(n * n);
  for (int k = 0; k < 10; ++k) {
    for (int p = 0; p < n * n; ++p) {
      const int i = p % n;
      contact[p] = (i - k + n) % n < n / 4;
      q[p] = contact[p] ? 2e5 : 0.0;
    }
    heat.set_forcing(q.data(), contact.data());
    heat.advance_to(1e-4 * (k + 1));
  }
  return {heat.surface_temperature(), heat.surface_temperature() + n * n};
}

void BM_ThermalAdvance1ms(benchmark::State& state) {
  const char* solver = solver_name(state.range(0));
  const int n = static_cast<int>(state.range(1));
  const bool reinit = state.range(2) != 0;
  const bool lateral = state.range(3) != 0;  // klu/band: lateral couplings in the Newton matrix
  ThermalSettings t;                         // scene defaults
  t.linear_solver = solver;
  t.h_conv = 50;  // nodes out of contact lose heat to air
  t.reinit_on_forcing_change = reinit;
  t.lateral_jacobian = lateral;
  const SurfaceTopology surface = patch(n, 0.5e-3);
  grip::thermal::CvodeStats st;
  double construct = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const auto c0 = std::chrono::steady_clock::now();
    SurfaceHeat heat(t, surface);
    construct = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
    state.ResumeTiming();
    roll_1ms(heat, n);
    st = heat.stats();
    benchmark::DoNotOptimize(heat.surface_temperature());
  }
  state.counters["unknowns"] = n * n * (t.cells + 1);
  state.counters["steps"] = st.steps;
  state.counters["rhs"] = st.rhs_evals;
  state.counters["jac"] = st.jac_evals;
  state.counters["lin_setups"] = st.lin_setups;
  state.counters["lin_iters"] = st.lin_iters;
  state.counters["err_fails"] = st.err_test_fails;
  state.counters["construct_s"] = construct;
  state.SetLabel(std::string(solver) + (reinit ? "" : " no-reinit") +
                 (lateral ? " lateral-jacobian" : ""));
}
// klu and band with the exact Jacobian (lateral couplings, last argument 1) only on small
// surfaces: the Jacobian is then that of a 3-D n x n x 21 grid, whose LU fill makes one
// factorization cost ~0.5 s at n = 20 (klu) and N ml (ml + mu) flops (band). With the default
// column-block Newton matrix (0) both are O(N) and run up to 100 x 100.
BENCHMARK(BM_ThermalAdvance1ms)
    ->Args({0, 10, 1, 1})
    ->Args({0, 20, 1, 1})
    ->Args({1, 10, 1, 1})
    ->Args({0, 10, 1, 0})
    ->Args({0, 20, 1, 0})
    ->Args({0, 50, 1, 0})
    ->Args({0, 100, 1, 0})
    ->Args({1, 10, 1, 0})
    ->Args({1, 20, 1, 0})
    ->Args({1, 50, 1, 0})
    ->Args({1, 100, 1, 0})
    ->Args({2, 10, 1, 0})
    ->Args({2, 20, 1, 0})
    ->Args({2, 50, 1, 0})
    ->Args({2, 100, 1, 0})
    ->Args({2, 20, 0, 0})
    ->Args({2, 100, 0, 0})
    ->Args({3, 10, 1, 0})
    ->Args({3, 20, 1, 0})
    ->Args({3, 50, 1, 0})
    ->Args({3, 100, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_ThermalTolerance(benchmark::State& state) {
  const int n = 50;
  const double rtol = std::pow(10.0, -double(state.range(0)));
  ThermalSettings t;  // scene defaults but the tolerances
  t.linear_solver = "columns";
  t.h_conv = 50;
  const SurfaceTopology surface = patch(n, 0.5e-3);
  static std::vector<double> ref;  // rtol = atol = 1e-10, once
  if (ref.empty()) {
    ThermalSettings r = t;
    r.rtol = r.atol = 1e-10;
    SurfaceHeat heat(r, surface);
    ref = roll_1ms(heat, n);
  }
  t.rtol = rtol;  // atol stays the scene default 1e-8 K: rtol T ~ 300 rtol K sets the error
  grip::thermal::CvodeStats st;
  double err = 0, rise = 0;
  for (auto _ : state) {
    SurfaceHeat heat(t, surface);
    const std::vector<double> Ts = roll_1ms(heat, n);
    st = heat.stats();
    for (int p = 0; p < n * n; ++p) {
      err = std::max(err, std::abs(Ts[p] - ref[p]));
      rise = std::max(rise, ref[p] - t.T0);
    }
  }
  state.counters["rtol"] = rtol;
  state.counters["max_err_K"] = err;
  state.counters["max_rise_K"] = rise;
  state.counters["steps"] = st.steps;
  state.counters["rhs"] = st.rhs_evals;
  state.counters["err_fails"] = st.err_test_fails;
}
BENCHMARK(BM_ThermalTolerance)->DenseRange(4, 8)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

// MPI is initialised because SurfaceHeat asks the communicator for its size (1 rank here).
int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  MPI_Finalize();
  return 0;
}
