// UV correctness through the whole chain (issue 4), for glTF and OBJ input: scene.load ->
// animation.sample -> proximity.filter -> histogram, through the public API, on files written here.
//
// The set-up, the same in both formats:
//   "plate": the unit quad y = 0, x and z in [0, 1], front face up (+Y). Its texture shows the point
//            (x, 0, z) at glTF UV (u, v_gltf) = (x, z) (glTF: V runs down the image), which is OBJ
//            UV (u, v) = (x, 1 - z) (OBJ: V runs up). Either way the texel is (floor(x W), floor(z H)).
//   "tool":  a thin triangle with its tip at its origin and the other two corners 1 unit higher,
//            translated (glTF: one LINEAR channel, keys t = 0 s and 1 s; OBJ: one file per frame) along
//            T(t) = (0.3, 0.05, 0.5) + t (0.8, 0, -0.8). At 24 fps, frame f is t = f / 24.
// Threshold 0.1: only the tip (0.05 above the plate) is in reach, the other corners are 1.05 above.
//
// Hand-derived, frame 12 (t = 0.5 s): tip at (0.7, 0.05, 0.1); closest point (0.7, 0, 0.1), distance
// 0.05; glTF UV (0.7, 0.1), so texgraph's V-up UV is (0.7, 0.9). With an 8 x 7 map (non-square, so a
// swapped W/H shows) the texel is (floor(0.7 * 8), floor(0.1 * 7)) = (floor 5.6, floor 0.7) = (5, 0).
// (Rounding instead of flooring would give (6, 1); no V flip would give row floor(0.9 * 7) = 6.)
//
// Frames 7..12, s = f / 24 -> tip (x, z) = (0.3 + 0.8 s, 0.5 - 0.8 s), texel (floor 8x, floor 7z):
//   f  7: (0.5333, 0.2667) -> (4.27, 1.87) -> (4, 1)     f 10: (0.6333, 0.1667) -> (5.07, 1.17) -> (5, 1)
//   f  8: (0.5667, 0.2333) -> (4.53, 1.63) -> (4, 1)     f 11: (0.6667, 0.1333) -> (5.33, 0.93) -> (5, 0)
//   f  9: (0.6000, 0.2000) -> (4.80, 1.40) -> (4, 1)     f 12: (0.7000, 0.1000) -> (5.60, 0.70) -> (5, 0)
// so counts (4, 1) = 3, (5, 1) = 1, (5, 0) = 2, every other texel 0. (No frame is within 0.06 texel of a
// texel edge, so float rounding cannot move a contact.)
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "scene_files.h"
#include "texgraph/json.h"
#include "texgraph/texgraph.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace files {
namespace {

constexpr int kW = 8, kH = 7;
constexpr float kThreshold = 0.1f;

Vec3 tool_at(double frame) {
  const double s = frame / 24.0;
  return {float(0.3 + 0.8 * s), 0.05f, float(0.5 - 0.8 * s)};
}

// Plate corners, wound so the front face is +Y: (p1 - p0) x (p2 - p0) = (0,0,1) x (1,0,1) = (0,1,0).
const std::vector<Vec3> kPlate = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}};
const std::vector<uint16_t> kPlateTris = {0, 1, 2, 0, 2, 3};
// Tool corners relative to its origin: the tip, then two corners 1 unit up.
const std::vector<Vec3> kTool = {{0, 0, 0}, {0.1f, 1, 0}, {0, 1, 0.1f}};

fs::path write_gltf(const TempDir& dir) {
  GltfBuilder b;
  std::vector<Vec2> uv;
  for (auto& p : kPlate) uv.push_back({p[0], p[2]});  // glTF V-down: v_gltf = z
  const int plate = b.add_mesh("plate_mesh", kPlate, uv, kPlateTris);
  const int tool = b.add_mesh("tool_mesh", kTool, {}, {0, 1, 2});
  b.add_node({{"name", "plate"}, {"mesh", plate}}, true);
  const int tn = b.add_node({{"name", "tool"}, {"mesh", tool}}, true);
  b.animate_translation(tn, {0.f, 1.f}, {tool_at(0), tool_at(24)});
  const fs::path file = dir / "plate.gltf";
  write_file(file, b.gltf_text());
  return file;
}

// scr.0007.obj .. scr.0012.obj. The tool's faces come before any 'o', so it takes the sequence's stem
// "scr" as its name (nodes/scene/README.md, obj_sequence.h); the plate is "o plate" and never moves, so
// the importer makes it a rigid object.
fs::path write_obj_sequence(const TempDir& dir) {
  for (int f = 7; f <= 12; ++f) {
    std::string s = "# frame " + std::to_string(f) + "\n";
    const Vec3 t = tool_at(f);
    for (auto& p : kTool) s += obj_v({p[0] + t[0], p[1] + t[1], p[2] + t[2]});
    s += "f 1 2 3\no plate\n";
    for (auto& p : kPlate) s += obj_v(p);
    for (auto& p : kPlate) s += obj_vt({p[0], 1 - p[2]});  // OBJ V-up: v = 1 - z
    s += "f 4/1 5/2 6/3\nf 4/1 6/3 7/4\n";
    char name[32];
    std::snprintf(name, sizeof name, "scr.%04d.obj", f);
    write_file(dir / name, s);
  }
  return dir / "scr.####.obj";
}

// The same plate, but as exporters write a lightmapped asset: TEXCOORD_0 is another layout (here u and v
// swapped: (z, x)) and the material shows its base colour texture through TEXCOORD_1 = (x, z).
fs::path write_gltf_texture_on_second_uv_set(const TempDir& dir) {
  GltfBuilder b;
  std::vector<Vec2> uv0, uv1;
  for (auto& p : kPlate) uv0.push_back({p[2], p[0]}), uv1.push_back({p[0], p[2]});
  const int mat = b.add_textured_material("plate_paint", "plate_albedo.png", 1);
  const int plate = b.add_mesh("plate_mesh", kPlate, {uv0, uv1}, kPlateTris, mat);
  const int tool = b.add_mesh("tool_mesh", kTool, {}, {0, 1, 2});
  b.add_node({{"name", "plate"}, {"mesh", plate}}, true);
  const int tn = b.add_node({{"name", "tool"}, {"mesh", tool}}, true);
  b.animate_translation(tn, {0.f, 1.f}, {tool_at(0), tool_at(24)});
  const fs::path file = dir / "lightmapped.gltf";
  write_file(file, b.gltf_text());
  return file;
}

struct Run {
  std::shared_ptr<const Contacts> contacts;
  std::shared_ptr<const Image> hist;
};

// The chain through the public API. `source` is written into the graph text, relative: params in a graph
// resolve against its folder (docs/graph-format.md), here `dir`. (A path given to Graph::set resolves against
// the working folder instead, like graphrun's --set.)
Run run_chain(const fs::path& dir, const std::string& source, const std::string& scratcher, int first,
              int last, const std::string& uv_set = "") {
  const json graph = {{"texgraph", 1},
                      {"nodes",
                       {{"scene", {{"type", "scene.load"}, {"params", {{"source", source}}}}},
                        {"sample", {{"type", "animation.sample"}, {"inputs", {{"scene", "scene"}}}}},
                        {"contacts",
                         {{"type", "proximity.filter"},
                          {"inputs", {{"samples", "sample"}}},
                          {"params", {{"threshold", kThreshold}}}}},
                        {"hist",
                         {{"type", "histogram"},
                          {"inputs", {{"contacts", "contacts.contacts"}}},
                          {"params", {{"resolution", {kW, kH}}}}}}}}};
  Graph g = Graph::load_string(graph.dump(), dir, "uv_chain.json");
  g.set("sample.scratcher", scratcher);
  g.set("sample.scratchee", "plate");
  g.set("sample.frames", json::array({first, last}));
  if (!uv_set.empty()) g.set("sample.uv_set", uv_set);
  g.set_outputs({"contacts", "hist"});
  CacheOptions memory;
  memory.use_disk = false;
  Evaluator ev(memory);
  EvalResult r = ev.evaluate(g.resolve(dir / "out"));
  return {std::dynamic_pointer_cast<const Contacts>(r.value("contacts", "contacts")),
          std::dynamic_pointer_cast<const Image>(r.value("hist", "image"))};
}

// Texel (x, y), row 0 at the top, of a glTF UV: docs/conventions.md with glTF's V-down convention.
std::pair<int, int> texel_of_gltf_uv(double u, double v_gltf) {
  return {int(std::floor(u * kW)), int(std::floor(v_gltf * kH))};
}

void expect_single_frame(const Run& r) {
  ASSERT_TRUE(r.contacts && r.hist);
  ASSERT_EQ(r.contacts->size(), 1u) << "only the tool's tip is within the threshold";
  // Frame 12: closest point (0.7, 0, 0.1), distance 0.05, V-up UV (0.7, 1 - 0.1).
  EXPECT_NEAR(r.contacts->uv[0].x, 0.7, 1e-5);
  EXPECT_NEAR(r.contacts->uv[0].y, 0.9, 1e-5);
  EXPECT_NEAR(r.contacts->position[0].x, 0.7, 1e-5);
  EXPECT_NEAR(r.contacts->position[0].y, 0.0, 1e-6);
  EXPECT_NEAR(r.contacts->position[0].z, 0.1, 1e-5);
  EXPECT_NEAR(r.contacts->distance[0], 0.05, 1e-5);
  EXPECT_NEAR(r.contacts->time[0], 0.5, 1e-6);

  ASSERT_EQ(r.hist->tiles.size(), 1u);
  EXPECT_EQ(r.hist->tiles[0].udim, 1001);
  const ImageBuffer& h = r.hist->first();
  ASSERT_EQ(h.width, kW);
  ASSERT_EQ(h.height, kH);
  ASSERT_EQ(h.channels, 1);
  const auto [tx, ty] = texel_of_gltf_uv(0.7, 0.1);
  ASSERT_EQ(tx, 5);  // the hand derivation above, restated
  ASSERT_EQ(ty, 0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      EXPECT_EQ(h.at(x, y), (x == 5 && y == 0) ? 1.f : 0.f) << "texel " << x << "," << y;
}

void expect_frames_7_to_12(const Run& r) {
  ASSERT_TRUE(r.contacts && r.hist);
  ASSERT_EQ(r.contacts->size(), 6u) << "one contact per frame 7..12";
  for (size_t i = 0; i < r.contacts->size(); ++i) {
    // Contacts are ordered by time (contact_extract.h).
    const double f = 7 + double(i);
    const Vec3 tip = tool_at(f);
    EXPECT_NEAR(r.contacts->time[i], f / 24, 1e-6) << "frame " << f;
    EXPECT_NEAR(r.contacts->uv[i].x, tip[0], 1e-5) << "frame " << f;
    EXPECT_NEAR(r.contacts->uv[i].y, 1.0 - tip[2], 1e-5) << "frame " << f;
    EXPECT_NEAR(r.contacts->distance[i], 0.05, 1e-5) << "frame " << f;
  }
  // The table in the header comment.
  const std::map<std::pair<int, int>, float> expected = {{{4, 1}, 3.f}, {{5, 1}, 1.f}, {{5, 0}, 2.f}};
  const ImageBuffer& h = r.hist->first();
  ASSERT_EQ(h.width, kW);
  ASSERT_EQ(h.height, kH);
  // Brute-force reference from the motion formula, checked against the hand table.
  std::map<std::pair<int, int>, float> brute;
  for (int f = 7; f <= 12; ++f) brute[texel_of_gltf_uv(tool_at(f)[0], tool_at(f)[2])] += 1.f;
  ASSERT_EQ(brute, expected);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      auto it = expected.find({x, y});
      EXPECT_EQ(h.at(x, y), it == expected.end() ? 0.f : it->second) << "texel " << x << "," << y;
    }
}

TEST(UvChain, GltfContactAndTexelAtTheKnownFrame) {
  TempDir dir("uv-gltf-1");
  write_gltf(dir);
  expect_single_frame(run_chain(dir.path(), "plate.gltf", "tool", 12, 12));
}

TEST(UvChain, GltfContactsAlongTheLinearChannel) {
  TempDir dir("uv-gltf-6");
  write_gltf(dir);
  expect_frames_7_to_12(run_chain(dir.path(), "plate.gltf", "tool", 7, 12));
}

TEST(UvChain, ObjSequenceContactAndTexelAtTheKnownFrame) {
  TempDir dir("uv-obj-1");
  write_obj_sequence(dir);
  expect_single_frame(run_chain(dir.path(), "scr.####.obj", "scr", 12, 12));
}

TEST(UvChain, ObjSequenceContactsAlongTheFrames) {
  TempDir dir("uv-obj-6");
  write_obj_sequence(dir);
  expect_frames_7_to_12(run_chain(dir.path(), "scr.####.obj", "scr", 7, 12));
}

}  // namespace
}  // namespace files
TEXGRAPH_END_NAMESPACE  // namespace texgraph

    TEXGRAPH_BEGIN_NAMESPACE namespace files {
  namespace {

  // docs/conventions.md: "texel (x, y) of an output is the texel of the scratchee's base texture that the
  // scene's material shows at that point". Here the material reads its texture through TEXCOORD_1, so at
  // frame 12 that is the texel (5, 0) derived above, not TEXCOORD_0's (floor(0.1 * 8), floor(0.7 * 7)) = (0,
  // 4). Nothing in the graph names a UV set: animation.sample's uv_set "auto" follows the material.
  TEST(UvChain, GltfMaterialOnSecondUvSetLinesUpWithItsTexture) {
    TempDir dir("uv-gltf-texcoord1");
    write_gltf_texture_on_second_uv_set(dir);
    expect_single_frame(run_chain(dir.path(), "lightmapped.gltf", "tool", 12, 12));
  }

  // The UV data arrives intact: naming the set by hand gives the right texel (the workaround today).
  TEST(UvChain, GltfSecondUvSetPickedByHand) {
    TempDir dir("uv-gltf-texcoord1-hand");
    write_gltf_texture_on_second_uv_set(dir);
    expect_single_frame(run_chain(dir.path(), "lightmapped.gltf", "tool", 12, 12, "1"));
  }

  }  // namespace
}  // namespace files
TEXGRAPH_END_NAMESPACE  // namespace texgraph
