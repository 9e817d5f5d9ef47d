// The thesis' case (226-point prism over 256 frames against a plate, threshold 1.5) through
// proximity.filter, and texel mode (proximity.texels) at 1024 x 1024 over the same 256 frames,
// against a texel baseline without culling (every texel queried every frame).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>

#include "proximity/contact_extract.h"
#include "proximity/texel_bake.h"
#include "proximity/texel_raster.h"
#include "proximity/triangle_bvh.h"
#include "proximity_scenes.h"

using namespace texgraph;

namespace {

const test::TestSamples& pendulum() {
  static auto s = bench::thesis_pendulum(256);
  return *s;
}

// Args: threads, side (0 outer, 1 both). BVH build, island ids and layout are inside the timing.
void BM_ThesisCase(benchmark::State& state) {
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
  const auto& s = pendulum();
  proximity::ProximitySettings cfg;
  cfg.threshold = 1.5f;
  cfg.side = state.range(1) ? proximity::Side::Both : proximity::Side::Outer;
  size_t contacts = 0;
  for (auto _ : state) contacts = proximity::filter_contacts(s, cfg).contacts->size();
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(s.points.size() * s.points[0].size()));
  state.counters["contacts"] = double(contacts);
  state.counters["peak_rss_MB"] = bench::peak_rss_mb();
}

// Args: threads, resolution.
void BM_TexelBake(benchmark::State& state) {
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
  const auto& s = pendulum();
  proximity::TexelSettings cfg;
  cfg.threshold = 1.5f;
  cfg.width = cfg.height = int(state.range(1));
  size_t contacts = 0;
  for (auto _ : state) contacts = proximity::bake_texel_contacts(s, cfg).contacts->size();
  state.counters["contacts"] = double(contacts);
  state.counters["frames"] = double(s.times().size());
  state.counters["peak_rss_MB"] = bench::peak_rss_mb();
}

// Baseline: every texel's point queried against the scratcher's surface every frame (no culling),
// for the first `frames` frames; compare per frame (time / frames) with BM_TexelBake.
void BM_TexelNoCulling(benchmark::State& state) {
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
  const auto& s = pendulum();
  const int res = int(state.range(1));
  const size_t frames = size_t(state.range(2));
  const auto texels = proximity::rasterize_texels(s.scratchee.uv_sets[0], s.scratchee.triangles, res, res);
  std::vector<glm::vec3> x(texels.texels.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const auto& tx = texels.texels[i];
    const glm::uvec3 t = s.scratchee.triangles[tx.triangle];
    const auto& p = s.scratchee.positions;
    x[i] = p[t.x] + tx.b1 * (p[t.y] - p[t.x]) + tx.b2 * (p[t.z] - p[t.x]);
  }
  size_t kept = 0;
  for (auto _ : state) {
    std::atomic<size_t> k{0};
    for (size_t f = 0; f < frames; ++f) {
      proximity::TriangleBvh bvh;
      bvh.build(s.points[f], s.scratcher_tris, proximity::TriangleBvh::Usage::Static);
      tbb::parallel_for(size_t(0), (x.size() + 4095) / 4096, [&](size_t c) {
        size_t h = 0;
        proximity::ClosestHit hit;
        for (size_t i = c * 4096, e = std::min(x.size(), i + 4096); i < e; ++i)
          h += bvh.closest(x[i], 1.5f, hit);
        k += h;
      });
    }
    kept = k;
  }
  state.counters["contacts"] = double(kept);
  state.counters["frames"] = double(frames);
}

}  // namespace

BENCHMARK(BM_ThesisCase)
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({1, 0})
    ->Args({2, 0})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TexelBake)->Args({1, 1024})->Args({2, 1024})->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TexelNoCulling)->Args({1, 1024, 8})->UseRealTime()->Unit(benchmark::kMillisecond);
