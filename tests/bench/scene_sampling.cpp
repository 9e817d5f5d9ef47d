// animation.sample throughput: scratcher points (positions + velocities) per second for vertex and
// surface sampling, on the thesis' 226-vertex prism over 256 frames and on a 100k-vertex arm over
// 1,000 frames (rigid, and skinned to exercise the deforming path), plus peak memory of the latter.
// Baseline in the same run: copying the same number of precomputed points (the floor any lazy
// producer pays), so "x of memcpy" ratios are comparable across machines.
//   bench_scene --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <tbb/parallel_for.h>

#include <cstring>

#include "scene/builtin_pendulum.h"
#include "scene/lazy_samples.h"
#include "scene/scene_load.h"

using namespace texgraph::scene;

namespace {

double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0;  // ru_maxrss is KiB on Linux
}

// The pendulum's arm turned into a skinned mesh: two bones (pivot, arm), weights blending along
// the arm's length, so every point takes the deforming (skinning) path.
std::shared_ptr<Scene> skinned_pendulum(int subdivisions) {
  LoadOptions lo;
  lo.subdivisions = subdivisions;
  auto base = load_scene("builtin:pendulum", lo);
  auto s = std::make_shared<Scene>(*base);
  SceneMesh& arm = s->meshes[1];
  const glm::dmat4 pivot_world = s->nodes[1].rest, arm_world = s->nodes[1].rest * s->nodes[2].rest;
  arm.bones = {{1, glm::inverse(pivot_world) * arm_world}, {2, glm::dmat4(1.0)}};
  arm.influence_offsets = {0};
  for (const auto& p : arm.positions) {
    const float w = std::clamp(-p.y / 12.f, 0.f, 1.f);
    arm.influence_bones.insert(arm.influence_bones.end(), {0, 1});
    arm.influence_weights.insert(arm.influence_weights.end(), {1 - w, w});
    arm.influence_offsets.push_back(uint32_t(arm.influence_bones.size()));
  }
  validate_scene(*s);
  return s;
}

std::shared_ptr<const LazySamples> make(std::shared_ptr<const Scene> scene, int64_t frames, SamplingMode mode,
                                        double density) {
  SampleSettings s;
  s.first_frame = 1;
  s.last_frame = frames;
  s.sampling = mode;
  s.density = density;
  return LazySamples::create(std::move(scene), s);
}

std::shared_ptr<const Scene> pendulum(int subdivisions) {
  LoadOptions lo;
  lo.subdivisions = subdivisions;
  return load_scene("builtin:pendulum", lo);
}

// All times of pair 0, one thread; items = points.
void run_serial(benchmark::State& state, const LazySamples& s) {
  std::vector<glm::vec3> P, V;
  size_t points = 0;
  for (auto _ : state) {
    for (size_t t = 0; t < s.times().size(); ++t) {
      s.scratcher_points(0, t, P, V);
      benchmark::DoNotOptimize(P.data());
      points += P.size();
    }
  }
  state.SetItemsProcessed(int64_t(points));
  state.counters["points"] = double(s.point_count(0));
  state.counters["times"] = double(s.times().size());
}

void BM_Vertex_Prism226_256f(benchmark::State& state) {
  auto s = make(pendulum(27), 256, SamplingMode::Vertices, 0);
  run_serial(state, *s);
}
void BM_Surface_Prism226_256f(benchmark::State& state) {
  auto s = make(pendulum(27), 256, SamplingMode::Surface, 16);
  run_serial(state, *s);
}
void BM_VertexSkinned_Prism226_256f(benchmark::State& state) {
  auto s = make(skinned_pendulum(27), 256, SamplingMode::Vertices, 0);
  run_serial(state, *s);
}

// 100k vertices x 1,000 frames = 10^8 points per pass: never materialized, one time at a time,
// all threads (as proximity.filter streams it).
void run_parallel(benchmark::State& state, const LazySamples& s) {
  size_t points = 0;
  for (auto _ : state) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, s.times().size(), 8),
                      [&](const tbb::blocked_range<size_t>& r) {
                        std::vector<glm::vec3> P, V;
                        for (size_t t = r.begin(); t != r.end(); ++t) {
                          s.scratcher_points(0, t, P, V);
                          benchmark::DoNotOptimize(P.data());
                        }
                      });
    points += s.point_count(0) * s.times().size();
  }
  state.SetItemsProcessed(int64_t(points));
  state.counters["points"] = double(s.point_count(0));
  state.counters["times"] = double(s.times().size());
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}

void BM_Vertex_100k_1000f(benchmark::State& state) {
  auto s = make(pendulum(12499), 1000, SamplingMode::Vertices, 0);  // 8 * 12499 + 10 = 100002 vertices
  run_parallel(state, *s);
}
void BM_Surface_100k_1000f(benchmark::State& state) {
  auto s = make(pendulum(12499), 1000, SamplingMode::Surface, 2000);  // 50 square units: 100k points
  run_parallel(state, *s);
}
void BM_VertexSkinned_100k_1000f(benchmark::State& state) {
  auto s = make(skinned_pendulum(12499), 1000, SamplingMode::Vertices, 0);
  run_parallel(state, *s);
}

// Baseline: copying 226 precomputed points and velocities per time (memcpy floor).
void BM_Baseline_Copy226_256f(benchmark::State& state) {
  std::vector<glm::vec3> src(226 * 256 * 2, glm::vec3(1.f)), P(226), V(226);
  size_t points = 0;
  for (auto _ : state) {
    for (size_t t = 0; t < 256; ++t) {
      std::memcpy(P.data(), src.data() + t * 452, 226 * sizeof(glm::vec3));
      std::memcpy(V.data(), src.data() + t * 452 + 226, 226 * sizeof(glm::vec3));
      benchmark::DoNotOptimize(P.data());
      benchmark::DoNotOptimize(V.data());
      points += 226;
    }
  }
  state.SetItemsProcessed(int64_t(points));
}

// Setting up the samples (welding or surface sampling, validation over all times).
void BM_Create_100k_1000f(benchmark::State& state) {
  auto scene = pendulum(12499);
  for (auto _ : state) benchmark::DoNotOptimize(make(scene, 1000, SamplingMode::Vertices, 0));
}

}  // namespace

BENCHMARK(BM_Baseline_Copy226_256f);
BENCHMARK(BM_Vertex_Prism226_256f);
BENCHMARK(BM_Surface_Prism226_256f);
BENCHMARK(BM_VertexSkinned_Prism226_256f);
BENCHMARK(BM_Create_100k_1000f)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Vertex_100k_1000f)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Surface_100k_1000f)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_VertexSkinned_100k_1000f)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
