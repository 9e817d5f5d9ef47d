// Texel mode and surface sampling with memory that follows the maps, not frames x texels.
//
// Box arm: a 1 x 1 x 4 box of 448 triangles hangs from a pivot 4 units above a 10 x 10 plate of 800
// triangles, leaning 30 degrees, and sweeps an arc of 120 degrees about the plate's normal over 256
// frames; its lower end passes 0.54 above the plate. Texel mode at 1024 x 1024, thresholds 1 and 2:
//   BM_TexelSummed        contacts summed per texel by the bake, the sums into the histogram (what
//                         the graph does: same bytes)
//   BM_TexelStreamed      the contacts streamed into the histogram chunk by chunk (the path before)
//   BM_TexelMaterialized  the contact list made whole, then the histogram (the path before that)
//   BM_TexelBareEmbree    baseline: every texel queried with Embree at every frame, no culling
// "digest" hashes the histogram's sums (the same for every path), "same_1thread" says a 1-thread child
// made the same bytes.
// Time in-process (2 threads); peak RSS of one run in a child process (`bench_memory --child ...`,
// VmHWM), so one case's pages never count against another's. BM_TexelSummedChild and
// BM_TexelStreamedChild: 4096 x 4096 at threshold 2, one run in a child (wall time and peak RSS).
//
// The thesis' case (a 226-vertex prism swinging over a 20 x 20 plate, 256 frames, threshold 1.5) from a
// glTF file to contacts through the graph (scene.load, animation.sample, proximity.filter; a fresh
// evaluator each time, no disk cache), BM_ThesisGraph, against the same motion from in-memory samples
// straight into filter_contacts, BM_ThesisBare (bench_proximity's BM_ThesisCase).
//
// Surface sampling: BM_SurfaceFrames runs graphs/scratch_default.json with sampling=surface (density 16) for
// 10^3, 10^4 and 10^5 frames (the built-in pendulum) up to the histogram, each in a child: peak RSS should
// not grow with the frames.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <span>
#include <streambuf>
#include <string>

#include "image/histogram.h"
#include "proximity/contact_extract.h"
#include "proximity/texel_bake.h"
#include "proximity/texel_raster.h"
#include "proximity/triangle_bvh.h"
#include "scene_files.h"
#include "test_meshes.h"
#include "test_samples.h"
#include "texgraph/json.h"
#include "texgraph/texgraph.h"

using namespace texgraph;
using json = nlohmann::json;

namespace {

std::shared_ptr<test::TestSamples> box_arm(size_t frames = 256) {
  auto s = std::make_shared<test::TestSamples>();
  s->scratchee = test::grid_plate(20, 20, 10.f, 10.f, 0.f, {0, 0}, {1, 1}, -5.f, -5.f);
  s->set_times(frames, 24.0);
  const TriMesh box = test::box_lattice(2, 2, 27, {-0.5f, -0.5f, -4.f}, {0.5f, 0.5f, 0.f});
  s->scratcher_tris = box.triangles;
  const double pi = 3.14159265358979323846;
  const glm::dvec3 pivot(0, 0, 4);
  const glm::dmat4 lean = glm::rotate(glm::dmat4(1.0), pi / 6, glm::dvec3(0, 1, 0));
  for (size_t f = 0; f < frames; ++f) {
    const double a = (double(f) / double(frames - 1) - 0.5) * (2 * pi / 3);  // -60 .. +60 degrees
    const double om = (2 * pi / 3) / (double(frames - 1) / 24.0);
    const glm::dmat4 m = glm::rotate(glm::dmat4(1.0), a, glm::dvec3(0, 0, 1)) * lean;
    std::vector<glm::vec3> p(box.positions.size()), v(p.size());
    for (size_t i = 0; i < p.size(); ++i) {
      const glm::dvec3 r = glm::dvec3(m * glm::dvec4(glm::dvec3(box.positions[i]), 1.0));
      p[i] = glm::vec3(pivot + r);
      v[i] = glm::vec3(glm::cross(glm::dvec3(0, 0, om), r));
    }
    s->points.push_back(std::move(p));
    s->velocities.push_back(std::move(v));
  }
  return s;
}

// The thesis' pendulum: pivot at (0, 0, 5), prism hanging 4 down, swinging about +Y by
// 0.6 sin(2 pi t / period) (period 64 frames at 24 fps); end 1.0 above the plate at the bottom.
double swing(double t) { return 0.6 * std::sin(2 * 3.14159265358979323846 * t / (64.0 / 24.0)); }

std::shared_ptr<test::TestSamples> thesis_samples() {
  auto s = std::make_shared<test::TestSamples>();
  s->scratchee = test::grid_plate(20, 20, 20.f, 20.f, 0.f, {0, 0}, {1, 1}, -10.f, -10.f);
  s->set_times(256, 24.0);
  const TriMesh prism = test::box_lattice(2, 2, 27, {-0.5f, -0.5f, -4.f}, {0.5f, 0.5f, 0.f});
  s->scratcher_tris = prism.triangles;
  for (size_t f = 0; f < 256; ++f) {
    const double t = s->time_list[f], h = 1e-3;
    const glm::dmat4 m = glm::rotate(glm::dmat4(1.0), swing(t), glm::dvec3(0, 1, 0));
    const glm::dmat4 rate = (glm::rotate(glm::dmat4(1.0), swing(t + h), glm::dvec3(0, 1, 0)) -
                             glm::rotate(glm::dmat4(1.0), swing(t - h), glm::dvec3(0, 1, 0))) /
                            (2 * h);
    std::vector<glm::vec3> p(prism.positions.size()), v(p.size());
    for (size_t i = 0; i < p.size(); ++i) {
      const glm::dvec4 q(glm::dvec3(prism.positions[i]), 1.0);
      p[i] = glm::vec3(glm::dvec3(m * q) + glm::dvec3(0, 0, 5));
      v[i] = glm::vec3(rate * q);
    }
    s->points.push_back(std::move(p));
    s->velocities.push_back(std::move(v));
  }
  return s;
}

// The same scene as a glTF file: "plate" and "arm" (child of an animated "pivot"), rotation keys every
// frame (LINEAR), frames 1..256 at 24 fps.
std::string thesis_gltf(const std::string& folder) {
  files::GltfBuilder b;
  auto mesh_of = [](const TriMesh& m, bool uv) {
    std::vector<files::Vec3> pos;
    std::vector<files::Vec2> tex;
    std::vector<uint16_t> idx;
    for (const glm::vec3& q : m.positions) pos.push_back({q.x, q.y, q.z});
    if (uv)
      for (const glm::vec2& t : m.uv_sets[0]) tex.push_back({t.x, 1.f - t.y});  // glTF V runs down
    for (const glm::uvec3& t : m.triangles)
      idx.insert(idx.end(), {uint16_t(t.x), uint16_t(t.y), uint16_t(t.z)});
    return std::make_tuple(pos, tex, idx);
  };
  const TriMesh plate = test::grid_plate(20, 20, 20.f, 20.f, 0.f, {0, 0}, {1, 1}, -10.f, -10.f);
  const TriMesh prism = test::box_lattice(2, 2, 27, {-0.5f, -0.5f, -4.f}, {0.5f, 0.5f, 0.f});
  auto [pp, pt, pi] = mesh_of(plate, true);
  auto [ap, at, ai] = mesh_of(prism, false);
  // glTF is Y-up: the scene's Z-up is rotated -90 degrees about X by a root node.
  const int plate_mesh = b.add_mesh("plate", pp, pt, pi), arm_mesh = b.add_mesh("arm", ap, at, ai);
  const int plate_node = b.add_node({{"name", "plate"}, {"mesh", plate_mesh}}, false);
  const int arm_node = b.add_node({{"name", "arm"}, {"mesh", arm_mesh}}, false);
  const int pivot =
      b.add_node({{"name", "pivot"}, {"translation", {0, 0, 5}}, {"children", {arm_node}}}, false);
  b.add_node(
      {{"name", "root"}, {"rotation", {-0.70710678, 0, 0, 0.70710678}}, {"children", {plate_node, pivot}}},
      true);
  std::vector<float> times, quats;
  for (int f = 0; f <= 257; ++f) {
    const double t = f / 24.0, a = swing(t);
    times.push_back(float(t));
    quats.insert(quats.end(), {0.f, float(std::sin(a / 2)), 0.f, float(std::cos(a / 2))});
  }
  const int in = b.add_floats(times, 1), out = b.add_floats(quats, 4);
  b.doc["animations"] =
      json::array({{{"name", "swing"},
                    {"samplers", {{{"input", in}, {"output", out}, {"interpolation", "LINEAR"}}}},
                    {"channels", {{{"sampler", 0}, {"target", {{"node", pivot}, {"path", "rotation"}}}}}}}});
  const std::string path = folder + "/thesis.gltf";
  std::ofstream(path) << b.gltf_text();
  return path;
}

void BM_ThesisBare(benchmark::State& state) {
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
  static auto s = thesis_samples();
  proximity::ProximitySettings cfg;
  cfg.threshold = 1.5f;
  size_t contacts = 0;
  for (auto _ : state) contacts = proximity::filter_contacts(*s, cfg).contacts->size();
  state.counters["contacts"] = double(contacts);
}

// Arg: threads. Scene file to contacts; "load_ms" is scene.load's share (parsing the file).
void BM_ThesisGraph(benchmark::State& state) {
  static files::TempDir dir("bench-thesis");
  static const std::string file = thesis_gltf(dir.path().string());
  const json doc = {{"texgraph", 1},
                    {"nodes",
                     {{"scene", {{"type", "scene.load"}, {"params", {{"source", file}}}}},
                      {"sample", {{"type", "animation.sample"}, {"inputs", {{"scene", "scene"}}}}},
                      {"contacts",
                       {{"type", "proximity.filter"},
                        {"inputs", {{"samples", "sample"}}},
                        {"params", {{"threshold", 1.5}}}}}}},
                    {"outputs", {"contacts"}}};
  const ResolvedGraph g =
      Graph::load_string(doc.dump(), dir.path(), "thesis.json").resolve(dir.path() / "out");
  EvalOptions opt;
  opt.threads = int(state.range(0));
  size_t contacts = 0;
  double load = 0;
  for (auto _ : state) {
    CacheOptions cache;
    cache.use_disk = false;
    Evaluator ev(cache);
    EvalResult r = ev.evaluate(g, opt);
    contacts = std::dynamic_pointer_cast<const Contacts>(r.value("contacts"))->size();
    for (const NodeStats& n : r.nodes)
      if (n.id == "scene") load += n.seconds;
  }
  state.counters["contacts"] = double(contacts);
  state.counters["load_ms"] = 1e3 * load / double(state.iterations());
}

imaging::HistogramParams hist_params(int res) {
  imaging::HistogramParams p;
  p.width = p.height = res;
  p.direction = false;  // as graphs/scratch_texels.json's histogram
  return p;
}

enum TexelPath { Materialized = 0, Streamed = 1, Summed = 2 };

// FNV-1a (32 bits, exact in a double counter) of the histogram's serialized sums: equal digests across
// paths and thread counts show the same bytes.
// The bytes are hashed as they are written, so the digest adds nothing to the peak RSS.
class HashBuf final : public std::streambuf {
 public:
  uint32_t h = 2166136261u;

 protected:
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) add(char(c));
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    for (std::streamsize i = 0; i < n; ++i) add(s[i]);
    return n;
  }

 private:
  void add(char c) { h = (h ^ uint8_t(c)) * 16777619u; }
};

double digest(const imaging::HistogramAccumulator& acc) {
  HashBuf buf;
  std::ostream out(&buf);
  acc.serialize(out);
  return double(buf.h);
}

// One texel run along `path`; returns the contact count (and the histogram's digest in `hash`).
size_t texel_run(const std::shared_ptr<test::TestSamples>& s, float threshold, int res, int path,
                 double* hash = nullptr) {
  proximity::TexelSettings cfg;
  cfg.threshold = threshold, cfg.width = cfg.height = res;
  size_t contacts = 0;
  if (path == Summed) {
    auto stream = proximity::texel_contact_stream(s, cfg).contacts;
    const auto& sums = dynamic_cast<const UvSumSource&>(*stream);
    const imaging::HistogramParams hp = hist_params(res);
    imaging::HistogramAccumulator acc(hp);
    sums.uv_sums(0, stream->time_count(), hp.weight, hp.direction,
                 [&](std::span<const UvSums> batch) {
                   for (const auto& e : batch) contacts += e.contacts;
                   acc.add(batch);
                 },
                 {});
    benchmark::DoNotOptimize(acc.result());
    if (hash) *hash = digest(acc);
  } else if (path == Streamed) {
    auto stream = proximity::texel_contact_stream(s, cfg).contacts;
    imaging::HistogramAccumulator acc(hist_params(res));
    stream->stream(0, stream->time_count(), [&](const Contacts& c, size_t first) {
      contacts += c.size() - first;
      acc.add(c, first);
    });
    benchmark::DoNotOptimize(acc.result());
    if (hash) *hash = digest(acc);
  } else {
    auto list = proximity::bake_texel_contacts(*s, cfg).contacts;
    contacts = list->size();
    imaging::HistogramAccumulator acc(hist_params(res));
    acc.add(*list);
    benchmark::DoNotOptimize(acc.result());
    if (hash) *hash = digest(acc);
  }
  return contacts;
}

// The scratch_default graph up to the histogram, with surface sampling over `frames` frames.
void surface_run(size_t frames) {
  Graph g = Graph::load_file(find_graph_file("scratch_default.json"));
  g.set_assignment("sample.sampling=surface");
  g.set_assignment("sample.density=16");  // 800 points: 10^5 frames in about a minute
  g.set_assignment("frames=[1," + std::to_string(frames) + "]");
  g.set_outputs({"hist"});
  CacheOptions cache;
  cache.use_disk = false;
  Evaluator ev(cache);
  benchmark::DoNotOptimize(ev.evaluate(g.resolve("/tmp/bench_memory_out")));
}

long status_kb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::atol(line.c_str() + std::strlen(key));
  return -1;
}

// What a child run reports: its peak RSS and, for texel runs, the histogram's digest.
struct ChildReport {
  double peak_mb = -1, digest = -1;
};

// Runs `args` in a child process of this binary (peak_mb -1 on failure).
ChildReport child_run(const std::string& args) {
  ChildReport r;
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof(self) - 1);
  if (n <= 0) return r;
  self[n] = 0;
  const std::string cmd = std::string("'") + self + "' --child " + args;
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  long kb = -1;
  double d = -1;
  const int got = std::fscanf(p, "peak_kb %ld digest %lf", &kb, &d);
  ::pclose(p);
  if (got >= 1 && kb >= 0) r.peak_mb = double(kb) / 1024.0;
  if (got == 2) r.digest = d;
  return r;
}
double child_peak_mb(const std::string& args) { return child_run(args).peak_mb; }

// Args: threshold x 10, resolution, measure memory (1).
void texel_bench(benchmark::State& state, int path) {
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
  static auto s = box_arm();
  const float threshold = float(state.range(0)) / 10.f;
  const int res = int(state.range(1));
  size_t contacts = 0;
  for (auto _ : state) contacts = texel_run(s, threshold, res, path);
  state.counters["contacts"] = double(contacts);
  if (state.range(2)) {
    const std::string args =
        "texel " + std::to_string(threshold) + " " + std::to_string(res) + " " + std::to_string(path);
    const ChildReport two = child_run(args + " 2"), one = child_run(args + " 1");
    state.counters["peak_rss_MB"] = two.peak_mb;
    state.counters["digest"] = two.digest;
    state.counters["same_1thread"] = double(one.digest == two.digest && two.digest >= 0);
  }
}
void BM_TexelSummed(benchmark::State& state) { texel_bench(state, Summed); }
void BM_TexelStreamed(benchmark::State& state) { texel_bench(state, Streamed); }
void BM_TexelMaterialized(benchmark::State& state) { texel_bench(state, Materialized); }
// Args: threshold x 10, resolution. One run in a child: its wall time and peak RSS.
void texel_child(benchmark::State& state, int path) {
  double mb = 0;
  for (auto _ : state)
    mb = child_peak_mb("texel " + std::to_string(float(state.range(0)) / 10.f) + " " +
                       std::to_string(state.range(1)) + " " + std::to_string(path) + " 2");
  state.counters["peak_rss_MB"] = mb;
}
void BM_TexelSummedChild(benchmark::State& state) { texel_child(state, Summed); }
void BM_TexelStreamedChild(benchmark::State& state) { texel_child(state, Streamed); }

// Baseline: the bare Embree loop, every texel's point queried against the scratcher's surface at every
// frame (no culling, no contact records), 2 threads, over the first `frames` frames; "s_256_frames" is
// its time scaled to the 256 frames BM_TexelSummed bakes. Args: threshold x 10, resolution, frames.
void BM_TexelBareEmbree(benchmark::State& state) {
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
  static auto s = box_arm();
  const float threshold = float(state.range(0)) / 10.f;
  const int res = int(state.range(1));
  const size_t frames = size_t(state.range(2));
  const auto texels = proximity::rasterize_texels(s->scratchee.uv_sets[0], s->scratchee.triangles, res, res);
  std::vector<glm::vec3> x(texels.texels.size());
  const auto& p = s->scratchee.positions;
  for (size_t i = 0; i < x.size(); ++i) {
    const auto& tx = texels.texels[i];
    const glm::uvec3 t = s->scratchee.triangles[tx.triangle];
    x[i] = p[t.x] + tx.b1 * (p[t.y] - p[t.x]) + tx.b2 * (p[t.z] - p[t.x]);
  }
  size_t kept = 0;
  for (auto _ : state) {
    std::atomic<size_t> k{0};
    proximity::TriangleBvh bvh;
    for (size_t f = 0; f < frames; ++f) {
      if (f == 0)
        bvh.build(s->points[f], s->scratcher_tris, proximity::TriangleBvh::Usage::Dynamic);
      else
        bvh.update(s->points[f]);
      tbb::parallel_for(size_t(0), (x.size() + 4095) / 4096, [&](size_t c) {
        size_t h = 0;
        proximity::ClosestHit hit;
        for (size_t i = c * 4096, e = std::min(x.size(), i + 4096); i < e; ++i)
          h += bvh.closest(x[i], threshold, hit);
        k += h;
      });
    }
    kept = k;
  }
  state.counters["contacts"] = double(kept);
  state.counters["s_256_frames"] = benchmark::Counter(
      double(frames) / 256.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Arg: frames. Time of one run in the child; peak RSS of the child.
void BM_SurfaceFrames(benchmark::State& state) {
  double mb = 0;
  for (auto _ : state) mb = child_peak_mb("surface " + std::to_string(state.range(0)));
  state.counters["peak_rss_MB"] = mb;
  state.counters["frames"] = double(state.range(0));
}

}  // namespace

BENCHMARK(BM_TexelSummed)
    ->Args({10, 1024, 1})
    ->Args({20, 1024, 1})
    ->Iterations(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TexelBareEmbree)
    ->Args({10, 1024, 16})
    ->Iterations(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TexelStreamed)
    ->Args({10, 1024, 1})
    ->Args({20, 1024, 1})
    ->Iterations(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TexelSummedChild)->Args({20, 4096})->Iterations(1)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TexelStreamedChild)
    ->Args({20, 4096})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TexelMaterialized)
    ->Args({10, 1024, 1})
    ->Args({20, 1024, 1})
    ->Iterations(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThesisBare)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThesisGraph)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SurfaceFrames)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  if (argc >= 3 && std::strcmp(argv[1], "--child") == 0) {
    if (std::strcmp(argv[2], "texel") == 0 && argc == 7) {
      tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(std::atoi(argv[6])));
      double hash = -1;
      texel_run(box_arm(), std::stof(argv[3]), std::atoi(argv[4]), std::atoi(argv[5]), &hash);
      std::printf("peak_kb %ld digest %.0f\n", status_kb("VmHWM:"), hash);
    } else if (std::strcmp(argv[2], "surface") == 0 && argc == 4) {
      tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 2);
      surface_run(size_t(std::atol(argv[3])));
      std::printf("peak_kb %ld\n", status_kb("VmHWM:"));
    } else {
      return 2;
    }
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
