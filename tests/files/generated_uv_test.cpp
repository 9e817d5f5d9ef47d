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
// The same scene through graphrun, as a user runs it, gives the maps (scratch_default.json) and the
// per-vertex wear .glb (wear_mesh.json), checked against hand-derived per-vertex sums and by the Khronos
// glTF-Validator.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <numeric>
#include <optional>
#include <set>

#include "../scene/uv_layout_checks.h"
#include "../scene/uv_test_meshes.h"
#include "graphrun_support.h"
#include "scene/lazy_samples.h"
#include "scene/scene_load.h"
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

// A .glb's JSON chunk length (glTF 2.0 section 4.4: bytes 12..15, little-endian).
size_t glb_json_length(const std::string& glb) {
  return size_t(uint8_t(glb[12])) | size_t(uint8_t(glb[13])) << 8 | size_t(uint8_t(glb[14])) << 16 |
         size_t(uint8_t(glb[15])) << 24;
}

// The float values of a .glb's accessor (tightly packed, as glTF writers lay out vertex attributes).
std::vector<float> glb_floats(const std::string& glb, const json& doc, size_t accessor) {
  const json& a = doc["accessors"][accessor];
  const json& v = doc["bufferViews"][a["bufferView"].get<size_t>()];
  const size_t json_len = glb_json_length(glb);
  const std::string type = a["type"];
  const size_t n = a["count"].get<size_t>() * (type == "SCALAR" ? 1 : type == "VEC2" ? 2 : 3);
  std::vector<float> out(n);
  const size_t at = 20 + json_len + 8 + v.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0));
  if (a["componentType"] != 5126 || at + 4 * n > glb.size()) return {};
  std::memcpy(out.data(), glb.data() + at, 4 * n);
  return out;
}

// The Khronos glTF-Validator through Node: empty when it passed (no errors, no warnings but "unused
// object"), else its report; nullopt when Node or the npm package is absent.
std::optional<std::string> validator_problems(const fs::path& file) {
  const fs::path modules = fs::path(TEXGRAPH_SOURCE_DIR) / "build" / "npm" / "node_modules";
  if (std::system("command -v node > /dev/null") != 0 ||
      !fs::exists(modules / "gltf-validator" / "package.json"))
    return std::nullopt;
  const fs::path log = file.string() + ".validator.txt";
  const std::string cmd = "NODE_PATH='" + modules.string() + "' node '" + TEXGRAPH_SOURCE_DIR +
                          "/tests/export/validate_gltf.js' '" + file.string() + "' > '" + log.string() +
                          "' 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::cout << report;
  return status == 0 ? std::string() : report;
}

// Hand-derived per-vertex contact sums on the slab's top face (y = 0, a 6 x 6 grid of spacing 1/3).
// cube()'s top face maps (u, v) to z = 2u - 1, x = 2v - 1 and cuts each cell along the diagonal from
// (x_j, z_i) to (x_j + 1/3, z_i + 1/3) (triangles a b c and a c d). Contact f (frames 1..24) is at
// x = -0.9 + 0.075 f, z = 0.5: half way across the cells with z in [1/3, 2/3] (t = 1/2), at s = 3 (x - x_j).
// With s < t it lies in a b c, weights a (x_j, 1/3): 1 - t, b (x_j, 2/3): t - s, c (x_j + 1/3, 2/3): s;
// otherwise in a c d, weights a: 1 - s, c: t, d (x_j + 1/3, 1/3): s - t (no contact lies on a diagonal or
// a grid line). Summed per vertex, listed as (3x, 3z, contacts); the weights of the 24 contacts add to 24.
struct VertexSum {
  int x3, z3;
  double contacts;
};
constexpr VertexSum kTopFace[] = {{-3, 1, 0.75}, {-2, 1, 2.225}, {-1, 1, 2.2},   {0, 1, 2.25}, {1, 1, 2.2},
                                  {2, 1, 2.175}, {3, 1, 0.2},    {-2, 2, 1.875}, {-1, 2, 2.2}, {0, 2, 2.25},
                                  {1, 2, 2.2},   {2, 2, 2.225},  {3, 2, 1.25}};

TEST(GeneratedUv, SkinnedTwoPartSceneWithoutUvsThroughGraphrunGivesMapsAndAPerVertexWearGlb) {
  TempDir dir("generated-uv-graphrun");
  write_scene(dir);
  const std::string sets = " --set scene='" + (dir / "body.gltf").string() +
                           "' --set scratcher=tool --set scratchee=body --set sampling=vertices"
                           " --set threshold=0.1 --set frames=[1,24] --no-cache -q";
  const CommandResult maps =
      run_graphrun(dir.path(), "scratch_default.json --set resolution=[256,256] --out '" +
                                   (dir / "maps").string() + "'" + sets);
  ASSERT_EQ(maps.exit_code, 0) << maps.output;
  const CommandResult wear =
      run_graphrun(dir.path(), "wear_mesh.json --out '" + (dir / "wear").string() + "'" + sets);
  ASSERT_EQ(wear.exit_code, 0) << wear.output;

  // The maps: the heat map is lit along the stroke (1.725 units at about a quarter of the texture per unit)
  // and transparent elsewhere.
  const Picture heat = read_picture(dir / "maps" / "heatmap.png");
  ASSERT_EQ(heat.channels, 4);
  size_t lit = 0;
  for (int y = 0; y < heat.height; ++y)
    for (int x = 0; x < heat.width; ++x) lit += heat.at(x, y, 3) > 0;
  EXPECT_GT(lit, 20u);
  EXPECT_LT(lit, 1000u);
  for (const char* f : {"albedo.png", "normal.png", "height.png", "model.glb", "uv_layout.glb"})
    EXPECT_TRUE(fs::exists(dir / "maps" / f)) << f;

  // The wear mesh: the scratchee (both parts) with _CONTACTS, _DEPTH, _WEAR and COLOR_0 per vertex.
  std::ifstream in(dir / "wear" / "wear_mesh.glb", std::ios::binary);
  const std::string glb((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(glb.size(), 20u);
  ASSERT_EQ(glb.substr(0, 4), "glTF");
  const json doc = json::parse(glb.substr(20, glb_json_length(glb)));
  const json& attributes = doc["meshes"][0]["primitives"][0]["attributes"];
  for (const char* a : {"POSITION", "COLOR_0", "_CONTACTS", "_DEPTH", "_WEAR"})
    ASSERT_TRUE(attributes.contains(a)) << a;
  const std::vector<float> pos = glb_floats(glb, doc, attributes["POSITION"]);
  const std::vector<float> contacts = glb_floats(glb, doc, attributes["_CONTACTS"]);
  const std::vector<float> depth = glb_floats(glb, doc, attributes["_DEPTH"]);
  const std::vector<float> wear_sum = glb_floats(glb, doc, attributes["_WEAR"]);
  ASSERT_EQ(pos.size(), 3 * contacts.size());
  ASSERT_EQ(depth.size(), contacts.size());
  ASSERT_EQ(wear_sum.size(), contacts.size());
  // The slab's 6 faces of 6 x 6 cells (432 triangles) and the post: 24 x 4 quads around, two caps of three
  // rings (120 triangles each): 864 triangles.
  EXPECT_EQ(doc["accessors"][doc["meshes"][0]["primitives"][0]["indices"].get<size_t>()]["count"], 3 * 864);

  // Every contact is 0.05 from the face (depth 0.1 - 0.05) and slides 1.8 units a second: Archard wear
  // 0.05 x 1.8 / 24 per contact. A vertex split at a chart seam carries its position's sums on every copy.
  double total = 0, moment_x = 0, moment_z = 0;
  std::map<std::pair<int, int>, double> top;
  std::set<std::array<float, 3>> counted;
  for (size_t v = 0; v < contacts.size(); ++v) {
    const float x = pos[3 * v], y = pos[3 * v + 1], z = pos[3 * v + 2];
    EXPECT_NEAR(depth[v], 0.05 * contacts[v], 1e-6) << v;
    EXPECT_NEAR(wear_sum[v], 0.05 * 1.8 / 24 * contacts[v], 1e-6) << v;
    if (!(contacts[v] > 0)) continue;
    EXPECT_NEAR(y, 0.f, 1e-6) << "wear off the slab's top face at vertex " << v;
    const std::pair<int, int> grid(int(std::lround(3 * x)), int(std::lround(3 * z)));
    if (top.count(grid)) {
      EXPECT_EQ(top[grid], contacts[v]) << "copies of a vertex differ";
    }
    top[grid] = contacts[v];
    if (counted.insert({x, y, z}).second)
      total += contacts[v], moment_x += contacts[v] * x, moment_z += contacts[v] * z;
  }
  EXPECT_NEAR(total, 24.0, 1e-4);
  // Barycentric weights reproduce positions: the sums' first moment is the contacts' (sum of x over
  // f = 1..24: -21.6 + 0.075 x 300 = 0.9; of z: 24 x 0.5).
  EXPECT_NEAR(moment_x, 0.9, 1e-4);
  EXPECT_NEAR(moment_z, 12.0, 1e-4);
  EXPECT_EQ(top.size(), std::size(kTopFace));
  for (const VertexSum& e : kTopFace) {
    const auto it = top.find({e.x3, e.z3});
    ASSERT_NE(it, top.end()) << e.x3 << "/3, " << e.z3 << "/3";
    EXPECT_NEAR(it->second, e.contacts, 1e-5) << e.x3 << "/3, " << e.z3 << "/3";
  }

  for (const fs::path& f :
       {dir / "wear" / "wear_mesh.glb", dir / "maps" / "model.glb", dir / "maps" / "uv_layout.glb"}) {
    const std::optional<std::string> problems = validator_problems(f);
    if (!problems) {
      std::cout << "Node or the npm package gltf-validator is absent: " << f << " not validated\n";
      continue;
    }
    EXPECT_EQ(*problems, "") << f;
  }
}

// "generate" lays UVs out even for a scratchee that has its own, without the warning "auto" gives, and
// keeps the file's sets on the split vertices.
TEST(GeneratedUv, GenerateReplacesTheFilesUvsWithoutAWarning) {
  scene::SampleSettings s;
  s.uv_set = "generate";
  const auto samples = scene::LazySamples::create(scene::load_scene("builtin:pendulum", {}), s);
  EXPECT_TRUE(samples->warnings().empty());
  const TriMesh& mesh = samples->scratchee_mesh(0);
  const int set = samples->scratchee_uv_set(0);
  ASSERT_EQ(mesh.uv_set_names.size(), 2u);
  EXPECT_EQ(mesh.uv_set_names[0], "map1");
  EXPECT_EQ(mesh.uv_set_names.at(size_t(set)), "generated");
  EXPECT_EQ(mesh.uv_sets[0].size(), mesh.positions.size());
  EXPECT_EQ(mesh.uv_sets[size_t(set)].size(), mesh.positions.size());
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
