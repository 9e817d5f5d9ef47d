// animation.sample's value: times, pairs, lazy evaluation from many threads, serialization, and
// surface sampling that does not depend on tessellation.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <sstream>

#include "scene/animation_eval.h"
#include "scene/lazy_samples.h"
#include "scene/primitives.h"
#include "scene/scene_load.h"
#include "test_util.h"

using namespace texgraph::scene;

namespace {

// Two boxes in a Maya-style namespace over two UV'd plates; arm2 slides along x at 1 unit/s.
std::shared_ptr<Scene> two_arm_scene() {
  auto s = std::make_shared<Scene>();
  s->meshes.push_back(make_box_grid("box", {-0.5, 0, -0.5}, {0.5, 1, 0.5}, 1, 1, 1));
  s->meshes.push_back(make_plate("plate", 10, 2));
  auto add = [&](const std::string& name, uint32_t mesh, glm::dvec3 t) {
    SceneNode n;
    n.name = name;
    n.meshes = {mesh};
    n.rest_translation = t;
    n.rest = compose_trs(t, n.rest_rotation, n.rest_scale);
    s->nodes.push_back(n);
    return s->nodes.size() - 1;
  };
  add("rig:arm1", 0, {0, 1, 0});
  const size_t arm2 = add("rig:arm2", 0, {2, 1, 0});
  add("plate", 1, {0, 0, 0});
  add("ground", 1, {0, -1, 0});
  Track& tr = s->nodes[arm2].translation;
  tr.width = 3;
  tr.times = {0, 10};
  tr.values = {2, 1, 0, 12, 1, 0};
  s->time_end = 10;
  validate_scene(*s);
  return s;
}

}  // namespace

TEST(LazySamples, TimesAndFramesWithSubstepsAndFps) {
  SampleSettings s;
  s.first_frame = 3;
  s.last_frame = 5;
  s.substeps = 4;
  auto a = LazySamples::create(load_scene("builtin:pendulum", {}), s);
  ASSERT_EQ(a->times().size(), 12u);
  for (size_t i = 0; i < 12; ++i) {
    EXPECT_DOUBLE_EQ(a->frames()[i], 3 + 0.25 * double(i));
    EXPECT_DOUBLE_EQ(a->times()[i], (3 + 0.25 * double(i)) / 24.0);
  }
  s.fps = 30;
  auto b = LazySamples::create(load_scene("builtin:pendulum", {}), s);
  EXPECT_DOUBLE_EQ(b->times()[4], 4 / 30.0);
  // A single frame is a valid range.
  s.first_frame = s.last_frame = 7;
  s.substeps = 1;
  EXPECT_EQ(LazySamples::create(load_scene("builtin:pendulum", {}), s)->times().size(), 1u);
}

TEST(LazySamples, PairsFromGlobsNamespacesAndExplicitLists) {
  auto scene = two_arm_scene();
  SampleSettings s;
  s.first_frame = 0;
  s.last_frame = 24;
  s.scratcher = {"arm*"};  // matches rig:arm1 and rig:arm2 with the namespace ignored
  s.scratchee = {"plate", "ground"};
  auto a = LazySamples::create(scene, s);
  ASSERT_EQ(a->pair_count(), 4u);
  EXPECT_EQ(a->pair(0).scratcher, "rig:arm1");
  EXPECT_EQ(a->pair(0).scratchee, "plate");
  EXPECT_EQ(a->pair(3).scratcher, "rig:arm2");
  EXPECT_EQ(a->pair(3).scratchee, "ground");
  s.pairs = {"arm2>ground", "rig:arm1>plate"};
  auto b = LazySamples::create(scene, s);
  ASSERT_EQ(b->pair_count(), 2u);
  EXPECT_EQ(b->pair(0).scratcher, "rig:arm2");
  EXPECT_EQ(b->pair(0).scratchee, "ground");
  EXPECT_EQ(b->pair(1).scratchee, "plate");
  // An object never scratches itself: "*" x "plate" skips plate>plate.
  s.pairs.clear();
  s.scratcher = {"*"};
  s.scratchee = {"plate"};
  EXPECT_EQ(LazySamples::create(scene, s)->pair_count(), 3u);
  // The scratchee's transform and points at a time: arm2 at x = 2 + t.
  s.scratcher = {"arm2"};
  auto c = LazySamples::create(scene, s);
  std::vector<glm::vec3> P, V;
  c->scratcher_points(0, 12, P, V);  // frame 12 = 0.5 s
  float min_x = 1e9f;
  for (const auto& p : P) min_x = std::min(min_x, p.x);
  EXPECT_NEAR(min_x, 2.5 - 0.5, 1e-6);
  for (const auto& v : V) EXPECT_NEAR(v.x, 1.0, 1e-6);
  EXPECT_TRUE(c->scratchee_rigid(0));
  EXPECT_EQ(c->scratchee_transform(0, 12), glm::dmat4(1.0));
}

TEST(LazySamples, ThreadSafeAndIdenticalToSerialEvaluation) {
  LoadOptions lo;
  lo.subdivisions = 27;
  SampleSettings s;
  s.first_frame = 1;
  s.last_frame = 128;
  s.sampling = SamplingMode::Surface;
  auto samples = LazySamples::create(load_scene("builtin:pendulum", lo), s);
  const size_t n = samples->times().size();
  std::vector<std::vector<glm::vec3>> serial(n), parallel(n), sv(n), pv(n);
  for (size_t t = 0; t < n; ++t) samples->scratcher_points(0, t, serial[t], sv[t]);
  tbb::parallel_for(size_t(0), n, [&](size_t t) { samples->scratcher_points(0, t, parallel[t], pv[t]); });
  EXPECT_EQ(serial, parallel);
  EXPECT_EQ(sv, pv);
}

TEST(LazySamples, SerializeRoundTripReproducesPoints) {
  LoadOptions lo;
  lo.subdivisions = 3;
  SampleSettings s;
  s.first_frame = 10;
  s.last_frame = 40;
  s.substeps = 3;
  s.sampling = SamplingMode::Surface;
  s.density = 5;
  s.seed = 42;
  auto a = LazySamples::create(load_scene("builtin:pendulum", lo), s);
  std::stringstream buf;
  ASSERT_TRUE(a->serialize(buf));
  auto value = LazySamples::read(buf);
  auto b = std::dynamic_pointer_cast<const LazySamples>(value);
  ASSERT_TRUE(b);
  ASSERT_EQ(a->times(), b->times());
  ASSERT_EQ(a->point_count(0), b->point_count(0));
  std::vector<glm::vec3> pa, va, pb, vb;
  for (size_t t = 0; t < a->times().size(); t += 7) {
    a->scratcher_points(0, t, pa, va);
    b->scratcher_points(0, t, pb, vb);
    EXPECT_EQ(pa, pb);
    EXPECT_EQ(va, vb);
  }
  // The scene alone round-trips to the same bytes.
  std::stringstream s1, s2;
  ASSERT_TRUE(a->scene().serialize(s1));
  auto scene2 = Scene::read(s1);
  ASSERT_TRUE(scene2->serialize(s2));
  std::stringstream s1b;
  a->scene().serialize(s1b);
  EXPECT_EQ(s1b.str(), s2.str());
  // A damaged stream is refused with an exception, not a crash.
  std::string bytes = s1b.str();
  bytes.resize(bytes.size() / 2);
  std::stringstream broken(bytes);
  EXPECT_THROW(Scene::read(broken), std::exception);
}

TEST(SurfaceSampling, AreaWeightedAndIndependentOfTessellation) {
  // The 8-vertex prism and the 226-vertex one have the same surface: same point count, same
  // distribution of points along the arm and across its faces.
  const double density = 40;
  std::vector<std::vector<double>> histo;
  std::vector<size_t> bottom;
  for (int sub : {0, 27}) {
    LoadOptions lo;
    lo.subdivisions = sub;
    lo.noise_amplitude_deg = 0;
    SampleSettings s;
    s.first_frame = s.last_frame = 1;
    s.sampling = SamplingMode::Surface;
    s.density = density;
    auto samples = LazySamples::create(load_scene("builtin:pendulum", lo), s);
    const PendulumGeometry g;
    const double area = 4 * g.arm_width * g.arm_length + 2 * g.arm_width * g.arm_width;
    EXPECT_EQ(samples->point_count(0), size_t(std::round(area * density)));
    // Local (arm-space) positions: y in [-L, 0] along the arm, |x|,|z| <= w/2 on the surface.
    const Scene& scene = samples->scene();
    const glm::dmat4 inv =
        glm::inverse(world_transform(scene, uint32_t(scene.find_node("arm")), samples->times()[0]));
    std::vector<glm::vec3> P, V;
    samples->scratcher_points(0, 0, P, V);
    std::vector<double> h(12, 0);
    size_t on_bottom = 0;
    for (const auto& p : P) {
      const glm::dvec3 q = glm::dvec3(inv * glm::dvec4(glm::dvec3(p), 1));
      const double hw = g.arm_width / 2;
      const double to_surface = std::min({hw - std::abs(q.x), hw - std::abs(q.z), -q.y, q.y + g.arm_length});
      EXPECT_NEAR(to_surface, 0.0, 1e-4);  // on the surface
      h[std::min<size_t>(11, size_t((q.y + g.arm_length) / g.arm_length * 12))] += 1.0 / double(P.size());
      on_bottom += std::abs(q.y + g.arm_length) < 1e-4;
    }
    histo.push_back(h);
    bottom.push_back(on_bottom);
    // Stratified: the bottom face gets its share of the area to within one point.
    EXPECT_NEAR(double(on_bottom), double(P.size()) * g.arm_width * g.arm_width / area, 1.0);
  }
  for (size_t b = 0; b < 12; ++b) EXPECT_NEAR(histo[0][b], histo[1][b], 0.01) << "slice " << b;
}

TEST(SurfaceSampling, DeterministicPerSeed) {
  std::vector<AreaTriangle> tris = {{0, {0, 1, 2}, 1.0}, {0, {0, 2, 3}, 3.0}, {1, {0, 1, 2}, 0.0}};
  const auto a = sample_surface(tris, 400, 1), b = sample_surface(tris, 400, 1),
             c = sample_surface(tris, 400, 2);
  ASSERT_EQ(a.size(), 400u);
  size_t first = 0;
  bool same = true, differs = false;
  for (size_t i = 0; i < a.size(); ++i) {
    same = same && a[i].bary == b[i].bary && a[i].v == b[i].v;
    differs = differs || a[i].bary != c[i].bary;
    first += a[i].v == glm::uvec3(0, 1, 2) && a[i].part == 0;
    EXPECT_NE(a[i].part, 1u);  // never on the zero-area triangle
    EXPECT_NEAR(a[i].bary.x + a[i].bary.y + a[i].bary.z, 1.0, 1e-12);
    EXPECT_GE(std::min({a[i].bary.x, a[i].bary.y, a[i].bary.z}), -1e-12);
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
  EXPECT_NEAR(double(first), 100.0, 1.0);  // a quarter of the area
}

TEST(LazySamples, UvSetByIndexOrName) {
  auto scene = two_arm_scene();
  SampleSettings s;
  s.scratcher = {"rig:arm1"};
  s.first_frame = s.last_frame = 1;
  s.uv_set = "map1";
  EXPECT_EQ(LazySamples::create(scene, s)->scratchee_uv_set(0), 0);
  s.uv_set = "0";
  EXPECT_EQ(LazySamples::create(scene, s)->scratchee_uv_set(0), 0);
}

TEST(LazySamples, ScratcherSurfaceForTexelMode) {
  // The prism's own triangles and vertices over time: the 8 corners (here welded already) move
  // with the arm, and every sampled vertex position is one of the surface's vertices.
  SampleSettings s;
  s.first_frame = 1;
  s.last_frame = 20;
  auto samples = LazySamples::create(load_scene("builtin:pendulum", {}), s);
  const texgraph::Samples* surf = samples.get();
  ASSERT_TRUE(surf->has_scratcher_surface());
  EXPECT_EQ(surf->scratcher_triangles(0).size(), 12u);
  std::vector<glm::vec3> S, P, V;
  for (size_t t : {0u, 19u}) {
    surf->scratcher_surface_positions(0, t, S);
    samples->scratcher_points(0, t, P, V);
    ASSERT_EQ(S.size(), 8u);
    for (const auto& p : P) EXPECT_NE(std::find(S.begin(), S.end(), p), S.end());
    for (const auto& tri : surf->scratcher_triangles(0)) EXPECT_LT(std::max({tri.x, tri.y, tri.z}), 8u);
  }
}
