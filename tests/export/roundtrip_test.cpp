// What the writer puts in a .glb comes back through Assimp (scene.load's reader, written by others from
// the glTF specification): hierarchy, transforms over the whole animation, skinned and morphed vertex
// positions, and the scratchee's UVs.
#include <gtest/gtest.h>

#include <algorithm>
#include <glm/gtc/matrix_access.hpp>

#include "export_support.h"
#include "scene/animation_eval.h"
#include "scene/scene_load.h"
#include "scene/skinning.h"

namespace {

using namespace export_test;
using texgraph::scene::Scene;

// Per mesh instance: vertex count, and the sum and bounds of its world positions at time t.
struct Signature {
  size_t count = 0;
  glm::dvec3 sum{0}, lo{1e300}, hi{-1e300};
};
std::vector<Signature> signatures(const Scene& s, double t) {
  texgraph::scene::PoseRate pose;
  texgraph::scene::evaluate_pose(s, t, s.fps, pose);
  std::vector<Signature> out;
  for (uint32_t n = 0; n < s.nodes.size(); ++n)
    for (uint32_t m : s.nodes[n].meshes) {
      texgraph::scene::MeshInstance inst(s, n, m);
      std::vector<glm::dvec3> pos(inst.vertex_count());
      inst.evaluate(pose, nullptr, 0, pos.data(), nullptr);
      Signature sig;
      sig.count = pos.size();
      for (const auto& p : pos) {
        sig.sum += p;
        sig.lo = glm::min(sig.lo, p);
        sig.hi = glm::max(sig.hi, p);
      }
      out.push_back(sig);
    }
  std::sort(out.begin(), out.end(), [](const Signature& a, const Signature& b) {
    return a.count != b.count ? a.count < b.count : a.sum.x < b.sum.x;
  });
  return out;
}

void expect_same_motion(const Scene& a, const Scene& b, const std::string& what) {
  for (double f : {0.0, 0.13, 0.37, 0.5, 0.81, 1.0}) {
    const double t = a.time_begin + f * (a.time_end - a.time_begin);
    const auto sa = signatures(a, t), sb = signatures(b, t);
    ASSERT_EQ(sa.size(), sb.size()) << what;
    for (size_t i = 0; i < sa.size(); ++i) {
      ASSERT_EQ(sa[i].count, sb[i].count) << what;
      const double scale = std::max(1.0, glm::length(sa[i].hi - sa[i].lo));
      EXPECT_LT(glm::length(sa[i].sum - sb[i].sum) / double(sa[i].count), 1e-4 * scale) << what << " t=" << t;
      EXPECT_LT(glm::length(sa[i].lo - sb[i].lo), 1e-4 * scale) << what << " t=" << t;
      EXPECT_LT(glm::length(sa[i].hi - sb[i].hi), 1e-4 * scale) << what << " t=" << t;
    }
  }
}

TEST(GlbRoundTrip, PendulumKeepsHierarchyMotionAndTheMapsUvs) {
  TempDir dir;
  auto scene = texgraph::scene::load_scene("builtin:pendulum", {});
  const int plate = scene->find_node("plate");
  ASSERT_GE(plate, 0);
  const auto& mesh = scene->meshes[scene->nodes[size_t(plate)].meshes.at(0)];
  // The maps' UVs: the plate's own set, rotated by a quarter turn so they differ from what the scene holds.
  texgraph::gltf::TexturedPart part;
  part.node = "plate";
  for (const auto& uv : mesh.uv_sets[0]) part.uvs.uv.emplace_back(1.f - uv.y, uv.x);
  part.uvs.triangles = mesh.triangles;
  texgraph::gltf::Builder b("texgraph tests");
  texgraph::ImageBuffer grey(4, 4, 3, 0.5f);
  texgraph::gltf::MaterialMaps maps;
  maps.base_color = &grey;
  maps.normal = &grey;
  part.material = texgraph::gltf::add_pbr_material(b, maps, "plate_wear");
  part.tangents = true;
  texgraph::gltf::add_scene(b, *scene, {part}, {});
  write_bytes(dir / "model.glb", b.glb());

  auto back = texgraph::scene::load_scene((dir / "model.glb").string(), {});
  for (const char* name : {"pivot", "arm", "plate"}) ASSERT_GE(back->find_node(name), 0) << name;
  EXPECT_EQ(back->nodes[size_t(back->find_node("arm"))].parent, back->find_node("pivot"));
  for (double t : {0.0, 1.0, 4.2, 10.0})
    for (const char* name : {"pivot", "arm"}) {
      const glm::dmat4 m0 = texgraph::scene::world_transform(*scene, uint32_t(scene->find_node(name)), t);
      const glm::dmat4 m1 = texgraph::scene::world_transform(*back, uint32_t(back->find_node(name)), t);
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_NEAR(m0[c][r], m1[c][r], 1e-4) << name << " t=" << t;
    }
  expect_same_motion(*scene, *back, "pendulum");
  // Every vertex read back carries the maps' UV of the original vertex at its position.
  const auto& plate_back = back->meshes[back->nodes[size_t(back->find_node("plate"))].meshes.at(0)];
  ASSERT_FALSE(plate_back.uv_sets.empty());
  size_t checked = 0;
  for (size_t v = 0; v < plate_back.positions.size(); ++v)
    for (size_t o = 0; o < mesh.positions.size(); ++o)
      if (glm::length(mesh.positions[o] - plate_back.positions[v]) < 1e-5f) {
        EXPECT_NEAR(plate_back.uv_sets[0][v].x, part.uvs.uv[o].x, 1e-6);
        EXPECT_NEAR(plate_back.uv_sets[0][v].y, part.uvs.uv[o].y, 1e-6);
        ++checked;
      }
  EXPECT_EQ(checked, plate_back.positions.size());
}

TEST(GlbRoundTrip, KhronosSamplesKeepSkinsMorphsAndInterpolations) {
  const auto samples = sample_files();
  if (samples.empty()) GTEST_SKIP() << "Khronos glTF samples not found at " << gltf_samples();
  TempDir dir;
  for (const auto& [name, path] : samples) {
    auto scene = texgraph::scene::load_scene(path.string(), {});
    write_bytes(dir / (name + ".glb"), scene_glb(*scene));
    auto back = texgraph::scene::load_scene((dir / (name + ".glb")).string(), {});
    EXPECT_EQ(back->meshes.size(), scene->meshes.size()) << name;
    EXPECT_NEAR(back->time_end, scene->time_end, 1e-5) << name;
    expect_same_motion(*scene, *back, name);
  }
}

// An OBJ sequence (one file per frame) has no keyframes: its frames go out as morph targets with a weights
// animation, and the motion read back matches the sequence's own frame blend.
TEST(GlbRoundTrip, ObjSequencePlaysAsMorphTargets) {
  TempDir dir;
  for (int f = 1; f <= 3; ++f) {
    std::ofstream obj(dir / ("blade.000" + std::to_string(f) + ".obj"));
    const double x = 0.5 * (f - 1) * (f - 1), y = 0.25 * f;  // not linear in the frame: keys matter
    obj << "o blade\nv " << x << " 0 0\nv " << x + 1 << " " << y << " 0\nv " << x << " 1 " << y
        << "\nf 1 2 3\n";
  }
  auto scene = texgraph::scene::load_scene((dir / "blade.####.obj").string(), {});
  ASSERT_EQ(scene->sequence_frames.size(), 3u);
  write_bytes(dir / "blade.glb", scene_glb(*scene));
  auto back = texgraph::scene::load_scene((dir / "blade.glb").string(), {});
  ASSERT_EQ(back->meshes.size(), 1u);
  EXPECT_EQ(back->meshes[0].morph_deltas.size(), 3u);
  expect_same_motion(*scene, *back, "OBJ sequence");
}

// The maps' UVs must cover the part's triangles; anything else is refused, not written half right.
TEST(GlbRoundTrip, RefusesUvsThatDoNotCoverThePart) {
  auto scene = texgraph::scene::load_scene("builtin:pendulum", {});
  texgraph::gltf::Builder b("texgraph tests");
  texgraph::gltf::TexturedPart part;
  part.node = "plate";
  part.uvs.uv = {{0, 0}};
  part.uvs.triangles = {{0, 0, 0}};
  EXPECT_THROW(texgraph::gltf::add_scene(b, *scene, {part}, {}), std::invalid_argument);
  part.node = "no_such_part";
  EXPECT_THROW(texgraph::gltf::add_scene(b, *scene, {part}, {}), std::invalid_argument);
}

}  // namespace
