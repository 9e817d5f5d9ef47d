// FBX, Collada, OBJ and OBJ-sequence import on small files the tests write, each with an animated
// node (or moving vertices) whose positions are known by hand.
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <cmath>

#include "scene/animation_eval.h"
#include "scene/lazy_samples.h"
#include "scene/obj_sequence.h"
#include "scene/scene_load.h"
#include "test_util.h"

using namespace texgraph::scene;
using scene_test::TempDir;
using texgraph::SceneInput;

namespace {

const char* kCollada = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="plate-mesh" name="plate"><mesh>
      <source id="pp"><float_array id="ppa" count="12">-1 0 -1  1 0 -1  1 0 1  -1 0 1</float_array>
        <technique_common><accessor source="#ppa" count="4" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
      <source id="pu"><float_array id="pua" count="8">0 1  1 1  1 0  0 0</float_array>
        <technique_common><accessor source="#pua" count="4" stride="2"><param name="S" type="float"/><param name="T" type="float"/></accessor></technique_common></source>
      <vertices id="pv"><input semantic="POSITION" source="#pp"/></vertices>
      <triangles count="2"><input semantic="VERTEX" source="#pv" offset="0"/><input semantic="TEXCOORD" source="#pu" offset="1" set="0"/>
        <p>0 0 3 3 2 2  0 0 2 2 1 1</p></triangles>
    </mesh></geometry>
    <geometry id="arm-mesh" name="arm"><mesh>
      <source id="ap"><float_array id="apa" count="9">0 0 0  0.5 0 0  0 0.5 0</float_array>
        <technique_common><accessor source="#apa" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
      <vertices id="av"><input semantic="POSITION" source="#ap"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#av" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_animations>
    <animation id="tx">
      <source id="ti"><float_array id="tia" count="3">0 1 2</float_array>
        <technique_common><accessor source="#tia" count="3" stride="1"><param name="TIME" type="float"/></accessor></technique_common></source>
      <source id="to"><float_array id="toa" count="3">0 2 3</float_array>
        <technique_common><accessor source="#toa" count="3" stride="1"><param name="X" type="float"/></accessor></technique_common></source>
      <source id="tp"><Name_array id="tpa" count="3">LINEAR LINEAR LINEAR</Name_array>
        <technique_common><accessor source="#tpa" count="3" stride="1"><param name="INTERPOLATION" type="name"/></accessor></technique_common></source>
      <sampler id="ts"><input semantic="INPUT" source="#ti"/><input semantic="OUTPUT" source="#to"/><input semantic="INTERPOLATION" source="#tp"/></sampler>
      <channel source="#ts" target="rig_arm/location.X"/>
    </animation>
  </library_animations>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="plate" name="plate"><instance_geometry url="#plate-mesh"/></node>
      <node id="rig_arm" name="rig:arm"><translate sid="location">0 1 0</translate><instance_geometry url="#arm-mesh"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";

}  // namespace

TEST(ImportCollada, AnimatedNodeNamespaceAndUVs) {
  TempDir dir;
  const std::string file = dir.write("rig.dae", kCollada);
  auto scene = load_scene(file, {});
  const int arm = scene->find_node("rig:arm");
  ASSERT_GE(arm, 0) << "Collada node names (not ids) expected";
  // x: 0 at 0 s, 2 at 1 s, 3 at 2 s (LINEAR); y stays at the rest translate 1.
  for (auto [t, x] : {std::pair{0.0, 0.0}, {0.25, 0.5}, {1.0, 2.0}, {1.5, 2.5}, {2.0, 3.0}, {9.0, 3.0}}) {
    const glm::dmat4 m = world_transform(*scene, uint32_t(arm), t);
    EXPECT_NEAR(m[3][0], x, 1e-5) << "t=" << t;
    EXPECT_NEAR(m[3][1], 1.0, 1e-5);
  }
  EXPECT_DOUBLE_EQ(scene->fps, 24.0);  // Collada states none
  EXPECT_FALSE(scene->fps_from_file);
  // Through animation.sample, picking the arm without its namespace; frame 12 = 0.5 s.
  SampleSettings s;
  s.first_frame = 12;
  s.last_frame = 12;
  auto samples = LazySamples::create(scene, s);
  EXPECT_EQ(samples->pair(0).scratcher, "rig:arm");
  ASSERT_EQ(samples->point_count(0), 3u);
  std::vector<glm::vec3> P, V;
  samples->scratcher_points(0, 0, P, V);
  // Vertex (0.5, 0, 0) at x = 1 + 0.5, y = 1; velocity dx/dt = 2 units/s.
  bool found = false;
  for (size_t i = 0; i < P.size(); ++i)
    if (std::abs(P[i].x - 1.5f) < 1e-5f && std::abs(P[i].y - 1.f) < 1e-5f) {
      found = true;
      EXPECT_NEAR(V[i].x, 2.0, 1e-4);
      EXPECT_NEAR(V[i].y, 0.0, 1e-6);
    }
  EXPECT_TRUE(found);
  const texgraph::TriMesh& plate = samples->scratchee_mesh(0);
  EXPECT_EQ(plate.positions.size(), 4u);  // corners joined again after Assimp's per-corner split
  ASSERT_EQ(plate.uv_sets.size(), 1u);
  for (size_t v = 0; v < plate.positions.size(); ++v) {  // the file maps u = (x+1)/2, v = (1-z)/2
    const glm::vec2 uv = plate.uv_sets[0][v];
    EXPECT_NEAR(uv.x, (plate.positions[v].x + 1) / 2, 1e-6);
    EXPECT_NEAR(uv.y, (1 - plate.positions[v].z) / 2, 1e-6);
  }
}

TEST(ImportFbx, AsciiFbxFromAssimpsExporterWithAnimatedNode) {
  TempDir dir;
  // Build a scene in memory (the arm translating 0 -> 2 -> 3 in x over 0, 0.5, 1 s) and let
  // Assimp's exporter write ASCII FBX 7.5. (Its binary FBX writer in 5.2 produces files its own
  // reader rejects, "FBX-Tokenize ... block offset is out of range", so the ASCII flavour is used.)
  aiScene* s = new aiScene();
  s->mRootNode = new aiNode("root");
  aiNode* arm = new aiNode("arm");
  s->mRootNode->addChildren(1, &arm);
  s->mNumMeshes = 1;
  s->mMeshes = new aiMesh*[1];
  aiMesh* m = s->mMeshes[0] = new aiMesh();
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = 3;
  m->mVertices = new aiVector3D[3]{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m->mNumFaces = 1;
  m->mFaces = new aiFace[1];
  m->mFaces[0].mNumIndices = 3;
  m->mFaces[0].mIndices = new unsigned[3]{0, 1, 2};
  s->mNumMaterials = 1;
  s->mMaterials = new aiMaterial* [1] { new aiMaterial() };
  arm->mNumMeshes = 1;
  arm->mMeshes = new unsigned[1]{0};
  s->mNumAnimations = 1;
  s->mAnimations = new aiAnimation*[1];
  aiAnimation* a = s->mAnimations[0] = new aiAnimation();
  a->mName = "take";
  a->mDuration = 1;
  a->mTicksPerSecond = 1;
  a->mNumChannels = 1;
  a->mChannels = new aiNodeAnim*[1];
  aiNodeAnim* ch = a->mChannels[0] = new aiNodeAnim();
  ch->mNodeName = "arm";
  ch->mNumPositionKeys = 3;
  ch->mPositionKeys = new aiVectorKey[3]{{0, {0, 0, 0}}, {0.5, {2, 0, 0}}, {1, {3, 0, 0}}};
  ch->mNumRotationKeys = 1;
  ch->mRotationKeys = new aiQuatKey[1]{{0, aiQuaternion()}};
  ch->mNumScalingKeys = 1;
  ch->mScalingKeys = new aiVectorKey[1]{{0, {1, 1, 1}}};
  const std::string file = (dir.path() / "arm.fbx").string();
  {
    Assimp::Exporter ex;
    ASSERT_EQ(ex.Export(s, "fbxa", file), AI_SUCCESS) << ex.GetErrorString();
  }
  delete s;
  auto scene = load_scene(file, {});
  EXPECT_TRUE(scene->fps_from_file);  // FBX GlobalSettings TimeMode
  EXPECT_DOUBLE_EQ(scene->fps, 24.0);
  const int ni = scene->find_node("arm");
  ASSERT_GE(ni, 0);
  for (auto [t, x] : {std::pair{0.0, 0.0}, {0.25, 1.0}, {0.5, 2.0}, {0.75, 2.5}, {1.0, 3.0}})
    EXPECT_NEAR(world_transform(*scene, uint32_t(ni), t)[3][0], x, 1e-4) << "t=" << t;
  // fps override: frame 12 at 48 fps is 0.25 s.
  LoadOptions lo;
  lo.fps = 48;
  EXPECT_DOUBLE_EQ(load_scene(file, lo)->fps, 48.0);
}

TEST(ImportObj, StaticObjThroughAssimp) {
  TempDir dir;
  const std::string file = dir.write("plate.obj",
                                     "o plate\n"
                                     "v -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\n"
                                     "vt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\n"
                                     "f 1/1 4/4 3/3 2/2\n");
  auto scene = load_scene(file, {});
  ASSERT_GE(scene->find_node("plate"), 0);
  const auto& mesh = scene->meshes[scene->nodes[size_t(scene->find_node("plate"))].meshes[0]];
  EXPECT_EQ(mesh.positions.size(), 4u);
  EXPECT_EQ(mesh.triangles.size(), 2u);
  ASSERT_EQ(mesh.uv_sets.size(), 1u);
  for (size_t v = 0; v < 4; ++v) EXPECT_NEAR(mesh.uv_sets[0][v].x, (mesh.positions[v].x + 1) / 2, 1e-6);
}

namespace {
// A quad "arm" whose x moves 0, 1, 3 over frames 1..3, with a UV seam splitting vertex 1 (two vt
// for one v), and a static "plate".
std::string obj_frame(double dx) {
  std::string s = "# frame\no arm\n";
  for (auto [x, y] : {std::pair{0.0, 1.0}, {1.0, 1.0}, {1.0, 2.0}, {0.0, 2.0}})
    s += "v " + std::to_string(x + dx) + " " + std::to_string(y) + " 0\n";
  s += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.5 0.5\n";
  s += "f 1/1 2/2 3/3\nf 1/5 3/3 4/4\n";  // vertex 1 has two UVs: 5 render vertices, 4 points
  s += "o plate\nv -5 0 -5\nv 5 0 -5\nv 5 0 5\nv -5 0 5\nvt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\nf 5/6 8/9 7/8 6/7\n";
  return s;
}
}  // namespace

TEST(ImportObjSequence, PerFramePositionsInterpolationVelocityAndWelding) {
  TempDir dir;
  dir.write("arm.0001.obj", obj_frame(0));
  dir.write("arm.0002.obj", obj_frame(1));
  dir.write("arm.0003.obj", obj_frame(3));
  dir.write("arm.0003.obj.bak", "junk");  // not part of the sequence
  const std::string pattern = (dir.path() / "arm.####.obj").string();
  const auto files = find_sequence_files(pattern);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[2].frame, 3);
  auto scene = load_scene(pattern, {});
  EXPECT_EQ(scene->sequence_frames, (std::vector<double>{1, 2, 3}));
  const int arm = scene->find_node("arm");
  ASSERT_GE(arm, 0);
  EXPECT_EQ(scene->meshes[scene->nodes[size_t(arm)].meshes[0]].positions.size(), 5u);

  SampleSettings s;
  s.first_frame = 1;
  s.last_frame = 3;
  s.substeps = 2;  // frames 1, 1.5, 2, 2.5, 3, 3.5
  auto samples = LazySamples::create(scene, s);
  ASSERT_EQ(samples->point_count(0), 4u);  // the seam-split vertex counts once
  std::vector<glm::vec3> P, V;
  // dx(frame): 0, 1, 3 at 1, 2, 3; linear between; held after 3.
  const double dx[] = {0, 0.5, 1, 2, 3, 3};
  // Velocity (units/s at 24 fps): central difference over the frame: at 1.5 the segment slope
  // 1 * 24; at frame 2 the mean of both segments (1 + 2) / 2 * 24; at 3 the mean of 2 and 0.
  const double vx[] = {0.5 * 24, 1 * 24, 1.5 * 24, 2 * 24, 1 * 24, 0};
  for (size_t t = 0; t < 6; ++t) {
    samples->scratcher_points(0, t, P, V);
    float min_x = 1e9f;
    for (const auto& p : P) min_x = std::min(min_x, p.x);
    EXPECT_NEAR(min_x, dx[t], 1e-5) << "frame " << samples->frames()[t];
    EXPECT_NEAR(V[0].x, vx[t], 1e-3) << "frame " << samples->frames()[t];
  }
  EXPECT_TRUE(samples->scratchee_rigid(0));  // the plate never moves: stored once, treated as rigid
  // Changed topology in one frame is refused.
  dir.write("arm.0002.obj", obj_frame(1) + "f 1 2 4\n");
  const auto err = scene_test::expect_scene_error([&] { load_scene(pattern, {}); });
  EXPECT_EQ(err.input(), SceneInput::Source);
  EXPECT_NE(std::string(err.what()).find("arm.0002.obj"), std::string::npos) << err.what();
}

TEST(ImportObjSequence, PatternWithNoFiles) {
  TempDir dir;
  const auto err =
      scene_test::expect_scene_error([&] { load_scene((dir.path() / "cloth.####.obj").string(), {}); });
  EXPECT_EQ(err.input(), SceneInput::Source);
  EXPECT_NE(std::string(err.what()).find("no files match"), std::string::npos) << err.what();
}

TEST(ImportObjSequence, FingerprintCoversEveryFrame) {
  TempDir dir;
  dir.write("a.01.obj", obj_frame(0));
  dir.write("a.02.obj", obj_frame(1));
  const std::string pattern = (dir.path() / "a.##.obj").string();
  const std::string before = source_fingerprint(pattern);
  EXPECT_NE(before.find("a.01.obj"), std::string::npos);
  EXPECT_NE(before.find("a.02.obj"), std::string::npos);
  dir.write("a.02.obj", obj_frame(1) + "# edited, longer\n");
  EXPECT_NE(source_fingerprint(pattern), before);
  dir.write("a.03.obj", obj_frame(2));
  EXPECT_NE(source_fingerprint(pattern).find("a.03.obj"), std::string::npos);
}
