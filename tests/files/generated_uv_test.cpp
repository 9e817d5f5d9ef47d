// Maps on scratchees without UVs: animation.sample's uv_set "auto" falls back to a generated layout,
// and everything downstream that knows about UV islands (island-aware filters, dilation, stroke links,
// uv.mask) works on it. Through the public API, on a skinned two-part glTF written here and on the
// Khronos BoxAnimated sample (no UVs either).
//
// The written scene: "body" is skinned to two joints; its mesh has two primitives (parts), a slab
// x, z in [-1, 1], y in [-0.25, 0] on joint "base", and a post (radius 0.2, y in [0, 0.6]) on joint
// "hinge", which rises 0.02 over the second. Neither has UVs. "tool" is a thin triangle with its tip at
// its origin, the other corners 1 unit higher, moved (LINEAR, keys at 0 s and 1 s) along
// T(t) = (-0.9 + 1.8 t, 0.05, 0.5): over the slab's top face, clear of the post (0.3 away at least).
// Threshold 0.1: only the tip is in reach. Hand-derived, frame f (t = f / 24, f = 1..24): one contact at
// (-0.9 + 0.075 f, 0, 0.5), distance 0.05, all on the slab's top face, which is flat: one chart, so
// consecutive contacts are linked and their UVs lie on a straight line, 0.075 * s apart, where s is
// the layout's UV length per scene unit (the same on every chart: sqrt(UV area / world area)).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numeric>

#include "../scene/uv_layout_checks.h"
#include "../scene/uv_test_meshes.h"
#include "scene/lazy_samples.h"
#include "scene_files.h"
#include "texgraph/json.h"
#include "texgraph/texgraph.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace files {
namespace {

constexpr int kRes = 1024;  // the layout's padding is 4 texels here
constexpr double kThreshold = 0.1;

Vec3 tool_at(double t) { return {float(-0.9 + 1.8 * t), 0.05f, 0.5f}; }

void add_part(json& prims, GltfBuilder& b, const uvtest::Mesh& m, uint16_t joint) {
  std::vector<float> p, w;
  std::vector<uint16_t> j, idx;
  for (const glm::vec3& q : m.positions) {
    p.insert(p.end(), {q.x, q.y, q.z});
    w.insert(w.end(), {1, 0, 0, 0});
    j.insert(j.end(), {joint, 0, 0, 0});
  }
  for (const glm::uvec3& t : m.triangles)
    idx.insert(idx.end(), {uint16_t(t.x), uint16_t(t.y), uint16_t(t.z)});
  prims.push_back({{"attributes",
                    {{"POSITION", b.add_floats(p, 3)},
                     {"JOINTS_0", b.add_u16_attribute(j, 4)},
                     {"WEIGHTS_0", b.add_floats(w, 4)}}},
                   {"indices", b.add_indices(idx)},
                   {"mode", 4}});
}

fs::path write_scene(const TempDir& dir) {
  uvtest::Mesh slab = uvtest::cube(6), post = uvtest::cylinder(24, 4, 3);
  for (auto& q : slab.positions) q = {q.x, (q.y - 1) / 8, q.z};
  for (auto& q : post.positions) q = {0.2f * q.x, 0.3f * (q.y + 1), 0.2f * q.z};
  GltfBuilder b;
  json prims = json::array();
  add_part(prims, b, slab, 0);
  add_part(prims, b, post, 1);
  b.doc["meshes"].push_back({{"name", "body_mesh"}, {"primitives", prims}});
  const int hinge = b.add_node({{"name", "hinge"}}, false);
  const int base = b.add_node({{"name", "base"}, {"children", {hinge}}}, true);
  std::vector<float> identity;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 16; ++i) identity.push_back(i % 5 == 0 ? 1.f : 0.f);
  b.doc["skins"] = json::array({{{"joints", {base, hinge}}, {"inverseBindMatrices", b.add_mat4s(identity)}}});
  b.add_node({{"name", "body"}, {"mesh", 0}, {"skin", 0}}, true);
  b.animate_translation(hinge, {0.f, 1.f}, {{0, 0, 0}, {0, 0.02f, 0}});
  const int tool = b.add_mesh("tool_mesh", {{0, 0, 0}, {0.1f, 1, 0}, {0, 1, 0.1f}}, {}, {0, 1, 2});
  const int tn = b.add_node({{"name", "tool"}, {"mesh", tool}}, true);
  b.animate_translation(tn, {0.f, 1.f}, {tool_at(0), tool_at(1)});
  const fs::path file = dir / "body.gltf";
  write_file(file, b.gltf_text());
  return file;
}

struct Maps {
  std::vector<Warning> warnings;
  std::shared_ptr<const scene::LazySamples> samples;
  std::shared_ptr<const Contacts> contacts;
  std::shared_ptr<const Image> hist, aware, plain, dilated, mask;
};

Maps run(const fs::path& dir, const std::string& source, const std::string& scratcher,
         const std::string& scratchee, std::pair<int, int> frames, double threshold) {
  auto node = [](const char* type, json inputs, json params) {
    return json{{"type", type}, {"inputs", std::move(inputs)}, {"params", std::move(params)}};
  };
  const json res = {kRes, kRes};
  const json graph = {
      {"texgraph", 1},
      {"nodes",
       {{"scene", node("scene.load", json::object(), {{"source", source}})},
        {"sample", node("animation.sample", {{"scene", "scene"}},
                        {{"scratcher", scratcher},
                         {"scratchee", scratchee},
                         {"frames", {frames.first, frames.second}}})},
        {"contacts", node("proximity.filter", {{"samples", "sample"}}, {{"threshold", threshold}})},
        {"hist",
         node("histogram", {{"contacts", "contacts.contacts"}}, {{"resolution", res}, {"splat", "segment"}})},
        {"aware", node("filter.box", {{"image", "hist.image"}, {"layout", "contacts.layout"}},
                       {{"radius", 32}, {"island_aware", true}})},
        {"plain", node("filter.box", {{"image", "hist.image"}}, {{"radius", 32}})},
        {"dilated", node("dilate", {{"image", "aware"}, {"layout", "contacts.layout"}}, {{"pixels", 4}})},
        {"mask",
         node("uv.mask", {{"layout", "contacts.layout"}}, {{"resolution", res}, {"output", "id"}})}}}};
  Graph g = Graph::load_string(graph.dump(), dir, "generated_uv.json");
  g.set_outputs({"sample", "contacts", "hist", "aware", "plain", "dilated", "mask"});
  CacheOptions memory;
  memory.use_disk = false;
  Evaluator ev(memory);
  EvalResult r = ev.evaluate(g.resolve(dir / "out"));
  auto image = [&](const char* n) { return std::dynamic_pointer_cast<const Image>(r.value(n, "image")); };
  return {r.warnings,
          std::dynamic_pointer_cast<const scene::LazySamples>(r.value("sample", "samples")),
          std::dynamic_pointer_cast<const Contacts>(r.value("contacts", "contacts")),
          image("hist"),
          image("aware"),
          image("plain"),
          image("dilated"),
          image("mask")};
}

// The layout as the scratchee carries it, checked like the unit tests' layouts; its charts are the
// connected pieces over shared vertices (the layout splits vertices wherever charts meet).
uvtest::LayoutReport check_scratchee_layout(const scene::LazySamples& s) {
  const TriMesh& m = s.scratchee_mesh(0);
  scene::GeneratedUvs g;
  g.uv = m.uv_sets.at(size_t(s.scratchee_uv_set(0)));
  g.triangles = m.triangles;
  g.source_vertex.resize(m.positions.size());
  std::iota(g.source_vertex.begin(), g.source_vertex.end(), 0u);
  std::vector<uint32_t> root(m.positions.size());
  std::iota(root.begin(), root.end(), 0u);
  auto find = [&](uint32_t x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  for (const glm::uvec3& t : m.triangles) root[find(t.y)] = find(t.x), root[find(t.z)] = find(t.x);
  std::vector<uint32_t> id(m.positions.size(), UINT32_MAX);
  for (const glm::uvec3& t : m.triangles) {
    const uint32_t r = find(t.x);
    if (id[r] == UINT32_MAX) id[r] = g.chart_count++;
    g.chart.push_back(id[r]);
  }
  return uvtest::check_layout(m.positions, g, scene::UvGenerateOptions{}.padding);
}

std::vector<Warning> uv_warnings(const Maps& r) {
  std::vector<Warning> out;
  for (const Warning& w : r.warnings)
    if (w.message.find("no UVs") != std::string::npos) out.push_back(w);
  return out;
}

float at(const Image& im, int x, int y) { return im.first().at(x, y); }

TEST(GeneratedUv, SkinnedTwoPartSceneWithoutUvsGetsMapsOnAGeneratedLayout) {
  TempDir dir("generated-uv");
  write_scene(dir);
  const Maps r = run(dir.path(), "body.gltf", "tool", "body", {1, 24}, kThreshold);
  ASSERT_TRUE(r.samples && r.contacts && r.hist && r.aware && r.plain && r.dilated && r.mask);

  // "auto" found no UVs, generated a layout and said so.
  const std::vector<Warning> uv = uv_warnings(r);
  ASSERT_EQ(uv.size(), 1u);
  EXPECT_EQ(uv[0].node, "sample");
  EXPECT_EQ(uv[0].type, "animation.sample");
  EXPECT_NE(uv[0].message.find("'body' has no UVs"), std::string::npos) << uv[0].message;
  const uvtest::LayoutReport layout = check_scratchee_layout(*r.samples);
  EXPECT_GT(layout.min_signed_area, 0.0);
  EXPECT_EQ(layout.overlap_texels, 0u);
  EXPECT_EQ(layout.padding_conflicts, 0u);
  EXPECT_LE(layout.density_spread, 1.10);
  EXPECT_GE(layout.charts, 6u + 5u);  // the slab's six faces; the post's two caps and a side of 3+ pieces

  // The hand-derived contacts: one per frame on the slab's top, linked into one stroke.
  const Contacts& c = *r.contacts;
  ASSERT_EQ(c.size(), 24u);
  const TriMesh& mesh = r.samples->scratchee_mesh(0);
  double world = 0, uv_area = 0;
  for (const glm::uvec3& t : mesh.triangles) {
    const auto& uv = mesh.uv_sets[size_t(r.samples->scratchee_uv_set(0))];
    world += 0.5 * glm::length(glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                          mesh.positions[t.z] - mesh.positions[t.x]));
    uv_area += 0.5 * std::abs(uvtest::cross2(glm::dvec2(uv[t.y] - uv[t.x]), glm::dvec2(uv[t.z] - uv[t.x])));
  }
  const double s = std::sqrt(uv_area / world);
  for (size_t i = 0; i < c.size(); ++i) {
    const double x = -0.9 + 0.075 * double(i + 1);
    EXPECT_NEAR(c.position[i].x, x, 1e-5) << i;
    EXPECT_NEAR(c.position[i].y, 0.0, 1e-5) << i;
    EXPECT_NEAR(c.position[i].z, 0.5, 1e-5) << i;
    EXPECT_NEAR(c.distance[i], 0.05, 1e-5) << i;
    EXPECT_EQ(c.previous[i], i == 0 ? -1 : int32_t(i - 1)) << "one stroke on one island";
    if (i > 0) {
      EXPECT_NEAR(glm::length(c.uv[i] - c.uv[i - 1]), 0.075 * s, 1e-3 * s) << i;
    }
    if (i > 1) {  // on a straight line
      const glm::dvec2 a(c.uv[0]), b(c.uv[i - 1]), d(c.uv[i]);
      EXPECT_NEAR(uvtest::cross2(b - a, d - a) / glm::length(d - a), 0.0, 1e-4) << i;
    }
  }

  // The maps: every contact texel on the top face's island; the island-aware filter keeps to it,
  // the plain one (radius 32) spills past the face's edge (0.1 from the stroke's ends: 25 texels); dilation
  // pads past the islands and leaves them as they were.
  const Image &hist = *r.hist, &aware = *r.aware, &plain = *r.plain, &dilated = *r.dilated, &ids = *r.mask;
  const float top = at(ids, int(c.uv[0].x * kRes), kRes - 1 - int(c.uv[0].y * kRes));
  ASSERT_GT(top, 0.f);
  size_t stroke = 0, spilled_plain = 0, spilled_aware = 0, padded = 0, changed_inside = 0;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x) {
      const float id = at(ids, x, y);
      if (at(hist, x, y) > 0) {
        ++stroke;
        EXPECT_EQ(id, top) << x << "," << y;
      }
      if (id != top && at(plain, x, y) > 0) ++spilled_plain;
      if (id != top && at(aware, x, y) > 0) ++spilled_aware;
      if (id == 0 && at(dilated, x, y) > 0) ++padded;
      if (id > 0 && at(dilated, x, y) != at(aware, x, y)) ++changed_inside;
    }
  std::cout << "UV per unit " << s << ", stroke texels " << stroke << ", plain filter outside the island "
            << spilled_plain << ", dilated texels outside the islands " << padded << "\n";
  const double stroke_texels = 1.725 * s * kRes;  // frames 1..24 span 23 * 0.075 = 1.725 units
  EXPECT_GE(double(stroke), 0.9 * stroke_texels);
  EXPECT_GT(spilled_plain, 0u);
  EXPECT_EQ(spilled_aware, 0u);
  EXPECT_GT(padded, 0u);
  EXPECT_EQ(changed_inside, 0u);
}

TEST(GeneratedUv, BoxAnimatedSampleGetsMaps) {
  const fs::path file = fs::path(TEXGRAPH_SHARED_DIR) / "data/gltf/BoxAnimated/BoxAnimated.gltf";
  if (!fs::exists(file)) GTEST_SKIP() << "Khronos sample not found: " << file;
  TempDir dir("generated-uv-box");
  // The inner box (nodes[2]) turns and slides inside the outer one (nodes[3]); neither has UVs.
  const Maps r = run(dir.path(), file.string(), "nodes?2?", "nodes?3?", {0, 60}, 0.15);
  ASSERT_TRUE(r.samples && r.contacts && r.hist && r.mask);
  EXPECT_EQ(uv_warnings(r).size(), 1u);
  const uvtest::LayoutReport layout = check_scratchee_layout(*r.samples);
  EXPECT_GT(layout.min_signed_area, 0.0);
  EXPECT_EQ(layout.overlap_texels, 0u);
  EXPECT_EQ(layout.padding_conflicts, 0u);
  EXPECT_LE(layout.density_spread, 1.10);
  ASSERT_GT(r.contacts->size(), 0u);
  size_t outside = 0, texels = 0;
  for (int y = 0; y < kRes; ++y)
    for (int x = 0; x < kRes; ++x)
      if (at(*r.hist, x, y) > 0) ++texels, outside += at(*r.mask, x, y) > 0 ? 0 : 1;
  std::cout << layout.charts << " charts, " << r.contacts->size() << " contacts on " << texels << " texels\n";
  EXPECT_GT(texels, 0u);
  EXPECT_EQ(outside, 0u);
}

}  // namespace
}  // namespace files
TEXGRAPH_END_NAMESPACE  // namespace texgraph
