// Conformance on the Khronos glTF samples: our sampled transforms and vertex positions against
// values computed here from the glTF 2.0 specification's arithmetic and the files' own keyframes
// (read by gltf_mini.h, an independent reader), plus a few numbers derived by hand.
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <set>

#include "gltf_mini.h"
#include "scene/animation_eval.h"
#include "scene/lazy_samples.h"
#include "scene/scene_load.h"
#include "scene/skinning.h"
#include "test_util.h"

using namespace texgraph::scene;
using gltf_mini::Mat;

namespace {

std::string sample_path(const std::string& rel) { return (scene_test::gltf_dir() / rel).string(); }

void expect_mat_near(const glm::dmat4& ours, const Mat& want, double tol, const std::string& what) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(ours[c][r], want[size_t(c * 4 + r)], tol) << what << " [" << c << "][" << r << "]";
}

int node_index(const Scene& s, const std::string& name) {
  const int i = s.find_node(name);
  EXPECT_GE(i, 0) << "no node " << name;
  return i;
}

// World positions of every vertex of node `ours`' first mesh at time t.
std::vector<glm::dvec3> our_vertices(const Scene& s, int node, double t) {
  MeshInstance inst(s, uint32_t(node), s.nodes[size_t(node)].meshes.at(0));
  PoseRate pose;
  evaluate_pose(s, t, s.fps, pose);
  std::vector<glm::dvec3> pos(inst.vertex_count());
  inst.evaluate(pose, nullptr, 0, pos.data(), nullptr);
  return pos;
}

std::vector<double> times_around_keys(const std::vector<double>& keys) {
  std::vector<double> t = {keys.front() - 0.2};
  for (size_t k = 0; k < keys.size(); ++k) {
    t.push_back(keys[k]);
    if (k + 1 < keys.size())
      for (double f : {0.25, 0.5, 0.8}) t.push_back(keys[k] + f * (keys[k + 1] - keys[k]));
  }
  t.push_back(keys.back() + 0.5);
  return t;
}

// Spec skinning: sum_k weight_k * world(joint_k) * inverseBind_k * position, for every vertex of the
// mesh on glTF node `ni` (first primitive).
std::vector<std::array<double, 3>> expected_skinned(const gltf_mini::File& f, int ni, double t) {
  const auto& node = f.j["nodes"][ni];
  const auto& attr = f.j["meshes"][node["mesh"].get<int>()]["primitives"][0]["attributes"];
  const auto& skin = f.j["skins"][node["skin"].get<int>()];
  const auto pos = f.accessor(attr["POSITION"]), joints = f.accessor(attr["JOINTS_0"]),
             weights = f.accessor(attr["WEIGHTS_0"]), ibm = f.accessor(skin["inverseBindMatrices"]);
  std::vector<std::array<double, 3>> out(pos.size() / 3, {0, 0, 0});
  for (size_t v = 0; v < out.size(); ++v)
    for (int k = 0; k < 4; ++k) {
      const double w = weights[4 * v + size_t(k)];
      if (w == 0) continue;
      const int j = int(joints[4 * v + size_t(k)]);
      Mat inv;
      std::copy(ibm.begin() + 16 * j, ibm.begin() + 16 * j + 16, inv.begin());
      const Mat m = gltf_mini::mul(gltf_mini::world(f, skin["joints"][size_t(j)], t), inv);
      const auto p = gltf_mini::apply(m, {pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]});
      for (int c = 0; c < 3; ++c) out[v][size_t(c)] += w * p[size_t(c)];
    }
  return out;
}

}  // namespace

TEST(GltfConformance, InterpolationTestEveryModeBetweenAndAtKeys) {
  REQUIRE_GLTF_SAMPLES();
  const std::string file = sample_path("InterpolationTest/InterpolationTest.gltf");
  gltf_mini::File f(file);
  auto scene = load_scene(file, {});
  int checked = 0;
  for (const auto& anim : f.j["animations"]) {
    const int ni = anim["channels"][0]["target"]["node"];
    const std::string name = f.j["nodes"][ni]["name"];
    const int ours = node_index(*scene, name);
    const auto keys = f.accessor(anim["samplers"][0]["input"]);
    const auto positions = f.accessor(
        f.j["meshes"][f.j["nodes"][ni]["mesh"].get<int>()]["primitives"][0]["attributes"]["POSITION"]);
    for (double t : times_around_keys(keys)) {
      const Mat want = gltf_mini::world(f, ni, t);
      expect_mat_near(world_transform(*scene, uint32_t(ours), t), want, 2e-5,
                      anim.value("name", "") + " t=" + std::to_string(t));
      const auto verts = our_vertices(*scene, ours, t);
      ASSERT_EQ(verts.size() * 3, positions.size());
      for (size_t v = 0; v < verts.size(); ++v) {
        const auto p = gltf_mini::apply(want, {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]});
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(verts[v][c], p[size_t(c)], 5e-5) << name << " v" << v << " t=" << t;
      }
      ++checked;
    }
  }
  EXPECT_EQ(f.j["animations"].size(), 9u);
  EXPECT_GT(checked, 100);
}

TEST(GltfConformance, InterpolationTestHandNumbers) {
  REQUIRE_GLTF_SAMPLES();
  auto scene = load_scene(sample_path("InterpolationTest/InterpolationTest.gltf"), {});
  // "Step Translation" (Cube.006): y keys 6.665.., 10, 6, 10, 6 at 0, 0.4583, 0.8333, 1.2917, 1.7083 s.
  // STEP holds the earlier key all the way to the next one.
  const SceneNode& step = scene->nodes[size_t(scene->find_node("Cube.006"))];
  EXPECT_EQ(step.translation.interpolation, Interpolation::Step);
  EXPECT_NEAR(local_transform(step, 0.80)[3][1], 10.0, 1e-6);
  EXPECT_NEAR(local_transform(step, 0.8334)[3][1], 6.0, 1e-6);
  // "Linear Translation" (Cube.009): y 10 at 0.41667 s and 6 at 0.83333 s; a quarter in: 9.0.
  const SceneNode& lin = scene->nodes[size_t(scene->find_node("Cube.009"))];
  EXPECT_NEAR(local_transform(lin, 0.41666667 + 0.25 * 0.41666667)[3][1], 9.0, 1e-4);
  // "Linear Rotation" (Cube.005): keys (0,0,0,1) -> (0,0,-0.3827,0.9239) (0 -> -45 deg about Z)
  // over 0..0.41667 s: halfway is -22.5 deg, so column 0 is (cos 22.5, -sin 22.5).
  const SceneNode& rot = scene->nodes[size_t(scene->find_node("Cube.005"))];
  const glm::dmat4 m = local_transform(rot, 0.41666667 / 2);
  EXPECT_NEAR(m[0][0], std::cos(M_PI / 8), 1e-4);
  EXPECT_NEAR(m[0][1], -std::sin(M_PI / 8), 1e-4);
  // "CubicSpline Translation" (Cube.008): y 10 at 0.41667 s, 6 at 0.83333 s, all tangents zero.
  // A quarter of the way, Hermite gives 10 h00 + 6 h01 = 10 (0.84375) + 6 (0.15625) = 9.375
  // (linear would give 9.0; STEP 10).
  const SceneNode& cub = scene->nodes[size_t(scene->find_node("Cube.008"))];
  EXPECT_EQ(cub.translation.interpolation, Interpolation::CubicSpline);
  EXPECT_NEAR(local_transform(cub, 0.41666666 + 0.25 * 0.41666666)[3][1], 9.375, 1e-4);
}

// Documents why gltf_animation.cpp exists: Assimp 5.2 hands the STEP, LINEAR and CUBICSPLINE scale
// samplers of InterpolationTest over as identical key lists with no interpolation mode. If this
// starts failing, Assimp has learnt to keep the modes and our reader could be retired.
TEST(GltfConformance, Assimp52LosesInterpolationModes) {
  REQUIRE_GLTF_SAMPLES();
  Assimp::Importer imp;
  const aiScene* s = imp.ReadFile(sample_path("InterpolationTest/InterpolationTest.gltf"), 0);
  ASSERT_NE(s, nullptr);
  const aiNodeAnim *step = nullptr, *cubic = nullptr;
  for (unsigned a = 0; a < s->mNumAnimations; ++a) {
    const std::string n = s->mAnimations[a]->mName.C_Str();
    if (n == "Step Scale") step = s->mAnimations[a]->mChannels[0];
    if (n == "CubicSpline Scale") cubic = s->mAnimations[a]->mChannels[0];
  }
  ASSERT_TRUE(step && cubic);
  ASSERT_EQ(step->mNumScalingKeys, cubic->mNumScalingKeys);  // the cubic's tangents are gone
  for (unsigned k = 0; k < step->mNumScalingKeys; ++k) {
    EXPECT_EQ(step->mScalingKeys[k].mTime, cubic->mScalingKeys[k].mTime);
    EXPECT_EQ(step->mScalingKeys[k].mValue, cubic->mScalingKeys[k].mValue);
  }
}

TEST(GltfConformance, BoxAnimatedChannelsOfDifferentLengthsAndHierarchy) {
  REQUIRE_GLTF_SAMPLES();
  const std::string file = sample_path("BoxAnimated/BoxAnimated.gltf");
  gltf_mini::File f(file);
  auto scene = load_scene(file, {});
  // Rotation channel on node 2 spans 1.25..2.5 s, translation on node 0 spans 0..3.708 s.
  for (double t : {0.0, 0.5, 1.25, 1.6, 1.875, 2.3, 2.5, 3.0, 3.5, 3.70833, 5.0}) {
    for (int ni : {0, 1, 2, 3})
      expect_mat_near(
          world_transform(*scene, uint32_t(node_index(*scene, "nodes[" + std::to_string(ni) + "]")), t),
          gltf_mini::world(f, ni, t), 2e-5, "node " + std::to_string(ni) + " t=" + std::to_string(t));
    const auto positions = f.accessor(2);  // inner_box POSITION
    const auto verts = our_vertices(*scene, node_index(*scene, "nodes[2]"), t);
    const Mat w = gltf_mini::world(f, 2, t);
    for (size_t v = 0; v < verts.size(); v += 7) {
      const auto p = gltf_mini::apply(w, {positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]});
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(verts[v][c], p[size_t(c)], 5e-5);
    }
  }
  // By hand: translation y keys 0, 2.52, 2.52, 0 at 0, 1.25, 2.5, 3.70833 s. At 3.0 s the rotation
  // channel has ended (holds its last key) while the translation still runs: y = 2.52 (1 - 0.5/1.20833).
  EXPECT_NEAR(world_transform(*scene, uint32_t(node_index(*scene, "nodes[0]")), 3.0)[3][1],
              2.52 * (1 - 0.5 / 1.20833), 1e-4);
}

TEST(GltfConformance, SimpleSkinLinearBlendSkinning) {
  REQUIRE_GLTF_SAMPLES();
  const std::string file = sample_path("SimpleSkin/SimpleSkin.gltf");
  gltf_mini::File f(file);
  auto scene = load_scene(file, {});
  const int mesh_node = node_index(*scene, "nodes[0]");
  ASSERT_TRUE(scene->meshes[scene->nodes[size_t(mesh_node)].meshes[0]].skinned());
  for (double t : {0.0, 0.3, 1.0, 1.25, 2.75, 4.2, 5.5, 7.0}) {
    const auto verts = our_vertices(*scene, mesh_node, t);
    const auto want = expected_skinned(f, 0, t);
    ASSERT_EQ(verts.size(), want.size());
    for (size_t v = 0; v < verts.size(); ++v)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(verts[v][c], want[v][size_t(c)], 2e-5) << "v" << v << " t=" << t;
  }
  // By hand at t = 1 s: joint 2 (at y = 1) is rotated 90 degrees about Z.
  // Vertex 8 (-0.5, 2, 0), all on joint 2: (-0.5, 1) rotated -> (-1, -0.5), + (0, 1) = (-1, 0.5).
  // Vertex 4 (-0.5, 1, 0), half on each: 0.5 (-0.5, 1) + 0.5 (0, 0.5) = (-0.25, 0.75).
  const auto v1 = our_vertices(*scene, mesh_node, 1.0);
  EXPECT_NEAR(v1[8].x, -1.0, 1e-3);
  EXPECT_NEAR(v1[8].y, 0.5, 1e-3);
  EXPECT_NEAR(v1[4].x, -0.25, 1e-3);
  EXPECT_NEAR(v1[4].y, 0.75, 1e-3);
}

TEST(GltfConformance, RiggedSimpleSkinningUnderAMatrixRoot) {
  REQUIRE_GLTF_SAMPLES();
  const std::string file = sample_path("RiggedSimple/RiggedSimple.gltf");
  gltf_mini::File f(file);
  auto scene = load_scene(file, {});
  const int mesh_node = node_index(*scene, "nodes[1]");
  for (double t : {0.0, 0.04166662, 0.5, 1.0416670, 1.7, 2.0833330, 3.0}) {
    const auto verts = our_vertices(*scene, mesh_node, t);
    const auto want = expected_skinned(f, 1, t);
    ASSERT_EQ(verts.size(), want.size());
    double moved = 0;
    for (size_t v = 0; v < verts.size(); ++v)
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(verts[v][c], want[v][size_t(c)], 5e-5) << "v" << v << " t=" << t;
        moved = std::max(moved, std::abs(verts[v][c]));
      }
    EXPECT_GT(moved, 1.0);
  }
}

TEST(GltfConformance, AnimatedMorphCubeWeights) {
  REQUIRE_GLTF_SAMPLES();
  const std::string file = sample_path("AnimatedMorphCube/AnimatedMorphCube.gltf");
  gltf_mini::File f(file);
  auto scene = load_scene(file, {});
  const int ours = node_index(*scene, "AnimatedMorphCube");
  const auto& prim = f.j["meshes"][0]["primitives"][0];
  const auto base = f.accessor(prim["attributes"]["POSITION"]);
  const auto d0 = f.accessor(prim["targets"][0]["POSITION"]), d1 = f.accessor(prim["targets"][1]["POSITION"]);
  const auto& smp = f.j["animations"][0]["samplers"][0];
  const auto keys = f.accessor(smp["input"]), outs = f.accessor(smp["output"]);
  for (double t : {0.0, 0.0333333, 0.05, 0.9, 1.55, 2.0, 3.33, 4.19999}) {
    const auto w = gltf_mini::sample(keys, outs, 2, smp.value("interpolation", "LINEAR"), t, false);
    const Mat m = gltf_mini::world(f, 0, t);
    const auto verts = our_vertices(*scene, ours, t);
    ASSERT_EQ(verts.size() * 3, base.size());
    for (size_t v = 0; v < verts.size(); ++v) {
      std::array<double, 3> p;
      for (int c = 0; c < 3; ++c)
        p[size_t(c)] = base[3 * v + size_t(c)] + w[0] * d0[3 * v + size_t(c)] + w[1] * d1[3 * v + size_t(c)];
      const auto want = gltf_mini::apply(m, p);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(verts[v][c], want[size_t(c)], 2e-4) << "v" << v << " t=" << t;
    }
  }
  // Hand-copied from the file: the second key (t = 0.0333 s) has weights (0.001284, 0).
  std::vector<double> w;
  morph_weights(*scene, uint32_t(ours), scene->nodes[size_t(ours)].meshes[0], 0.033333335, w);
  EXPECT_NEAR(w[0], 0.0012839989, 1e-7);
  EXPECT_NEAR(w[1], 0.0, 1e-9);
}

TEST(GltfConformance, CesiumManGlbLoadsWithAllChannels) {
  REQUIRE_GLTF_SAMPLES();
  auto scene = load_scene(sample_path("CesiumMan/CesiumMan.glb"), {});
  size_t tracks = 0, skinned = 0;
  for (const auto& n : scene->nodes)
    tracks += !n.translation.empty() + !n.rotation.empty() + !n.scale.empty();
  for (const auto& m : scene->meshes) skinned += m.skinned();
  EXPECT_EQ(tracks, 57u);  // 19 joints x T/R/S, read from the GLB BIN chunk
  EXPECT_GE(skinned, 1u);
  EXPECT_GT(scene->time_end, 1.0);
}

// The sampled path end to end: animation.sample's points on InterpolationTest's cubic-spline
// rotating cube equal the spec's world positions of its distinct corners at frame / 24 s.
TEST(GltfConformance, SampledPointsAndVelocitiesFollowTheSpec) {
  REQUIRE_GLTF_SAMPLES();
  const std::string file = sample_path("InterpolationTest/InterpolationTest.gltf");
  gltf_mini::File f(file);
  auto scene = load_scene(file, {});
  SampleSettings s;
  s.scratcher = {"Cube.004"};  // "CubicSpline Rotation"
  s.scratchee = {"Plane"};
  s.first_frame = 0;
  s.last_frame = 44;
  s.substeps = 2;
  auto samples = LazySamples::create(scene, s);
  int ni = -1;
  for (size_t i = 0; i < f.j["nodes"].size(); ++i)
    if (f.j["nodes"][i].value("name", "") == "Cube.004") ni = int(i);
  ASSERT_GE(ni, 0);
  const auto pos = f.accessor(
      f.j["meshes"][f.j["nodes"][ni]["mesh"].get<int>()]["primitives"][0]["attributes"]["POSITION"]);
  std::set<std::array<double, 3>> corners;
  for (size_t v = 0; v < pos.size(); v += 3) corners.insert({pos[v], pos[v + 1], pos[v + 2]});
  ASSERT_EQ(samples->point_count(0), corners.size());  // 24 glTF vertices, 8 distinct corners
  ASSERT_EQ(samples->times().size(), 90u);
  std::vector<glm::vec3> P, V;
  for (size_t t = 0; t < samples->times().size(); ++t) {
    const double tc = samples->times()[t];
    EXPECT_DOUBLE_EQ(tc, samples->frames()[t] / 24.0);
    samples->scratcher_points(0, t, P, V);
    const Mat m = gltf_mini::world(f, ni, tc);
    const double h = 1e-5;
    const Mat mb = gltf_mini::world(f, ni, tc - h), ma = gltf_mini::world(f, ni, tc + h);
    for (size_t i = 0; i < P.size(); ++i) {
      double best = 1e9;
      std::array<double, 3> best_v{};
      for (const auto& c : corners) {
        const auto w = gltf_mini::apply(m, c);
        const double d = std::hypot(w[0] - P[i].x, w[1] - P[i].y, w[2] - P[i].z);
        if (d < best) best = d, best_v = c;
      }
      EXPECT_LT(best, 1e-4) << "point " << i << " t=" << tc;
      // Velocity away from keys (keys sit on whole frames): the spec curve's derivative.
      if (samples->frames()[t] != std::floor(samples->frames()[t])) {
        const auto a = gltf_mini::apply(ma, best_v), b = gltf_mini::apply(mb, best_v);
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(V[i][c], (a[size_t(c)] - b[size_t(c)]) / (2 * h), 2e-3) << "t=" << tc;
      }
    }
  }
}

// Velocities of deforming meshes (skinning; morph weights) against the spec positions' central
// difference, away from keys.
TEST(GltfConformance, DeformingVelocitiesFollowTheSpec) {
  REQUIRE_GLTF_SAMPLES();
  auto velocities = [](const Scene& s, int node, double t) {
    MeshInstance inst(s, uint32_t(node), s.nodes[size_t(node)].meshes.at(0));
    PoseRate pose;
    evaluate_pose(s, t, s.fps, pose);
    std::vector<glm::dvec3> pos(inst.vertex_count()), vel(inst.vertex_count());
    inst.evaluate(pose, nullptr, 0, pos.data(), vel.data());
    return vel;
  };
  const double h = 1e-5;
  {
    gltf_mini::File f(sample_path("SimpleSkin/SimpleSkin.gltf"));
    auto scene = load_scene(sample_path("SimpleSkin/SimpleSkin.gltf"), {});
    for (double t : {0.3, 1.7, 3.3, 5.2}) {  // inside segments where the joint turns
      const auto vel = velocities(*scene, node_index(*scene, "nodes[0]"), t);
      const auto a = expected_skinned(f, 0, t + h), b = expected_skinned(f, 0, t - h);
      double fastest = 0;
      for (size_t v = 0; v < vel.size(); ++v)
        for (int c = 0; c < 3; ++c) {
          const double want = (a[v][size_t(c)] - b[v][size_t(c)]) / (2 * h);
          EXPECT_NEAR(vel[v][c], want, 2e-3) << "v" << v << " t=" << t;
          fastest = std::max(fastest, std::abs(want));
        }
      EXPECT_GT(fastest, 0.1);  // it does move
    }
  }
  {
    const std::string file = sample_path("AnimatedMorphCube/AnimatedMorphCube.gltf");
    gltf_mini::File f(file);
    auto scene = load_scene(file, {});
    const auto& prim = f.j["meshes"][0]["primitives"][0];
    const auto base = f.accessor(prim["attributes"]["POSITION"]);
    const auto d0 = f.accessor(prim["targets"][0]["POSITION"]),
               d1 = f.accessor(prim["targets"][1]["POSITION"]);
    const auto& smp = f.j["animations"][0]["samplers"][0];
    const auto keys = f.accessor(smp["input"]), outs = f.accessor(smp["output"]);
    auto world_pos = [&](size_t v, double t) {
      const auto w = gltf_mini::sample(keys, outs, 2, "LINEAR", t, false);
      std::array<double, 3> p;
      for (int c = 0; c < 3; ++c)
        p[size_t(c)] = base[3 * v + size_t(c)] + w[0] * d0[3 * v + size_t(c)] + w[1] * d1[3 * v + size_t(c)];
      return gltf_mini::apply(gltf_mini::world(f, 0, t), p);
    };
    for (double t : {0.05, 1.55, 3.35}) {
      const auto vel = velocities(*scene, node_index(*scene, "AnimatedMorphCube"), t);
      for (size_t v = 0; v < vel.size(); ++v) {
        const auto a = world_pos(v, t + h), b = world_pos(v, t - h);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(vel[v][c], (a[size_t(c)] - b[size_t(c)]) / (2 * h), 5e-3);
      }
    }
  }
}

// glTF's texture V runs down; texgraph's runs up. Assimp flips it at import: ours = (u, 1 - v).
TEST(GltfConformance, UvsAreFlippedToVUp) {
  REQUIRE_GLTF_SAMPLES();
  const std::string file = sample_path("InterpolationTest/InterpolationTest.gltf");
  gltf_mini::File f(file);
  auto scene = load_scene(file, {});
  int ni = -1;
  for (size_t i = 0; i < f.j["nodes"].size(); ++i)
    if (f.j["nodes"][i].value("name", "") == "Plane") ni = int(i);
  ASSERT_GE(ni, 0);
  const auto uv = f.accessor(
      f.j["meshes"][f.j["nodes"][ni]["mesh"].get<int>()]["primitives"][0]["attributes"]["TEXCOORD_0"]);
  const auto& mesh = scene->meshes[scene->nodes[size_t(scene->find_node("Plane"))].meshes[0]];
  ASSERT_EQ(mesh.uv_sets.size(), 1u);
  ASSERT_EQ(mesh.uv_sets[0].size() * 2, uv.size());
  for (size_t v = 0; v < mesh.uv_sets[0].size(); ++v) {
    EXPECT_NEAR(mesh.uv_sets[0][v].x, uv[2 * v], 1e-6);
    EXPECT_NEAR(mesh.uv_sets[0][v].y, 1.0 - uv[2 * v + 1], 1e-6);
  }
}
