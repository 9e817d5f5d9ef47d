// Automatic UV layout time (scene/uv_generate.h) on a mechanical part (a spur gear with a bore: flat
// faces that are single large charts, tooth walls cut at sharp flanks) and a sphere (curved: many
// charts), at about 10k, 100k and 1M triangles. Baseline in the same run: sorting the mesh's 3 edge
// keys per triangle (the floor of any mesh-topology pass), so "x of edge sort" ratios compare across
// machines.
//   bench_uv_layout --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>

#include "scene/uv_generate.h"
#include "uv_test_meshes.h"

namespace {

uvtest::Mesh gear_of(int64_t triangles) {
  if (triangles <= 10'000) return uvtest::gear(24, 10, 5, 5);     // 9,600
  if (triangles <= 100'000) return uvtest::gear(24, 40, 13, 13);  // 99,840
  return uvtest::gear(24, 100, 52, 52);                           // 998,400
}
uvtest::Mesh sphere_of(int64_t triangles) {
  if (triangles <= 10'000) return uvtest::sphere(100, 50);    // 9,900
  if (triangles <= 100'000) return uvtest::sphere(316, 158);  // 99,224
  return uvtest::sphere(1000, 500);                           // 998,000
}

void report(benchmark::State& state, const uvtest::Mesh& m, uint32_t charts) {
  state.counters["triangles"] = double(m.triangles.size());
  state.counters["charts"] = double(charts);
  state.counters["tri/s"] =
      benchmark::Counter(double(m.triangles.size()), benchmark::Counter::kIsIterationInvariantRate);
}

template <uvtest::Mesh (*Make)(int64_t)>
void BM_GenerateUvs(benchmark::State& state) {
  const uvtest::Mesh m = Make(state.range(0));
  uint32_t charts = 0;
  for (auto _ : state) {
    auto g = texgraph::scene::generate_uvs(m.positions, m.triangles);
    charts = g.chart_count;
    benchmark::DoNotOptimize(g.uv.data());
  }
  report(state, m, charts);
}

template <uvtest::Mesh (*Make)(int64_t)>
void BM_EdgeSortBaseline(benchmark::State& state) {
  const uvtest::Mesh m = Make(state.range(0));
  std::vector<uint64_t> keys(3 * m.triangles.size());
  for (auto _ : state) {
    for (size_t t = 0; t < m.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
        keys[3 * t + size_t(k)] = uint64_t(std::min(a, b)) << 32 | std::max(a, b);
      }
    std::sort(keys.begin(), keys.end());
    benchmark::DoNotOptimize(keys.data());
  }
  report(state, m, 0);
}

#define SIZES ->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(BM_EdgeSortBaseline<gear_of>) SIZES;
BENCHMARK(BM_GenerateUvs<gear_of>) SIZES;
BENCHMARK(BM_EdgeSortBaseline<sphere_of>) SIZES;
BENCHMARK(BM_GenerateUvs<sphere_of>) SIZES;

}  // namespace

BENCHMARK_MAIN();
