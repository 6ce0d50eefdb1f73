// Contact + PCAM cost per step: ContactPair::apply on the bottom surface of a
// 40 x 40 x 20 block pressed 1 um into a plane, against the element kernel on the same mesh.
// Reports time per slave node and per element.
#include <benchmark/benchmark.h>

#include "contact/contact_pair.hpp"
#include "mesh/mesh.hpp"
#include "physics/element_block.hpp"

namespace {

struct Setup {
  grip::Mesh mesh = grip::make_box({0.04, 0.04, 0.02}, {40, 40, 20});
  std::vector<double> u, v, f, mass;
  Setup() {
    const size_t n = mesh.x0.size();
    u.assign(n, 0.0);
    v.assign(n, 0.0);
    f.assign(n, 0.0);
    mass.assign(n / 3, 1e-6);
    for (size_t i = 0; i < n / 3; ++i) {
      u[3 * i + 2] = -1e-6 * (1.0 - mesh.x0[3 * i + 2] / 0.02);  // bottom 1 um into the road
      v[3 * i] = 1e-3;
    }
  }
};

void BM_ContactApply(benchmark::State& state) {
  Setup s;
  const bool pcam = state.range(0) == 1;
  auto faces = s.mesh.surfaces.at("bottom").faces;
  const auto& sides = s.mesh.surfaces.at("sides").faces;
  faces.insert(faces.end(), sides.begin(), sides.end());
  grip::ContactParams p;
  p.pcam = pcam;
  p.law.k = 0.1;
  grip::RigidSurface road;
  auto none = [](double*, int) {};
  grip::ContactPair pair(faces, std::vector<double>(faces.size(), 1e5), s.mesh.x0.data(),
                         s.mass.data(), s.mesh.num_nodes(), s.mesh.num_nodes(), road, p, none);
  for (auto _ : state) {
    auto t = pair.apply(s.mesh.x0.data(), s.u.data(), s.v.data(), 1e-6, 0.0, nullptr, s.f.data(),
                        none);
    benchmark::DoNotOptimize(t);
  }
  state.counters["slave_nodes"] = pair.num_slave();
  // seconds per slave node and step (displayed with an SI prefix)
  state.counters["per_slave_node"] = benchmark::Counter(
      double(state.iterations()) * pair.num_slave(),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(pcam ? "pcam" : "nodal");
}
BENCHMARK(BM_ContactApply)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_ElementsSameMesh(benchmark::State& state) {
  Setup s;
  grip::ElementParams p;
  grip::ElementBlock block(s.mesh.hex, s.mesh.x0.data(), grip::NeoHookean{0.5e6, 50e6}, p);
  for (auto _ : state) {
    auto r = block.internal_forces(s.u.data(), s.v.data(), s.f.data(), false);
    benchmark::DoNotOptimize(r);
  }
  state.counters["per_element"] = benchmark::Counter(
      double(state.iterations()) * block.num_elements(),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel("reduced neo-Hookean, 32000 elements");
}
BENCHMARK(BM_ElementsSameMesh)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
