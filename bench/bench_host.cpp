// What the host gives a rank (bench/host_ceiling.sh, docs/performance.md): the same fused
// multiply-add on 8-wide double vectors, as one dependent chain and as twelve independent ones,
// in registers (no memory traffic).
//  - BM_FmaLatency: one chain; each FMA waits for the one before (4-5 cycles), so the loop
//    runs at the core's clock and uses a fraction of its vector units.
//  - BM_FmaThroughput: twelve chains, more than the core's FMA pipes can start in one
//    latency (2 pipes x 4 cycles = 8), so the pipes, not the latency, bound it; it slows down when
//    another thread shares the core's vector units (an SMT sibling of the host that the guest does
//    not see), while BM_FmaLatency does not.
//  - BM_L2Read: loads from the core's L2 (below).
// Built with -march=${GRIP_ARCH} like the element kernels (8 AVX-512 lanes or 2 x 4 AVX2).
// items_per_second = FMAs per second (one per lane).
//
//   taskset -c 0 build/bench/bench_host
#include <benchmark/benchmark.h>

#include <cstdint>

namespace {

typedef double v8 __attribute__((vector_size(64)));  // GCC/Clang vector extension
constexpr long kRounds = 4000000;

void BM_FmaLatency(benchmark::State& state) {
  for (auto _ : state) {
    v8 a{};
    const v8 m = v8{} + 0.999999, c = v8{} + 1e-6;
    for (long i = 0; i < kRounds; ++i) a = a * m + c;
    benchmark::DoNotOptimize(a);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * kRounds * 8);
}
BENCHMARK(BM_FmaLatency)->Unit(benchmark::kMillisecond);

void BM_FmaThroughput(benchmark::State& state) {
  for (auto _ : state) {
    // different starting values, so that the compiler cannot merge the chains into one
    v8 a0 = v8{} + 0.0, a1 = v8{} + 0.1, a2 = v8{} + 0.2, a3 = v8{} + 0.3, a4 = v8{} + 0.4,
       a5 = v8{} + 0.5, a6 = v8{} + 0.6, a7 = v8{} + 0.7, a8 = v8{} + 0.8, a9 = v8{} + 0.9,
       a10 = v8{} + 1.0, a11 = v8{} + 1.1;
    const v8 m = v8{} + 0.999999, c = v8{} + 1e-6;
    for (long i = 0; i < kRounds; ++i) {
      a0 = a0 * m + c, a1 = a1 * m + c, a2 = a2 * m + c, a3 = a3 * m + c;
      a4 = a4 * m + c, a5 = a5 * m + c, a6 = a6 * m + c, a7 = a7 * m + c;
      a8 = a8 * m + c, a9 = a9 * m + c, a10 = a10 * m + c, a11 = a11 * m + c;
    }
    const v8 sum = a0 + a1 + a2 + a3 + a4 + a5 + a6 + a7 + a8 + a9 + a10 + a11;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * kRounds * 96);
}
BENCHMARK(BM_FmaThroughput)->Unit(benchmark::kMillisecond);

// Reads of an array of 512 kB (in the core's L2, not in L1), summed in twelve vectors: bound by
// the core's loads and its L2, the resources that the element loops' gathers use and that a
// thread sharing the core (or another guest's use of the L2) takes a share of.
void BM_L2Read(benchmark::State& state) {
  constexpr int kVectors = 512 * 1024 / sizeof(v8);
  static v8 data[kVectors];
  for (int i = 0; i < kVectors; ++i) data[i] = v8{} + 1e-9 * i;
  constexpr int kPasses = 200;
  for (auto _ : state) {
    v8 s[12] = {};
    for (int p = 0; p < kPasses; ++p) {
      for (int i = 0; i < kVectors; i += 12) {
        for (int j = 0; j < 12 && i + j < kVectors; ++j) s[j] += data[i + j];
      }
      benchmark::ClobberMemory();
    }
    v8 sum{};
    for (const v8& x : s) sum += x;
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * kPasses * sizeof(data));
}
BENCHMARK(BM_L2Read)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
