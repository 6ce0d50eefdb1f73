// Google Benchmark of the hex8 internal-force kernel (grip::ElementBlock::internal_forces) on a
// 40 x 40 x 20 box (32,000 elements, 35,301 nodes; 1 mm cells), neo-Hookean rubber, for the
// reduced, full, F-bar and assumed_strain formulations, with and without the energies, and the
// scalar per-element loop of reduced and assumed_strain against the batched one. items_per_second
// is elements per second; the us_per_elem counter is the wall time per element (kernel only).
//
// Also: a STREAM-like triad and read over arrays far larger than the last-level cache (to put
// the kernel's bytes per element next to the single-core memory bandwidth), a clock estimate and
// the cost of cbrt / sqrt / 1/x / pow (docs/performance.md).
//
//   build/bench/bench_hex8 --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "mesh/mesh.hpp"
#include "physics/element_block.hpp"

namespace {

constexpr int kNx = 40, kNy = 40, kNz = 20;

struct Scene {
  grip::Mesh mesh;
  std::vector<double> u, v;
  Scene() {
    mesh = grip::make_box({0.040, 0.040, 0.020}, {kNx, kNy, kNz});
    const int n = mesh.num_nodes();
    u.resize(3 * size_t(n));
    v.resize(3 * size_t(n));
    // A small, smooth, non-affine field: 1-2 % strain (so that the hourglass and F-bar terms
    // are not zero) and a velocity of the size of the rubber-block scene (~0.1-1 m/s).
    for (int i = 0; i < n; ++i) {
      const double* X = &mesh.x0[3 * size_t(i)];
      const double sx = std::sin(150.0 * X[0]), cy = std::cos(120.0 * X[1]),
                   sz = std::sin(200.0 * X[2]);
      u[3 * i + 0] = 1.0e-2 * X[0] + 2.0e-5 * sx * cy;
      u[3 * i + 1] = -0.5e-2 * X[1] + 2.0e-5 * cy * sz;
      u[3 * i + 2] = -1.5e-2 * X[2] + 2.0e-5 * sx * sz;
      v[3 * i + 0] = 0.1 * sx;
      v[3 * i + 1] = 0.1 * cy;
      v[3 * i + 2] = -0.5 + 0.2 * sz;
    }
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

grip::ElementBlock make_block(grip::Formulation form) {
  const auto& s = scene();
  grip::ElementParams p;
  p.formulation = form;
  p.density = 1100.0;
  p.hourglass_stiffness = 0.03;
  return grip::ElementBlock(s.mesh.hex, s.mesh.x0.data(), grip::NeoHookean{0.5e6, 50.0e6}, p);
}

// args: formulation (0 reduced, 1 full, 2 fbar, 3 assumed_strain), energies (0/1), loop (0 the
// batched loop, 1 the scalar per-element loop; reduced and assumed_strain only)
void BM_Hex8InternalForces(benchmark::State& state) {
  const auto form = static_cast<grip::Formulation>(state.range(0));
  const bool energies = state.range(1) != 0;
  const bool scalar = state.range(2) != 0;
  const auto& s = scene();
  grip::ElementBlock block = make_block(form);
  block.use_scalar_loop(scalar);
  std::vector<double> f(s.u.size(), 0.0);
  double dt = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    // f accumulates over iterations (as f += f_int); it is zeroed by the time loop, not here,
    // so that only the kernel is timed
    const grip::ElementStepResult r =
        block.internal_forces(s.u.data(), s.v.data(), f.data(), energies);
    if (r.inverted >= 0) state.SkipWithError("inverted element");
    dt = r.dt_min;
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const int ne = block.num_elements();
  state.SetItemsProcessed(int64_t(state.iterations()) * ne);
  state.counters["elements"] = ne;
  state.counters["us_per_elem"] = 1e6 * wall / (double(state.iterations()) * ne);  // wall clock
  state.counters["dt_min"] = dt;
  static const char* names[] = {"reduced", "full", "fbar", "assumed_strain"};
  state.SetLabel(std::string(names[state.range(0)]) + (energies ? "+energies" : "") +
                 (scalar ? " scalar loop" : ""));
}
BENCHMARK(BM_Hex8InternalForces)
    ->ArgNames({"form", "energies", "scalar"})
    ->ArgsProduct({{0, 1, 2, 3}, {0, 1}, {0}})
    ->ArgsProduct({{0, 3}, {0}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

// The zeroing of f that the time loop does before the kernel (part of the whole step).
void BM_ZeroForces(benchmark::State& state) {
  std::vector<double> f(scene().u.size(), 1.0);
  for (auto _ : state) {
    std::fill(f.begin(), f.end(), 0.0);
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(f.size() * sizeof(double)));
}
BENCHMARK(BM_ZeroForces)->Unit(benchmark::kMicrosecond);

// STREAM-like kernels on 3 x 64 MiB arrays (far above the 1 MiB L2 / shared L3).
constexpr size_t kStreamN = size_t(8) << 20;  // doubles per array

void BM_StreamTriad(benchmark::State& state) {
  std::vector<double> a(kStreamN, 1.0), b(kStreamN, 2.0), c(kStreamN, 0.5);
  const double s = 1.000001;
  for (auto _ : state) {
    double* __restrict pa = a.data();
    const double* __restrict pb = b.data();
    const double* __restrict pc = c.data();
    for (size_t i = 0; i < kStreamN; ++i) pa[i] = pb[i] + s * pc[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  // STREAM convention: 3 arrays (2 read, 1 written; the write-allocate read is not counted)
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(3 * kStreamN * sizeof(double)));
}
BENCHMARK(BM_StreamTriad)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_StreamRead(benchmark::State& state) {
  std::vector<double> a(kStreamN, 1.0);
  for (auto _ : state) {
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    for (size_t i = 0; i < kStreamN; i += 4) {
      s0 += a[i];
      s1 += a[i + 1];
      s2 += a[i + 2];
      s3 += a[i + 3];
    }
    benchmark::DoNotOptimize(s0 + s1 + s2 + s3);
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(kStreamN * sizeof(double)));
}
BENCHMARK(BM_StreamRead)->Unit(benchmark::kMillisecond)->MinTime(1.0);

// Core clock estimate: a chain of dependent integer adds retires one per cycle, so
// items_per_second of this benchmark is the clock frequency in Hz (turns times into cycles).
void BM_ClockEstimate(benchmark::State& state) {
  constexpr long kAdds = 100000000;
  for (auto _ : state) {
    long x = 0;
    for (long i = 0; i < kAdds / 10; ++i) {
      asm volatile(
          "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
          "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0"
          : "+r"(x));
    }
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * kAdds);
}
BENCHMARK(BM_ClockEstimate)->Unit(benchmark::kMillisecond);

// Cost of the transcendental calls of the kernels: 1e6 independent calls (throughput) on values
// around 1 (J and J^2 of the rubber), to compare with the kernel time per element.
template <int Op>
void BM_Math(benchmark::State& state) {
  constexpr int n = 1 << 20;
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i) x[i] = 0.9 + 0.2 * i / n;
  for (auto _ : state) {
    for (int i = 0; i < n; ++i) {
      if (Op == 0) y[i] = std::cbrt(x[i]);
      if (Op == 1) y[i] = std::sqrt(x[i]);
      if (Op == 2) y[i] = 1.0 / x[i];
      if (Op == 3) y[i] = std::pow(x[i], -2.0 / 3.0);
    }
    benchmark::DoNotOptimize(y.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * n);
}
BENCHMARK(BM_Math<0>)->Name("BM_Math/cbrt")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Math<1>)->Name("BM_Math/sqrt")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Math<2>)->Name("BM_Math/reciprocal")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Math<3>)->Name("BM_Math/pow")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
