// Independent consumers on what graphrun and the writer produce: the Khronos glTF-Validator (through
// Node) and Blender's own glTF importer. Each skips, saying why, only when its tool is absent;
// tools/test.sh installs them (tools/install-test-deps.sh).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../files/scene_files.h"
#include "export_support.h"
#include "scene/scene_load.h"

namespace {

using namespace export_test;
using json = nlohmann::json;

const std::string kGraphs = std::string(TEXGRAPH_SOURCE_DIR) + "/graphs/";

CommandRun graphrun(const fs::path& out, const std::string& args) {
  return run("'" + std::string(TEXGRAPH_GRAPHRUN) + "' " + args + " --no-cache -q --out '" + out.string() +
             "'");
}

json glb_json(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 20) return {};
  uint32_t len = 0;
  for (int k = 3; k >= 0; --k) len = (len << 8) | uint8_t(bytes[12 + size_t(k)]);
  return json::parse(bytes.substr(20, len));
}

// body (the scratchee): a node whose mesh has two primitives, the halves of a 2 x 1 plate in y = 0, with a
// child "lid" of its own; arm: a small square that slides across the body 0.05 above it over one second.
std::string multi_part_glb() {
  using texgraph::files::Vec2;
  using texgraph::files::Vec3;
  texgraph::files::GltfBuilder g;
  const int body = g.add_mesh("body_left", {{-1, 0, -0.5f}, {0, 0, -0.5f}, {0, 0, 0.5f}, {-1, 0, 0.5f}},
                              {{0, 0}, {0.5f, 0}, {0.5f, 1}, {0, 1}}, {0, 2, 1, 0, 3, 2});
  g.add_mesh("body_right", {{0, 0, -0.5f}, {1, 0, -0.5f}, {1, 0, 0.5f}, {0, 0, 0.5f}},
             {{0.5f, 0}, {1, 0}, {1, 1}, {0.5f, 1}}, {0, 2, 1, 0, 3, 2});
  g.doc["meshes"][size_t(body)]["primitives"].push_back(g.doc["meshes"][size_t(body + 1)]["primitives"][0]);
  g.doc["meshes"].erase(size_t(body + 1));
  const int lid = g.add_mesh("lid", {{0, 0, 0}, {0.2f, 0, 0}, {0.2f, 0, 0.2f}, {0, 0, 0.2f}},
                             {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {0, 2, 1, 0, 3, 2});
  const int arm = g.add_mesh("arm", {{-0.1f, 0, -0.1f}, {0.1f, 0, -0.1f}, {0.1f, 0, 0.1f}, {-0.1f, 0, 0.1f}},
                             {}, {0, 2, 1, 0, 3, 2});
  const int lid_node = g.add_node({{"name", "lid"}, {"mesh", lid}, {"translation", {0.5, 0.3, 0}}}, false);
  g.add_node({{"name", "body"}, {"mesh", body}, {"children", {lid_node}}}, true);
  const int arm_node = g.add_node({{"name", "arm"}, {"mesh", arm}}, true);
  g.animate_translation(arm_node, {0, 1}, {{-0.8f, 0.05f, 0}, {0.8f, 0.05f, 0}});
  return g.glb_bytes();
}

TEST(GltfValidator, DefaultGraphModelGlb) {
  REQUIRE_VALIDATOR();
  TempDir dir;
  const CommandRun r = graphrun(dir.path(), kGraphs + "scratch_default.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CommandRun v = validate(dir / "model.glb");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  std::cout << v.output;
  // The scratchee's material carries the maps; the animation has the pendulum's two rotation channels.
  const json doc = glb_json(dir / "model.glb");
  const json* plate = nullptr;
  for (const auto& m : doc["materials"])
    if (m["name"] == "plate_wear") plate = &m;
  ASSERT_NE(plate, nullptr);
  EXPECT_TRUE((*plate)["pbrMetallicRoughness"].contains("baseColorTexture"));
  EXPECT_TRUE((*plate)["pbrMetallicRoughness"].contains("metallicRoughnessTexture"));
  EXPECT_TRUE(plate->contains("normalTexture"));
  ASSERT_EQ(doc["animations"].size(), 1u);
  EXPECT_EQ(doc["animations"][0]["channels"].size(), 2u);
  EXPECT_EQ(doc["images"].size(), 4u);  // albedo, packed ORM, normal, and the heat map variant's overlay
  // The heat map is a switchable look: KHR_materials_variants 'albedo' (the maps) and 'heatmap'.
  ASSERT_TRUE(doc.contains("extensions"));
  const json& variants = doc["extensions"]["KHR_materials_variants"]["variants"];
  ASSERT_EQ(variants.size(), 2u);
  EXPECT_EQ(variants[0]["name"], "albedo");
  EXPECT_EQ(variants[1]["name"], "heatmap");
  bool mapped = false;
  for (const auto& mesh : doc["meshes"])
    for (const auto& p : mesh["primitives"])
      if (p.contains("extensions")) {
        const json& m = p["extensions"]["KHR_materials_variants"]["mappings"];
        ASSERT_EQ(m.size(), 2u);
        EXPECT_EQ(doc["materials"][m[1]["material"].get<size_t>()]["name"], "plate_heatmap");
        mapped = true;
      }
  EXPECT_TRUE(mapped);
}

TEST(GltfValidator, WearMeshGlb) {
  REQUIRE_VALIDATOR();
  TempDir dir;
  const CommandRun r = graphrun(dir.path(), kGraphs + "wear_mesh.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CommandRun v = validate(dir / "wear_mesh.glb");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  std::cout << v.output;
  const json attrs = glb_json(dir / "wear_mesh.glb")["meshes"][0]["primitives"][0]["attributes"];
  for (const char* a : {"POSITION", "COLOR_0", "_CONTACTS", "_DEPTH", "_WEAR"})
    EXPECT_TRUE(attrs.contains(a)) << a;
}

TEST(GltfValidator, MultiPartAssetThroughTheDefaultGraph) {
  REQUIRE_VALIDATOR();
  TempDir dir;
  write_bytes(dir / "multi.glb", multi_part_glb());
  const CommandRun r =
      graphrun(dir / "out", kGraphs + "scratch_default.json --set scene='" + (dir / "multi.glb").string() +
                                "' --set scratcher=arm --set scratchee=body --set threshold=0.2 "
                                "--set frames=[0,24] --set resolution=[256,256]");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CommandRun v = validate(dir / "out" / "model.glb");
  EXPECT_EQ(v.exit_code, 0) << v.output;
  std::cout << v.output;
  // Both halves of the body carry the maps' material; the lid and the arm the plain one.
  const json doc = glb_json(dir / "out" / "model.glb");
  for (const auto& n : doc["nodes"]) {
    if (!n.contains("mesh")) continue;
    const json& prims = doc["meshes"][n["mesh"].get<size_t>()]["primitives"];
    const std::string material = doc["materials"][prims[0]["material"].get<size_t>()]["name"];
    if (n["name"] == "body") {
      EXPECT_EQ(prims.size(), 2u);
      for (const auto& p : prims)
        EXPECT_EQ(doc["materials"][p["material"].get<size_t>()]["name"], "body_wear");
    } else {
      EXPECT_EQ(material, "default") << n["name"];
    }
  }
}

// One skinned mesh "robot" with a material per primitive, bound to two joints, keyed at 30 fps for 1 s:
//   primitive 0, material "left_mat":  a 2 m x 1 m plate in y = 0, z in [-1, 0], on joint "base";
//   primitive 1, material "right_mat": the same for z in [0, 1], on "base";
//   primitive 2, material "tip_mat":   a 10 cm triangle 2 cm above the left plate, on joint "arm",
//                                      which slides along +x at 1 m/s, and one 1 m below the plates on
//                                      "base" (so joint:arm takes only part of the primitive).
std::string skinned_parts_glb() {
  using texgraph::files::Vec2;
  using texgraph::files::Vec3;
  texgraph::files::GltfBuilder g;
  g.doc["materials"] = json::array();
  for (const char* m : {"left_mat", "right_mat", "tip_mat"}) g.doc["materials"].push_back({{"name", m}});
  using Prim = texgraph::files::GltfBuilder::SkinnedPrimitive;
  const std::vector<Vec2> quad_uv = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  const std::vector<Prim> prims = {
      {{{-1, 0, -1}, {1, 0, -1}, {1, 0, 0}, {-1, 0, 0}}, quad_uv, {0, 2, 1, 0, 3, 2}, {0, 0, 0, 0}},
      {{{-1, 0, 0}, {1, 0, 0}, {1, 0, 1}, {-1, 0, 1}}, quad_uv, {0, 2, 1, 0, 3, 2}, {0, 0, 0, 0}},
      {{{-0.05f, 0.02f, -0.55f},
        {0.05f, 0.02f, -0.55f},
        {0, 0.02f, -0.45f},
        {-0.05f, -1, 0.5f},
        {0.05f, -1, 0.5f},
        {0, -1, 0.6f}},
       {{0, 0}, {0.5f, 0}, {0.25f, 1}, {0.5f, 0}, {1, 0}, {0.75f, 1}},
       {0, 1, 2, 3, 4, 5},
       {1, 1, 1, 0, 0, 0}}};
  g.add_skinned_mesh("robot", prims);
  const std::vector<float> ibm = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                                  1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const int ibm_acc = g.add_floats(ibm, 16);
  g.add_node({{"name", "robot"}, {"mesh", 0}, {"skin", 0}}, true);
  const int base = g.add_node({{"name", "base"}}, true);
  const int arm = g.add_node({{"name", "arm"}}, true);
  g.doc["skins"] = json::array({{{"joints", {base, arm}}, {"inverseBindMatrices", ibm_acc}}});
  g.animate_translation(arm, {0, 1}, {{-0.5f, 0, 0}, {0.5f, 0, 0}});
  return g.glb_bytes();
}

// Triangles per material name over every mesh a node draws.
std::map<std::string, size_t> triangles_per_material(const json& doc) {
  std::map<std::string, size_t> out;
  for (const auto& n : doc["nodes"]) {
    if (!n.contains("mesh")) continue;
    for (const auto& p : doc["meshes"][n["mesh"].get<size_t>()]["primitives"])
      out[doc["materials"][p["material"].get<size_t>()]["name"].get<std::string>()] +=
          doc["accessors"][p["indices"].get<size_t>()]["count"].get<size_t>() / 3;
  }
  return out;
}

// A scratchee picked by material in a merged skinned mesh: its triangles take the maps' material, the
// other primitives stay as they were, and both files are valid glTF.
TEST(GltfValidator, MaterialSelectedPartOfASkinnedMesh) {
  REQUIRE_VALIDATOR();
  TempDir dir;
  write_bytes(dir / "robot.glb", skinned_parts_glb());
  const CommandRun r =
      graphrun(dir / "out", kGraphs + "scratch_default.json --set scene='" + (dir / "robot.glb").string() +
                                "' --set scratcher=material:tip_mat "
                                "--set scratchee=material:left_mat --set threshold=5cm "
                                "--set frames=[0,30] --set resolution=[64,64]");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"model.glb", "uv_layout.glb"}) {
    const CommandRun v = validate(dir / "out" / file);
    EXPECT_EQ(v.exit_code, 0) << file << "\n" << v.output;
  }
  const json doc = glb_json(dir / "out" / "model.glb");
  // 2 + 2 + 2 triangles in the source: the scratchee's 2 on the maps, the other 4 on the plain material.
  const auto per_material = triangles_per_material(doc);
  EXPECT_EQ(per_material, (std::map<std::string, size_t>{{"material:left_mat_wear", 2}, {"default", 4}}));
  // The skin is still on the mesh, the wear material has its textures, the animation is kept.
  bool skinned = false;
  for (const auto& n : doc["nodes"]) skinned = skinned || (n.contains("mesh") && n.contains("skin"));
  EXPECT_TRUE(skinned);
  bool textured = false;
  for (const auto& m : doc["materials"])
    if (m["name"] == "material:left_mat_wear")
      textured = m["pbrMetallicRoughness"].contains("baseColorTexture");
  EXPECT_TRUE(textured);
  EXPECT_EQ(doc["animations"].size(), 1u);
  // uv_layout.glb is the scratchee alone: its 2 triangles.
  const json layout = glb_json(dir / "out" / "uv_layout.glb");
  EXPECT_EQ(layout["accessors"][layout["meshes"][0]["primitives"][0]["indices"].get<size_t>()]["count"], 6u);
}

// A scratchee picked by joint takes part of a primitive: the primitive is split into the part's
// triangle (the maps' material) and the other one (as it was), both still skinned.
TEST(GltfValidator, JointSelectedPartSplitsAPrimitive) {
  REQUIRE_VALIDATOR();
  TempDir dir;
  write_bytes(dir / "robot.glb", skinned_parts_glb());
  const CommandRun r =
      graphrun(dir / "out", kGraphs + "scratch_default.json --set scene='" + (dir / "robot.glb").string() +
                                "' --set scratcher=material:left_mat "
                                "--set scratchee=joint:arm --set threshold=5cm "
                                "--set frames=[0,30] --set resolution=[64,64]");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"model.glb", "uv_layout.glb"}) {
    const CommandRun v = validate(dir / "out" / file);
    EXPECT_EQ(v.exit_code, 0) << file << "\n" << v.output;
  }
  const json doc = glb_json(dir / "out" / "model.glb");
  EXPECT_EQ(triangles_per_material(doc),
            (std::map<std::string, size_t>{{"joint:arm_wear", 1}, {"default", 5}}));
  size_t primitives = 0;
  for (const auto& m : doc["meshes"]) primitives += m["primitives"].size();
  EXPECT_EQ(primitives, 4u);  // left, right, and the tip primitive's two halves
}

TEST(GltfValidator, KhronosSamplesRewritten) {
  REQUIRE_VALIDATOR();
  const auto samples = sample_files();
  if (samples.empty()) GTEST_SKIP() << "Khronos glTF samples not found at " << gltf_samples();
  TempDir dir;
  for (const auto& [name, path] : samples) {
    write_bytes(dir / (name + ".glb"), scene_glb(*texgraph::scene::load_scene(path.string(), {})));
    const CommandRun v = validate(dir / (name + ".glb"));
    EXPECT_EQ(v.exit_code, 0) << v.output;
    std::cout << v.output;
  }
}

#define REQUIRE_BLENDER()                                                                         \
  do {                                                                                            \
    if (!export_test::have_program("blender"))                                                    \
      GTEST_SKIP() << "Blender is absent (tools/install-test-deps.sh installs Debian's blender)"; \
  } while (0)

CommandRun blender_check(const fs::path& glb, const std::string& args) {
  return run("blender -b --factory-startup --python-exit-code 1 -P '" + std::string(TEXGRAPH_SOURCE_DIR) +
             "/tests/export/blender_check_glb.py' -- '" + glb.string() + "' " + args);
}

TEST(BlenderImport, DefaultModelHasItsTexturesConnectedAndMoves) {
  REQUIRE_BLENDER();
  TempDir dir;
  const CommandRun r = graphrun(dir.path(), kGraphs + "scratch_default.json --set resolution=[256,256]");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const CommandRun b = blender_check(dir / "model.glb", "--textured plate --animated arm");
  EXPECT_EQ(b.exit_code, 0) << b.output;
  EXPECT_NE(b.output.find("ALL CHECKS PASSED"), std::string::npos) << b.output;
}

// A unit quad in y = 0 whose texgraph UVs (V up) put image row 0 at z = -1: the 2 x 2 base colour is red
// top-left, green top-right, blue bottom-left, white bottom-right (row 0 = top, as in every texgraph image).
// Blender's importer, which converts glTF's UVs and images its own way, must find those colours at the
// corners: Blender's world is glTF's with (x, y, z) -> (x, -z, y).
TEST(BlenderImport, TextureOrientationMatchesGltf) {
  REQUIRE_BLENDER();
  TempDir dir;
  texgraph::scene::Scene s;
  s.source = "quad";
  texgraph::scene::SceneNode node;
  node.name = "quad";
  node.meshes = {0};
  s.nodes.push_back(node);
  texgraph::scene::SceneMesh m;
  m.name = "quad";
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 0, -1}, {0, 0, -1}};
  m.normals = std::vector<glm::vec3>(4, glm::vec3(0, 1, 0));
  m.uv_sets = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};
  m.uv_set_names = {""};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  s.meshes.push_back(m);
  texgraph::ImageBuffer img(2, 2, 3, 0.f);
  const float colours[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};  // (0,0) (1,0) (0,1) (1,1)
  for (int k = 0; k < 4; ++k)
    for (int c = 0; c < 3; ++c) img.at(k % 2, k / 2, c) = colours[k][c];
  texgraph::gltf::Builder b("texgraph tests");
  texgraph::gltf::MaterialMaps maps;
  maps.base_color = &img;
  texgraph::gltf::TexturedPart part{.node = "quad",
                                    .uvs = {m.uv_sets[0], m.triangles},
                                    .material = texgraph::gltf::add_pbr_material(b, maps, "q"),
                                    .variant_materials = {},
                                    .pieces = {}};
  texgraph::gltf::add_scene(b, s, {part}, {});
  write_bytes(dir / "quad.glb", b.glb());
  const CommandRun r = blender_check(dir / "quad.glb",
                                     "--probe quad 0,1,0 1,0,0 --probe quad 1,1,0 0,1,0 "
                                     "--probe quad 0,0,0 0,0,1 --probe quad 1,0,0 1,1,1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::cout << r.output.substr(r.output.find("  probe"));
  EXPECT_NE(r.output.find("ALL CHECKS PASSED"), std::string::npos) << r.output;
}

}  // namespace
