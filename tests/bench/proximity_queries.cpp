// Closest-point query throughput: a bare Embree harness (the baseline), TriangleBvh bounded by the
// threshold, TriangleBvh unbounded, brute force (on a subset), and the whole proximity.filter
// computation; 20k-triangle plate and sphere, 1M-triangle plate; 1 and 2 threads.
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <map>
#include <random>

#include "proximity/closest_point.h"
#include "proximity/contact_extract.h"
#include "proximity/query_order.h"
#include "proximity/triangle_bvh.h"
#include "proximity_scenes.h"

using namespace texgraph;

namespace {

constexpr float kThreshold = 1.5f;

struct QueryScene {
  TriMesh mesh;
  std::vector<glm::vec3> points;
};

// 0: 20k plate (100 x 100 cells over 100 x 100 units), 1: 20k sphere (r = 10), 2: 1M plate.
const QueryScene& scene(int which, size_t n_points) {
  static std::map<std::pair<int, size_t>, std::unique_ptr<QueryScene>> cache;
  auto& s = cache[{which, n_points}];
  if (!s) {
    s = std::make_unique<QueryScene>();
    if (which == 0) {
      s->mesh = test::grid_plate(100, 100, 100.f, 100.f);
      s->points = bench::slab_over_plate(n_points, 0.f, 100.f, 1);
    } else if (which == 1) {
      s->mesh = test::uv_sphere(100, 100, 10.f);
      s->points = bench::shell_over_sphere(n_points, 10.f, 2);
    } else {
      s->mesh = test::grid_plate(707, 707, 100.f, 100.f);
      s->points = bench::slab_over_plate(n_points, 0.f, 100.f, 3);
    }
  }
  return *s;
}

const char* scene_name(int which) { return which == 0 ? "plate20k" : which == 1 ? "sphere20k" : "plate1M"; }

// ---- bare harness: rtcPointQuery with a minimal callback over our own arrays ----
struct BareState {
  const glm::vec3* v;
  const glm::uvec3* t;
  glm::vec3 q;
  float best2;
  uint32_t prim;
};
bool bare_callback(RTCPointQueryFunctionArguments* a) {
  auto* s = static_cast<BareState*>(a->userPtr);
  const glm::uvec3 t = s->t[a->primID];
  const auto cp = proximity::closest_on_triangle(s->q, s->v[t.x], s->v[t.y], s->v[t.z]);
  const glm::vec3 d = cp.point - s->q;
  const float d2 = glm::dot(d, d);
  if (d2 < s->best2) {
    s->best2 = d2, s->prim = a->primID;
    a->query->radius = std::sqrt(d2);
    return true;
  }
  return false;
}

struct BareBvh {
  RTCDevice dev;
  RTCScene scene;
  std::vector<glm::vec3> v;
  std::vector<glm::uvec3> t;
  explicit BareBvh(const TriMesh& m) : v(m.positions), t(m.triangles) {
    v.push_back({}), t.push_back({});
    dev = rtcNewDevice(nullptr);
    scene = rtcNewScene(dev);
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, v.data(), 0, 12,
                               v.size() - 1);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, t.data(), 0, 12, t.size() - 1);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
  }
  ~BareBvh() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(dev);
  }
  bool query(const glm::vec3& q, float r) const {
    BareState s{v.data(), t.data(), q, r * r, ~0u};
    RTCPointQuery pq;
    pq.x = q.x, pq.y = q.y, pq.z = q.z, pq.time = 0, pq.radius = r;
    RTCPointQueryContext ctx;
    rtcInitPointQueryContext(&ctx);
    rtcPointQuery(scene, &pq, &ctx, bare_callback, &s);
    return s.prim != ~0u;
  }
};

// Runs fn(i) over all points in fixed chunks of 4096, on `threads` threads; returns hits.
template <class Fn>
size_t parallel_queries(size_t n, Fn fn) {
  std::atomic<size_t> hits{0};
  tbb::parallel_for(size_t(0), (n + 4095) / 4096, [&](size_t c) {
    size_t h = 0;
    for (size_t i = c * 4096, e = std::min(n, i + 4096); i < e; ++i) h += fn(i);
    hits += h;
  });
  return hits;
}

void report(benchmark::State& state, size_t queries, size_t hits) {
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(queries));
  state.counters["kept_fraction"] = double(hits) / double(queries);
  state.counters["peak_rss_MB"] = bench::peak_rss_mb();
}

// Args: scene, points, threads.
void BM_BareEmbree(benchmark::State& state) {
  const auto& s = scene(int(state.range(0)), size_t(state.range(1)));
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(state.range(2)));
  BareBvh bvh(s.mesh);
  size_t hits = 0;
  for (auto _ : state)
    hits = parallel_queries(s.points.size(), [&](size_t i) { return bvh.query(s.points[i], kThreshold); });
  state.SetLabel(scene_name(int(state.range(0))));
  report(state, s.points.size(), hits);
}

// The same queries in 16 blocks (the node's sampled times), each visited in SpatialOrder: what the
// visiting order alone is worth, ordering included in the time.
void BM_BareEmbreeOrdered(benchmark::State& state) {
  const auto& s = scene(int(state.range(0)), size_t(state.range(1)));
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(state.range(2)));
  BareBvh bvh(s.mesh);
  const size_t blocks = 16, per = s.points.size() / blocks;
  size_t hits = 0;
  for (auto _ : state) {
    std::atomic<size_t> h{0};
    tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
      thread_local proximity::SpatialOrder order;
      const std::span<const glm::vec3> block(s.points.data() + b * per, per);
      size_t k = 0;
      for (uint32_t i : order(block)) k += bvh.query(block[i], kThreshold);
      h += k;
    });
    hits = h;
  }
  state.SetLabel(scene_name(int(state.range(0))));
  report(state, per * blocks, hits);
}

void BM_TriangleBvhBounded(benchmark::State& state) {
  const auto& s = scene(int(state.range(0)), size_t(state.range(1)));
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(state.range(2)));
  proximity::TriangleBvh bvh;
  bvh.build(s.mesh.positions, s.mesh.triangles, proximity::TriangleBvh::Usage::Static);
  size_t hits = 0;
  for (auto _ : state)
    hits = parallel_queries(s.points.size(), [&](size_t i) {
      proximity::ClosestHit h;
      return bvh.closest(s.points[i], kThreshold, h) && h.distance2 <= kThreshold * kThreshold;
    });
  state.SetLabel(scene_name(int(state.range(0))));
  report(state, s.points.size(), hits);
}

void BM_TriangleBvhUnbounded(benchmark::State& state) {
  const auto& s = scene(int(state.range(0)), size_t(state.range(1)));
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(state.range(2)));
  proximity::TriangleBvh bvh;
  bvh.build(s.mesh.positions, s.mesh.triangles, proximity::TriangleBvh::Usage::Static);
  const float inf = std::numeric_limits<float>::infinity();
  size_t hits = 0;
  for (auto _ : state)
    hits = parallel_queries(s.points.size(), [&](size_t i) {
      proximity::ClosestHit h;
      return bvh.closest(s.points[i], inf, h) && h.distance2 <= kThreshold * kThreshold;
    });
  state.SetLabel(scene_name(int(state.range(0))));
  report(state, s.points.size(), hits);
}

// Brute force over every triangle for the first `points` points (per-query rate is what compares).
void BM_BruteForce(benchmark::State& state) {
  const auto& s = scene(int(state.range(0)), 1000000);
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(state.range(2)));
  const size_t n = size_t(state.range(1));
  size_t hits = 0;
  for (auto _ : state)
    hits = parallel_queries(n, [&](size_t i) {
      float best = std::numeric_limits<float>::infinity();
      const glm::vec3 q = s.points[i];
      for (const auto& t : s.mesh.triangles) {
        const auto cp = proximity::closest_on_triangle(q, s.mesh.positions[t.x], s.mesh.positions[t.y],
                                                       s.mesh.positions[t.z]);
        best = std::min(best, glm::dot(cp.point - q, cp.point - q));
      }
      return best <= kThreshold * kThreshold;
    });
  state.SetLabel(scene_name(int(state.range(0))));
  report(state, n, hits);
}

// The whole proximity.filter computation (contacts with UVs, weights, directions, strokes) on the
// same points, spread over 16 sampled times of a static scratchee; BVH build included.
void BM_FilterContacts(benchmark::State& state) {
  const auto& s = scene(int(state.range(0)), size_t(state.range(1)));
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(state.range(2)));
  test::TestSamples samples;
  samples.scratchee = s.mesh;
  const size_t times = 16, per = s.points.size() / times;
  samples.set_times(times);
  for (size_t t = 0; t < times; ++t)
    samples.points.emplace_back(s.points.begin() + long(t * per), s.points.begin() + long((t + 1) * per));
  proximity::ProximitySettings cfg;
  cfg.threshold = kThreshold;
  cfg.side = proximity::Side::Both;
  cfg.chunk_times = size_t(state.range(3));
  size_t hits = 0;
  for (auto _ : state) hits = proximity::filter_contacts(samples, cfg).contacts->size();
  state.SetLabel(scene_name(int(state.range(0))));
  report(state, per * times, hits);
}

// The point-triangle kernel alone, on candidates as a plate query meets them (a 1024-triangle patch of
// the 20k plate, points 0..1.5 above it, random triangles): arg 0 closest_on_triangle on indexed
// vertices, 1 closest_on_prepared on PreparedTriangle (what TriangleBvh's callback uses). In cache here:
// this shows the arithmetic, not the misses that packing saves in a real query.
void BM_ClosestPointKernel(benchmark::State& state) {
  const TriMesh plate = test::grid_plate(16, 32, 16.f, 16.f);
  std::vector<proximity::PreparedTriangle> prepared;
  for (const auto& t : plate.triangles)
    prepared.push_back(
        proximity::prepare_triangle(plate.positions[t.x], plate.positions[t.y], plate.positions[t.z]));
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> xy(0.f, 16.f), z(0.f, 1.5f);
  std::uniform_int_distribution<uint32_t> tri(0, uint32_t(plate.triangles.size() - 1));
  const size_t n = 1 << 16;
  std::vector<std::pair<glm::vec3, uint32_t>> jobs(n);
  for (auto& j : jobs) j = {{xy(rng), xy(rng), z(rng)}, tri(rng)};
  const bool use_prepared = state.range(0) == 1;
  float sum = 0.f;
  for (auto _ : state) {
    for (const auto& [q, t] : jobs) {
      proximity::TrianglePoint cp;
      if (use_prepared) {
        cp = proximity::closest_on_prepared(q, prepared[t]);
      } else {
        const glm::uvec3 i = plate.triangles[t];
        cp = proximity::closest_on_triangle(q, plate.positions[i.x], plate.positions[i.y],
                                            plate.positions[i.z]);
      }
      sum += cp.point.x + cp.b1;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(n));
  state.SetLabel(use_prepared ? "prepared" : "indexed vertices");
}

void query_args(benchmark::internal::Benchmark* b) {
  for (int sc : {0, 1})
    for (int th : {1, 2}) b->Args({sc, 1000000, th});
  b->Args({0, 10000000, 2});
  b->Args({2, 1000000, 1})->Args({2, 1000000, 2});
}

}  // namespace

BENCHMARK(BM_ClosestPointKernel)->Arg(0)->Arg(1);
BENCHMARK(BM_BareEmbree)->Apply(query_args)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BareEmbreeOrdered)->Apply(query_args)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TriangleBvhBounded)->Apply(query_args)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TriangleBvhUnbounded)
    ->Args({0, 1000000, 1})
    ->Args({0, 1000000, 2})
    ->Args({1, 1000000, 1})
    ->Args({1, 1000000, 2})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BruteForce)
    ->Args({0, 2000, 1})
    ->Args({0, 2000, 2})
    ->Args({1, 2000, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FilterContacts)  // last arg: sampled times per chunk, 0 = the node's default (auto)
    ->Args({0, 1000000, 1, 0})
    ->Args({0, 1000000, 2, 0})
    ->Args({0, 1000000, 2, 16})  // one chunk: no parallelism across times
    ->Args({1, 1000000, 1, 0})
    ->Args({1, 1000000, 2, 0})
    ->Args({0, 10000000, 2, 0})  // the 10^7 points
    ->Args({2, 1000000, 1, 0})   // 1M-triangle scratchee
    ->Args({2, 1000000, 2, 0})
    ->Args({0, 16, 1, 0})  // 16 points: the fixed cost (scratchee BVH build, UV islands)
    ->Args({0, 16, 2, 0})
    ->Args({2, 16, 1, 0})
    ->Args({2, 16, 2, 0})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
