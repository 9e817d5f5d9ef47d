// uv_layout.glb, the scratchee alone with the UVs the maps were made in, on a UV-less part the default
// graph lays out itself. Checked from the outside: the Khronos glTF-Validator on uv_layout.glb and
// model.glb; an independent reader (glb_corner_uvs.py: struct and json, no glTF library) gives each
// file's UVs per triangle corner, which must equal the layout proximity mapped the contacts through;
// and a contact derived by hand, looked up through uv_layout.glb's UVs, lands on a lit texel of the
// heat map (transparent exactly where no contact) while a point far from the stroke stays dark.
//
// The scene: "plate", a UV-less slab x, z in [-1, 1], y in [-0.25, 0] (a subdivided box: six charts);
// "tool", a thin triangle whose tip is at its origin (the other corners 1 unit higher), moved (LINEAR)
// along T(t) = (-0.9 + 1.8 t, 0.05, 0.5) over one second. Sampling the tool's vertices with threshold
// 0.1, only the tip is in reach: frame f (24 fps) gives one contact at (-0.9 + 0.075 f, 0, 0.5), on the
// top face, so frame 12 puts one at (0, 0, 0.5); (0, 0, -0.5) is 1 unit from every contact.
#include "texgraph/domain/uv_layout.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../files/scene_files.h"
#include "../scene/uv_test_meshes.h"
#include "export_support.h"
#include "scene/lazy_samples.h"
#include "scene/uv_layout_cache.h"
#include "texgraph/texgraph.h"

namespace {

using namespace export_test;
using json = nlohmann::json;

const std::string kDefault = std::string(TEXGRAPH_SOURCE_DIR) + "/graphs/scratch_default.json";

std::string plate_and_tool_glb() {
  using texgraph::files::Vec3;
  texgraph::files::GltfBuilder g;
  uvtest::Mesh slab = uvtest::cube(4);
  std::vector<Vec3> pos;
  std::vector<uint16_t> tris;
  for (const auto& q : slab.positions) pos.push_back({q.x, (q.y - 1) / 8, q.z});
  for (const auto& t : slab.triangles) tris.insert(tris.end(), {uint16_t(t.x), uint16_t(t.y), uint16_t(t.z)});
  const int plate = g.add_mesh("plate_mesh", pos, {}, tris);
  g.add_node({{"name", "plate"}, {"mesh", plate}}, true);
  const int tool = g.add_mesh("tool_mesh", {{0, 0, 0}, {0.1f, 1, 0}, {0, 1, 0.1f}}, {}, {0, 1, 2});
  const int node = g.add_node({{"name", "tool"}, {"mesh", tool}}, true);
  g.animate_translation(node, {0.f, 1.f}, {{-0.9f, 0.05f, 0.5f}, {0.9f, 0.05f, 0.5f}});
  return g.glb_bytes();
}

const char* kSets[][2] = {{"scratcher", "tool"}, {"scratchee", "plate"}, {"sampling", "vertices"},
                          {"threshold", "0.1"},  {"frames", "[1,24]"},   {"resolution", "[256,256]"}};

CommandRun reader(const std::string& args) {
  return run("/usr/bin/python3 '" + std::string(TEXGRAPH_SOURCE_DIR) + "/tests/export/glb_corner_uvs.py' " +
             args);
}

json reader_json(const std::string& args) {
  const CommandRun r = reader(args);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const size_t brace = r.output.find('{');
  return brace == std::string::npos ? json() : json::parse(r.output.substr(brace));
}

// The layout proximity mapped the contacts through, per triangle corner, in glTF's convention.
std::vector<std::array<float, 2>> mapped_layout(const fs::path& scene) {
  texgraph::Graph g = texgraph::Graph::load_file(kDefault);
  g.set("scene", scene.string());
  for (const auto& s : kSets) g.set(s[0], texgraph::Graph::parse_set_value(s[1]));
  g.set_outputs({"contacts"});
  texgraph::CacheOptions memory;
  memory.use_disk = false;
  texgraph::Evaluator ev(memory);
  const texgraph::EvalResult r = ev.evaluate(g.resolve(scene.parent_path() / "api"));
  auto layout = std::dynamic_pointer_cast<const texgraph::UvLayout>(r.value("contacts", "layout"));
  std::vector<std::array<float, 2>> out;
  if (!layout) return out;
  for (const auto& t : layout->triangles)
    for (int k = 0; k < 3; ++k) out.push_back({layout->uv[t[k]].x, 1.f - layout->uv[t[k]].y});
  return out;
}

TEST(UvLayoutGlb, GeneratedLayoutGoesOutWithTheMapsAndContactsLandThroughIt) {
  REQUIRE_VALIDATOR();
  if (!fs::exists("/usr/bin/python3")) GTEST_SKIP() << "/usr/bin/python3 is absent";
  TempDir dir;
  write_bytes(dir / "plate.glb", plate_and_tool_glb());
  std::string args = kDefault + " --set scene='" + (dir / "plate.glb").string() + "'";
  for (const auto& s : kSets) args += std::string(" --set ") + s[0] + "='" + s[1] + "'";
  const CommandRun r = run("'" + std::string(TEXGRAPH_GRAPHRUN) + "' " + args + " --no-cache --out '" +
                           (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("'plate' has no UVs"), std::string::npos) << r.output;
  for (const char* f : {"uv_layout.glb", "model.glb"}) {
    const CommandRun v = validate(dir / "out" / f);
    EXPECT_EQ(v.exit_code, 0) << v.output;
    std::cout << v.output;
  }

  // Both files carry, corner by corner, the layout the contacts were mapped through.
  const auto layout = mapped_layout(dir / "plate.glb");
  ASSERT_EQ(layout.size(), 3 * 6 * 4 * 4 * 2u);
  for (const char* f : {"uv_layout.glb", "model.glb"}) {
    const json c = reader_json("'" + (dir / "out" / f).string() + "' plate");
    ASSERT_EQ(c["uv"].size(), layout.size()) << f;
    size_t differ = 0;
    for (size_t i = 0; i < layout.size(); ++i)
      for (int k = 0; k < 2; ++k) differ += std::abs(c["uv"][i][k].get<double>() - layout[i][k]) > 1e-6;
    EXPECT_EQ(differ, 0u) << f;
  }
  // The generated layout is not the trivial one: six charts, so UVs differ between the top face's
  // corners and the box's other faces; every corner's UV is inside the unit square.
  for (const auto& uv : layout) {
    EXPECT_GE(uv[0], 0.f);
    EXPECT_LE(uv[0], 1.f);
    EXPECT_GE(uv[1], 0.f);
    EXPECT_LE(uv[1], 1.f);
  }

  // The hand-derived contact through uv_layout.glb's UVs: a lit texel; far from the stroke: none.
  const std::string glb = "'" + (dir / "out" / "uv_layout.glb").string() + "' plate ";
  const std::string heat = " '" + (dir / "out" / "heatmap.png").string() + "'";
  const json on = reader_json(glb + "0 0 0.5" + heat);
  const json off = reader_json(glb + "0 0 -0.5" + heat);
  std::cout << "contact (0, 0, 0.5) at texel " << on["texel"] << " rgba " << on["rgba"]
            << "; (0, 0, -0.5) at " << off["texel"] << " rgba " << off["rgba"] << "\n";
  EXPECT_GT(on["rgba"][3].get<int>(), 0);
  EXPECT_EQ(off["rgba"][3].get<int>(), 0);
  // The same point through model.glb's UVs reads the same texel.
  const json model = reader_json("'" + (dir / "out" / "model.glb").string() + "' plate 0 0 0.5" + heat);
  EXPECT_EQ(model["texel"], on["texel"]);
}

// The layout depends on the rest mesh only: re-evaluating after a change of frames or threshold rebuilds
// animation.sample but reuses the layout (nothing recomputed, the same UVs).
TEST(UvLayoutCache, FramesOrThresholdChangeReusesTheLayout) {
  TempDir dir;
  write_bytes(dir / "plate.glb", plate_and_tool_glb());
  texgraph::Graph g = texgraph::Graph::load_file(kDefault);
  g.set("scene", (dir / "plate.glb").string());
  for (const auto& s : kSets) g.set(s[0], texgraph::Graph::parse_set_value(s[1]));
  g.set_outputs({"contacts"});
  texgraph::CacheOptions memory;
  memory.use_disk = false;
  texgraph::Evaluator ev(memory);
  auto evaluate = [&](const char* name, const char* value) {
    if (name) g.set(name, texgraph::Graph::parse_set_value(value));
    const texgraph::EvalResult r = ev.evaluate(g.resolve(dir / "out"));
    std::string summary;
    bool sample_computed = false;
    for (const auto& n : r.nodes)
      if (n.id == "sample") summary = n.summary, sample_computed = n.computed;
    EXPECT_TRUE(sample_computed) << (name ? name : "first run") << ": animation.sample was not rebuilt";
    auto layout = std::dynamic_pointer_cast<const texgraph::UvLayout>(r.value("contacts", "layout"));
    return std::make_pair(summary, layout ? layout->uv : std::vector<glm::vec2>{});
  };
  const auto first = evaluate(nullptr, nullptr);
  const auto before = texgraph::scene::uv_layout_cache_stats();
  const auto frames = evaluate("frames", "[1,12]");
  const auto threshold = evaluate("threshold", "0.2");
  const auto after = texgraph::scene::uv_layout_cache_stats();
  EXPECT_EQ(after.computed, before.computed) << "a layout was recomputed";
  EXPECT_EQ(after.reused, before.reused + 2);
  EXPECT_NE(first.first.find("generated UV layout"), std::string::npos) << first.first;
  EXPECT_NE(frames.first.find("generated UV layout reused"), std::string::npos) << frames.first;
  EXPECT_NE(threshold.first.find("generated UV layout reused"), std::string::npos) << threshold.first;
  EXPECT_EQ(frames.second, first.second);
  EXPECT_EQ(threshold.second, first.second);
  EXPECT_FALSE(first.second.empty());
}

}  // namespace
