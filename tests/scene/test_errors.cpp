// Bad input is a SceneError naming the kernel input at fault, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "scene/animation_eval.h"
#include "scene/lazy_samples.h"
#include "scene/primitives.h"
#include "scene/scene_load.h"
#include "test_util.h"

using namespace texgraph::scene;
using scene_test::expect_scene_error;
using scene_test::TempDir;
using texgraph::SceneInput;

namespace {

std::string b64(const std::string& in) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    uint32_t v = uint32_t(static_cast<unsigned char>(in[i])) << 16;
    if (i + 1 < in.size()) v |= uint32_t(static_cast<unsigned char>(in[i + 1])) << 8;
    if (i + 2 < in.size()) v |= uint32_t(static_cast<unsigned char>(in[i + 2]));
    out += abc[(v >> 18) & 63];
    out += abc[(v >> 12) & 63];
    out += i + 1 < in.size() ? abc[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? abc[v & 63] : '=';
  }
  return out;
}

// A one-triangle glTF whose node translates to `x1` at 1 s.
std::string gltf_with_translation_key(float x1) {
  std::string bin;
  auto put = [&](std::initializer_list<float> fs) {
    for (float f : fs) bin.append(reinterpret_cast<const char*>(&f), 4);
  };
  put({0, 0, 0, 1, 0, 0, 0, 1, 0});  // positions, 36 bytes
  put({0, 1});                       // times, 8 bytes
  put({0, 0, 0, x1, 0, 0});          // translations, 24 bytes
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
  "nodes":[{"name":"arm","mesh":0}],
  "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
  "buffers":[{"byteLength":68,"uri":"data:application/octet-stream;base64,)" +
         b64(bin) + R"("}],
  "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":8},
                 {"buffer":0,"byteOffset":44,"byteLength":24}],
  "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
               {"bufferView":1,"componentType":5126,"count":2,"type":"SCALAR","min":[0],"max":[1]},
               {"bufferView":2,"componentType":5126,"count":2,"type":"VEC3"}],
  "animations":[{"channels":[{"sampler":0,"target":{"node":0,"path":"translation"}}],
                 "samplers":[{"input":1,"output":2}]}]})";
}

}  // namespace

TEST(SceneErrors, MissingFile) {
  const auto e = expect_scene_error([] { load_scene("/nonexistent/dir/scene.gltf", {}); });
  EXPECT_EQ(e.input(), SceneInput::Source);
  EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
}

TEST(SceneErrors, UnreadableEmptyOrFolder) {
  TempDir dir;
  const std::string empty = dir.write("empty.glb", "");
  auto e = expect_scene_error([&] { load_scene(empty, {}); });
  EXPECT_EQ(e.input(), SceneInput::Source);
  std::filesystem::create_directories(dir.path() / "folder.obj");
  e = expect_scene_error([&] { load_scene((dir.path() / "folder.obj").string(), {}); });
  EXPECT_EQ(e.input(), SceneInput::Source);
  const std::string garbage = dir.write("garbage.gltf", "{ this is not json");
  e = expect_scene_error([&] { load_scene(garbage, {}); });
  EXPECT_EQ(e.input(), SceneInput::Source);
  const std::string bad_fbx = dir.write("bad.fbx", "Kaydara FBX Binary  \x00\x1a\x00 truncated");
  e = expect_scene_error([&] { load_scene(bad_fbx, {}); });
  EXPECT_EQ(e.input(), SceneInput::Source);
}

TEST(SceneErrors, UnsupportedExtensionAndBuiltin) {
  TempDir dir;
  const std::string f = dir.write("model.xyz", "1 2 3\n");
  auto e = expect_scene_error([&] { load_scene(f, {}); });
  EXPECT_EQ(e.input(), SceneInput::Source);
  EXPECT_NE(std::string(e.what()).find(".xyz"), std::string::npos) << e.what();
  e = expect_scene_error([] { load_scene("builtin:teapot", {}); });
  EXPECT_EQ(e.input(), SceneInput::Source);
  EXPECT_NE(std::string(e.what()).find("builtin:pendulum"), std::string::npos) << e.what();
  e = expect_scene_error([&] { load_scene((dir.path() / "seq.####.abc").string(), {}); });
  EXPECT_EQ(e.input(), SceneInput::Source);
}

TEST(SceneErrors, ObjectNameNotFoundListsTheScenesNames) {
  SampleSettings s;
  s.scratcher = {"wheel*"};
  auto e = expect_scene_error([&] { LazySamples::create(load_scene("builtin:pendulum", {}), s); });
  EXPECT_EQ(e.input(), SceneInput::Scratcher);
  const std::string msg = e.what();
  EXPECT_NE(msg.find("wheel*"), std::string::npos) << msg;
  EXPECT_NE(msg.find("arm"), std::string::npos) << msg;
  EXPECT_NE(msg.find("plate"), std::string::npos) << msg;
  s.scratcher = {"arm"};
  s.scratchee = {"pivot"};  // a node, but without geometry
  e = expect_scene_error([&] { LazySamples::create(load_scene("builtin:pendulum", {}), s); });
  EXPECT_EQ(e.input(), SceneInput::Scratchee);
  EXPECT_NE(std::string(e.what()).find("no geometry"), std::string::npos) << e.what();
  s.scratchee = {};
  e = expect_scene_error([&] { LazySamples::create(load_scene("builtin:pendulum", {}), s); });
  EXPECT_EQ(e.input(), SceneInput::Scratchee);
  s.scratchee = {"plate"};
  s.pairs = {"arm plate"};
  e = expect_scene_error([&] { LazySamples::create(load_scene("builtin:pendulum", {}), s); });
  EXPECT_EQ(e.input(), SceneInput::Pairs);
}

TEST(SceneErrors, ScratcheeWithoutUvs) {
  SampleSettings s;
  s.scratcher = {"plate"};
  s.scratchee = {"arm"};  // the prism has no UV set
  s.uv_set = "0";
  auto e = expect_scene_error([&] { LazySamples::create(load_scene("builtin:pendulum", {}), s); });
  EXPECT_EQ(e.input(), SceneInput::UvSet);
  EXPECT_NE(std::string(e.what()).find("no UVs"), std::string::npos) << e.what();
  // "auto" falls back to a generated layout, and says so.
  s.uv_set = "auto";
  auto generated = LazySamples::create(load_scene("builtin:pendulum", {}), s);
  ASSERT_EQ(generated->warnings().size(), 1u);
  EXPECT_NE(generated->warnings()[0].find("'arm' has no UVs"), std::string::npos) << generated->warnings()[0];
  EXPECT_EQ(generated->scratchee_mesh(0).uv_set_names.at(size_t(generated->scratchee_uv_set(0))),
            "generated");
  s.scratcher = {"arm"};
  s.scratchee = {"plate"};
  s.uv_set = "uvs_that_do_not_exist";
  e = expect_scene_error([&] { LazySamples::create(load_scene("builtin:pendulum", {}), s); });
  EXPECT_EQ(e.input(), SceneInput::UvSet);
  EXPECT_NE(std::string(e.what()).find("map1"), std::string::npos) << e.what();
  s.uv_set = "3";
  EXPECT_EQ(expect_scene_error([&] { LazySamples::create(load_scene("builtin:pendulum", {}), s); }).input(),
            SceneInput::UvSet);
}

TEST(SceneErrors, EmptyOrReversedFrameRangeAndBadNumbers) {
  auto scene = load_scene("builtin:pendulum", {});
  SampleSettings s;
  s.first_frame = 20;
  s.last_frame = 10;
  auto e = expect_scene_error([&] { LazySamples::create(scene, s); });
  EXPECT_EQ(e.input(), SceneInput::Frames);
  EXPECT_NE(std::string(e.what()).find("reversed"), std::string::npos) << e.what();
  s.first_frame = 0;
  s.last_frame = int64_t(1) << 40;  // absurdly many samples
  EXPECT_EQ(expect_scene_error([&] { LazySamples::create(scene, s); }).input(), SceneInput::Frames);
  s.last_frame = 10;
  s.substeps = 0;
  EXPECT_EQ(expect_scene_error([&] { LazySamples::create(scene, s); }).input(), SceneInput::Substeps);
  s.substeps = 1;
  s.fps = -3;
  EXPECT_EQ(expect_scene_error([&] { LazySamples::create(scene, s); }).input(), SceneInput::Fps);
  s.fps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(expect_scene_error([&] { LazySamples::create(scene, s); }).input(), SceneInput::Fps);
  s.fps = 0;
  s.sampling = SamplingMode::Surface;
  s.density = 0;
  EXPECT_EQ(expect_scene_error([&] { LazySamples::create(scene, s); }).input(), SceneInput::Density);
  s.density = 1e12;  // billions of points
  EXPECT_EQ(expect_scene_error([&] { LazySamples::create(scene, s); }).input(), SceneInput::Density);
  LoadOptions lo;
  lo.frame_count = 0;
  EXPECT_EQ(expect_scene_error([&] { load_scene("builtin:pendulum", lo); }).input(), SceneInput::FrameCount);
  lo = {};
  lo.noise_amplitude_deg = std::numeric_limits<double>::infinity();
  EXPECT_EQ(expect_scene_error([&] { load_scene("builtin:pendulum", lo); }).input(),
            SceneInput::NoiseAmplitude);
  lo = {};
  lo.fps = -1;
  EXPECT_EQ(expect_scene_error([&] { load_scene("builtin:pendulum", lo); }).input(), SceneInput::Fps);
}

TEST(SceneErrors, NanOrInfiniteTransformsInFiles) {
  TempDir dir;
  // Sanity: the same file with a finite key loads and animates.
  const std::string ok = dir.write("ok.gltf", gltf_with_translation_key(2.f));
  auto scene = load_scene(ok, {});
  EXPECT_NEAR(world_transform(*scene, uint32_t(scene->find_node("arm")), 0.5)[3][0], 1.0, 1e-6);
  for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    const std::string f = dir.write("bad.gltf", gltf_with_translation_key(bad));
    const auto e = expect_scene_error([&] { load_scene(f, {}); });
    EXPECT_EQ(e.input(), SceneInput::Source);
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("arm"), std::string::npos) << e.what();
  }
  // A NaN vertex in an OBJ sequence frame.
  dir.write("s.1.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  dir.write("s.2.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  const auto e = expect_scene_error([&] { load_scene((dir.path() / "s.#.obj").string(), {}); });
  EXPECT_EQ(e.input(), SceneInput::Source);
}

TEST(SceneErrors, TransformsThatOverflowAtSampledTimes) {
  // Every number in the file is finite, but a parent scaled by 1e200 over a child scaled by 1e200
  // is infinite in the world: caught when sampling, naming the node and frame.
  auto s = std::make_shared<Scene>();
  s->meshes.push_back(make_box_grid("box", {0, 0, 0}, {1, 1, 1}, 1, 1, 1));
  s->meshes.push_back(make_plate("plate", 2, 1));
  SceneNode big;
  big.name = "big";
  big.rest_scale = glm::dvec3(1e200);
  big.rest = compose_trs(big.rest_translation, big.rest_rotation, big.rest_scale);
  SceneNode arm = big;
  arm.name = "arm";
  arm.parent = 0;
  arm.meshes = {0};
  SceneNode plate;
  plate.name = "plate";
  plate.meshes = {1};
  s->nodes = {big, arm, plate};
  validate_scene(*s);
  SampleSettings st;
  st.first_frame = st.last_frame = 1;
  const auto e = expect_scene_error([&] { LazySamples::create(s, st); });
  EXPECT_EQ(e.input(), SceneInput::Frames);
  EXPECT_NE(std::string(e.what()).find("'arm'"), std::string::npos) << e.what();
  // And a NaN placed straight into a scene's channel is refused by validation.
  s->nodes[1].translation.width = 3;
  s->nodes[1].translation.times = {0};
  s->nodes[1].translation.values = {0, std::nan(""), 0};
  EXPECT_EQ(expect_scene_error([&] { validate_scene(*s); }).input(), SceneInput::Source);
}

// glTF 2.0 section 3.6.2.4: an accessor must lie inside its buffer view. Assimp 5.2 does not check and
// reads past the buffer (fuzz_scene found it, tests/fuzz/regressions/scene/); we refuse the file first.
TEST(SceneErrors, GltfAccessorPastItsBufferViewIsRefusedBeforeAssimpReadsIt) {
  TempDir dir;
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      // 3 VEC3 floats are 36 bytes; at offset 4 the last one ends at 40 > 36.
      {R"({"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min")",
       R"({"bufferView":0,"byteOffset":4,"componentType":5126,"count":3,"type":"VEC3","min")",
       "accessor 0 runs past the end of bufferView 0"},
      // A view of 24 bytes at offset 44 ends at 68 = the buffer; at offset 48 it ends at 72 > 68.
      {R"("byteOffset":44,"byteLength":24)", R"("byteOffset":48,"byteLength":24)",
       "bufferView 2 runs past the end of buffer 0"},
      // Offsets must be multiples of the component size (4 for floats).
      {R"({"bufferView":1,"componentType":5126,"count":2,"type":"SCALAR")",
       R"({"bufferView":1,"byteOffset":1,"componentType":5126,"count":1,"type":"SCALAR")",
       "accessor 1: byteOffset is not a multiple of its component size"},
  };
  for (const Case& c : cases) {
    std::string text = gltf_with_translation_key(2.f);
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    const auto file = dir.path() / "broken.gltf";
    std::ofstream(file) << text;
    const auto e = expect_scene_error([&] { load_scene(file.string(), {}); });
    EXPECT_EQ(e.input(), SceneInput::Source);
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
  }
  // The unmodified file loads: the check refuses only what the specification forbids.
  const auto good = dir.path() / "good.gltf";
  std::ofstream(good) << gltf_with_translation_key(2.f);
  EXPECT_NO_THROW(load_scene(good.string(), {}));
}

// fuzz_scene: a non-numeric token in a Collada <p> made Debian's Assimp 5.2 allocate gigabytes (12 GB and
// 140 s in graphrun before std::bad_alloc). The index lists are checked first; a good file still loads.
TEST(SceneErrors, MalformedColladaArraysAndIndexListsAreRefusedBeforeAssimpReadsThem) {
  TempDir dir;
  const std::string head = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><up_axis>Y_UP</up_axis></asset>
  <library_geometries><geometry id="plate" name="plate"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 0 1</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>)";
  const std::string tail = R"(</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node name="plate">
    <instance_geometry url="#plate"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
  for (const std::string bad : {"0 1 2xxxx", "0 1 2\xe7\xe7", "0 -1 2"}) {
    const auto file = dir.path() / "broken.dae";
    std::ofstream(file, std::ios::binary) << head << bad << tail;
    const auto e = expect_scene_error([&] { load_scene(file.string(), {}); });
    EXPECT_EQ(e.input(), SceneInput::Source);
    EXPECT_NE(std::string(e.what()).find("<p> holds a character"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("broken.dae"), std::string::npos) << e.what();
  }
  // fuzz_scene again: an array whose count disagrees with its values, or an accessor reading past its
  // array, made Assimp read through a null pointer.
  struct Edit {
    std::string from, to, message;
  };
  const std::vector<Edit> edits = {
      {R"(id="pa" count="9")", R"(id="pa" count="0")", "count=\"0\" but holds 9 values"},
      {R"(accessor source="#pa" count="3")", R"(accessor source="#pa" count="4")", "from an array of 9"},
      {R"(count="3" stride="3")", R"(count="3" stride="-3")", "a non-negative integer is required"},
  };
  for (const Edit& e : edits) {
    std::string text = head + "0 1 2" + tail;
    const size_t at = text.find(e.from);
    ASSERT_NE(at, std::string::npos) << e.from;
    text.replace(at, e.from.size(), e.to);
    const auto file = dir.path() / "broken.dae";
    std::ofstream(file, std::ios::binary) << text;
    const auto err = expect_scene_error([&] { load_scene(file.string(), {}); });
    EXPECT_EQ(err.input(), SceneInput::Source);
    EXPECT_NE(std::string(err.what()).find(e.message), std::string::npos) << err.what();
  }
  const auto good = dir.path() / "good.dae";
  std::ofstream(good, std::ios::binary) << head << "0 1 2" << tail;
  const auto scene = load_scene(good.string(), {});
  ASSERT_NE(scene, nullptr);
}
