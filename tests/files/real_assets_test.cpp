// Real-asset behaviour on a multi-part skinned robot written here as glTF (one mesh, a material per
// part, parts bound to different joints, UV'd, keyed at 30 fps) and a Collada file keyed at 30 fps:
// parts by every selector kind, the scene's own frame rate and range, thresholds with units,
// min_speed on parts moving rigidly together, and the warnings. Expected values are derived by hand
// from the motion written into the files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <tuple>

#include "graphrun_support.h"
#include "proximity/contact_extract.h"
#include "proximity/contact_warnings.h"
#include "scene/lazy_samples.h"
#include "scene/part_select.h"
#include "scene/scene_load.h"
#include "texgraph/json.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace files {
namespace {

using scene::LazySamples;
using scene::SampleSettings;

// The robot. Joints: "hip" (a root) slides along +x at 0.5 m/s; "knee", its child, starts 1 m above
// it and moves (0.2, -1, 0) m/s relative to it. One unnamed node carries mesh "body", skinned to both:
//   primitive 0, material "plate_mat": a 2 m x 2 m plate in y = 0, bound to hip;
//   primitive 1, material "pin_mat":   a 10 cm triangle, bound to knee: world y = 1 - t, so at t it is
//                                      1 - t above the plate, sliding over it at 0.2 m/s;
//   primitive 2, material "pad_mat":   a 10 cm triangle 1 cm above the plate, bound to hip: it moves
//                                      with the plate (rigidly together), always 1 cm away.
// Keys every 1/30 s for 2 s: frames 0..60 at 30 fps.
std::string robot_gltf() {
  GltfBuilder b;
  b.doc["materials"] = json::array();
  for (const char* m : {"plate_mat", "pin_mat", "pad_mat"}) b.doc["materials"].push_back({{"name", m}});
  using Part = GltfBuilder::SkinnedPrimitive;
  const std::vector<Part> parts = {
      {{{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}},
       {{0, 1}, {1, 1}, {1, 0}, {0, 0}},
       {0, 2, 1, 0, 3, 2},
       {0}},
      {{{-0.05f, 1, -0.05f}, {0.05f, 1, -0.05f}, {0, 1, 0.05f}}, {{0, 0}, {1, 0}, {0.5f, 1}}, {0, 1, 2}, {1}},
      {{{0.5f, 0.01f, 0}, {0.6f, 0.01f, 0}, {0.55f, 0.01f, 0.1f}},
       {{0, 0}, {1, 0}, {0.5f, 1}},
       {0, 1, 2},
       {0}}};
  b.add_skinned_mesh("body", parts);
  // Inverse bind matrices (column-major): hip at the origin, knee 1 m up in the bind pose.
  std::vector<float> ibm = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,
                            1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1};
  const int ibm_acc = b.add_floats(ibm, 16);
  b.add_node({{"mesh", 0}, {"skin", 0}}, true);                                        // 0: unnamed
  const int hip = b.add_node({{"name", "hip"}, {"children", {2}}}, true);              // 1
  const int knee = b.add_node({{"name", "knee"}, {"translation", {0, 1, 0}}}, false);  // 2
  b.doc["skins"] = json::array({{{"joints", {hip, knee}}, {"inverseBindMatrices", ibm_acc}}});
  std::vector<float> times;
  std::vector<Vec3> hip_at, knee_at;
  for (int k = 0; k <= 60; ++k) {
    const float t = float(k) / 30.f;
    times.push_back(t);
    hip_at.push_back({0.5f * t, 0, 0});
    knee_at.push_back({0.2f * t, 1 - t, 0});
  }
  b.animate_translation(hip, times, hip_at);
  b.animate_translation(knee, times, knee_at);
  return b.gltf_text();
}

struct Robot {
  TempDir dir{"robot"};
  fs::path file = dir / "robot.gltf";
  Robot() { write_file(file, robot_gltf()); }
  scene::ScenePtr load(const std::string& unit = "") const {
    scene::LoadOptions o;
    o.unit = unit;
    return scene::load_scene(file.string(), o);
  }
};

SampleSettings own_frames() {
  SampleSettings s;
  s.frames_auto = true;
  return s;
}

std::shared_ptr<Contacts> contacts_of(const scene::ScenePtr& s, const std::string& scratcher,
                                      const std::string& scratchee, double threshold, float min_speed,
                                      SampleSettings settings = own_frames()) {
  settings.scratcher = {scratcher};
  settings.scratchee = {scratchee};
  auto samples = LazySamples::create(s, settings);
  proximity::ProximitySettings cfg;
  cfg.threshold = float(threshold);
  cfg.side = proximity::Side::Both;
  cfg.min_speed = min_speed;
  return proximity::filter_contacts(*samples, cfg).contacts;
}

std::multiset<int> frames_of(const Contacts& c, double fps) {
  std::multiset<int> out;
  for (size_t i = 0; i < c.size(); ++i) out.insert(int(std::lround(double(c.time[i]) * fps)));
  return out;
}

// |1 - f/30| <= 0.05 m: frames 28.5..31.5, so 29, 30 and 31, each with the pin's three vertices.
const std::multiset<int> kPinFrames30 = {29, 29, 29, 30, 30, 30, 31, 31, 31};

TEST(RealAssets, TheFileKeyTimesGiveThirtyFpsAndTheAnimationsOwnRange) {
  Robot r;
  auto s = r.load();
  EXPECT_DOUBLE_EQ(s->fps, 30.0);
  EXPECT_TRUE(s->fps_from_file);
  EXPECT_EQ(s->frame_range(), std::make_pair(int64_t(0), int64_t(60)));
  EXPECT_DOUBLE_EQ(s->metres_per_unit, 1.0);  // glTF is in metres
  SampleSettings st;
  st.frames_auto = true;
  st.scratcher = {"material:pin_mat"};
  st.scratchee = {"material:plate_mat"};
  auto samples = LazySamples::create(s, st);
  EXPECT_EQ(samples->frame_range(), std::make_pair(int64_t(0), int64_t(60)));
  EXPECT_EQ(samples->times().size(), 61u);
  EXPECT_TRUE(samples->warnings().empty());
}

TEST(RealAssets, EverySelectorKindPicksThePinAndThePlate) {
  Robot r;
  auto s = r.load();
  for (auto [a, b] : {std::pair{"material:pin_mat", "material:plate_mat"},
                      {"primitive:body/1", "primitive:body/0"},
                      {"joint:knee", "material:plate*"},
                      {"material:pin*", "primitive:body/0"}}) {
    auto c = contacts_of(s, a, b, 0.05, 0.f);
    EXPECT_EQ(frames_of(*c, 30), kPinFrames30) << a << " on " << b;
  }
  // joint:hip is the plate and the pad together; the pad is 0.3 m or more from the pin at t = 1 s.
  EXPECT_EQ(frames_of(*contacts_of(s, "joint:knee", "joint:hip", 0.05, 0.f), 30), kPinFrames30);
  // Sampled at 24 fps instead, the same motion is within 5 cm at frames 22.8..25.2.
  scene::LoadOptions o;
  o.fps = 24;
  auto s24 = scene::load_scene(r.file.string(), o);
  EXPECT_EQ(frames_of(*contacts_of(s24, "joint:knee", "material:plate_mat", 0.05, 0.f), 24),
            (std::multiset<int>{23, 23, 23, 24, 24, 24, 25, 25, 25}));
}

TEST(RealAssets, SelectorsResolveToTheRightPieces) {
  Robot r;
  auto s = r.load();
  // The unnamed node is "nodes[0]": taken literally, not as the glob "nodes" + class [0].
  auto whole = scene::select_parts(*s, std::string("nodes[0]"), SceneInput::Scratcher);
  ASSERT_EQ(whole.size(), 1u);
  EXPECT_EQ(whole[0].name, "nodes[0]");
  EXPECT_EQ(whole[0].pieces.size(), 3u);
  auto mesh = scene::select_parts(*s, std::string("mesh:body"), SceneInput::Scratcher);
  ASSERT_EQ(mesh.size(), 1u);
  EXPECT_EQ(mesh[0].triangle_count(*s), 4u);
  auto mats = scene::select_parts(*s, std::string("material:p*_mat"), SceneInput::Scratcher);
  ASSERT_EQ(mats.size(), 3u);  // one part per material
  EXPECT_EQ(mats[0].name, "material:plate_mat");
  auto hip = scene::select_parts(*s, std::string("joint:hip"), SceneInput::Scratchee);
  ASSERT_EQ(hip.size(), 1u);
  EXPECT_EQ(hip[0].triangle_count(*s), 3u);  // plate (2) + pad (1)
  auto prims = scene::select_parts(*s, std::string("primitive:body/*"), SceneInput::Scratchee);
  EXPECT_EQ(prims.size(), 3u);
}

TEST(RealAssets, ErrorsListWhatTheSceneHasForTheSelectorKind) {
  Robot r;
  auto s = r.load();
  auto message = [&](const std::string& sel) {
    try {
      scene::select_parts(*s, sel, SceneInput::Scratcher);
    } catch (const SceneError& e) {
      EXPECT_EQ(e.input(), SceneInput::Scratcher);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("material:knee").find("materials are: plate_mat, pin_mat, pad_mat"), std::string::npos)
      << message("material:knee");
  EXPECT_NE(message("joint:ankle").find("joints are: hip, knee"), std::string::npos);
  EXPECT_NE(message("primitive:body/7").find("body/0, body/1, body/2"), std::string::npos);
  // A bare name that is a joint, not an object: the message says how to select it.
  const std::string knee = message("knee");
  EXPECT_NE(knee.find("joint:knee"), std::string::npos) << knee;
  EXPECT_NE(knee.find("objects are: nodes[0]"), std::string::npos) << knee;
}

TEST(RealAssets, PartsMovingRigidlyTogetherGiveNoContactsByDefault) {
  Robot r;
  auto s = r.load();
  // The pad is 1 cm above the plate at all 61 frames: the thesis counts its 3 vertices every frame.
  EXPECT_EQ(contacts_of(s, "material:pad_mat", "material:plate_mat", 0.05, 0.f)->size(), 61u * 3u);
  const float auto_speed = proximity::effective_min_speed(-1, 0.05);
  EXPECT_FLOAT_EQ(auto_speed, 0.0005f);
  EXPECT_EQ(contacts_of(s, "material:pad_mat", "material:plate_mat", 0.05, auto_speed)->size(), 0u);
  // The pin slides at 0.2 m/s: kept.
  EXPECT_EQ(frames_of(*contacts_of(s, "material:pin_mat", "material:plate_mat", 0.05, auto_speed), 30),
            kPinFrames30);
}

TEST(RealAssets, ThresholdsWithUnitsUseTheDeclaredUnit) {
  Robot r;
  auto s = r.load();
  SampleSettings st;
  st.frames_auto = true;
  st.scratcher = {"joint:knee"};
  st.scratchee = {"material:plate_mat"};
  auto m = LazySamples::create(s, st);
  EXPECT_DOUBLE_EQ(proximity::threshold_in_scene_units("5cm", *m), 0.05);
  EXPECT_DOUBLE_EQ(proximity::threshold_in_scene_units("50 mm", *m), 0.05);
  EXPECT_DOUBLE_EQ(proximity::threshold_in_scene_units(0.05, *m), 0.05);
  EXPECT_DOUBLE_EQ(proximity::threshold_in_scene_units("0.05", *m), 0.05);
  // Declared in centimetres, the same file's numbers are cm: 5 cm is 5 units.
  auto cm = LazySamples::create(r.load("cm"), st);
  EXPECT_DOUBLE_EQ(proximity::threshold_in_scene_units("5cm", *cm), 5.0);
  EXPECT_THROW(proximity::threshold_in_scene_units("5 parsecs", *m), NodeError);
}

// A Collada scene keyed at 30 fps (times in seconds, as Collada stores them): a plate and a pin
// node whose y goes 1 -> -1 over 2 s.
std::string collada_30fps() {
  std::string times, ys;
  for (int k = 0; k <= 60; ++k) {
    char b[64];
    std::snprintf(b, sizeof b, "%.9g ", k / 30.0);
    times += b;
    std::snprintf(b, sizeof b, "%.9g ", 1 - k / 30.0);
    ys += b;
  }
  std::string interp;
  for (int k = 0; k <= 60; ++k) interp += "LINEAR ";
  return R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries>
    <geometry id="plate-mesh" name="plate"><mesh>
      <source id="pp"><float_array id="ppa" count="12">-1 0 -1 1 0 -1 1 0 1 -1 0 1</float_array>
        <technique_common><accessor source="#ppa" count="4" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
      <source id="pt"><float_array id="pta" count="8">0 0 1 0 1 1 0 1</float_array>
        <technique_common><accessor source="#pta" count="4" stride="2"><param name="S" type="float"/><param name="T" type="float"/></accessor></technique_common></source>
      <vertices id="pv"><input semantic="POSITION" source="#pp"/></vertices>
      <triangles count="2"><input semantic="VERTEX" source="#pv" offset="0"/><input semantic="TEXCOORD" source="#pt" offset="1" set="0"/><p>0 0 2 2 1 1 0 0 3 3 2 2</p></triangles>
    </mesh></geometry>
    <geometry id="pin-mesh" name="pin"><mesh>
      <source id="ap"><float_array id="apa" count="9">-0.05 0 -0.05 0.05 0 -0.05 0 0 0.05</float_array>
        <technique_common><accessor source="#apa" count="3" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
      <vertices id="av"><input semantic="POSITION" source="#ap"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#av" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_animations>
    <animation id="ty">
      <source id="ti"><float_array id="tia" count="61">)" +
         times + R"(</float_array>
        <technique_common><accessor source="#tia" count="61" stride="1"><param name="TIME" type="float"/></accessor></technique_common></source>
      <source id="to"><float_array id="toa" count="61">)" +
         ys + R"(</float_array>
        <technique_common><accessor source="#toa" count="61" stride="1"><param name="Y" type="float"/></accessor></technique_common></source>
      <source id="tp"><Name_array id="tpa" count="61">)" +
         interp + R"(</Name_array>
        <technique_common><accessor source="#tpa" count="61" stride="1"><param name="INTERPOLATION" type="name"/></accessor></technique_common></source>
      <sampler id="ts"><input semantic="INPUT" source="#ti"/><input semantic="OUTPUT" source="#to"/><input semantic="INTERPOLATION" source="#tp"/></sampler>
      <channel source="#ts" target="pin/location.Y"/>
    </animation>
  </library_animations>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="plate" name="plate"><instance_geometry url="#plate-mesh"/></node>
      <node id="pin" name="pin"><translate sid="location">0 1 0</translate><instance_geometry url="#pin-mesh"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
}

TEST(RealAssets, ColladaIsSampledAtTheRateItsKeysSitOn) {
  TempDir dir("collada30");
  write_file(dir / "pin.dae", collada_30fps());
  auto s = scene::load_scene((dir / "pin.dae").string(), {});
  EXPECT_DOUBLE_EQ(s->fps, 30.0);
  EXPECT_EQ(s->frame_range(), std::make_pair(int64_t(0), int64_t(60)));
  EXPECT_DOUBLE_EQ(s->metres_per_unit, 1.0);
  // The pin does not slide (straight down): min_speed 0 keeps the thesis' contacts.
  EXPECT_EQ(frames_of(*contacts_of(s, "pin", "plate", 0.05, 0.f), 30), kPinFrames30);
}

// graphrun as a user runs it on the robot: the default graph up to the contacts.
CommandResult run_robot(const Robot& r, const std::string& args) {
  return run_graphrun(
      r.dir.path(),
      "scratch_default.json --no-cache --only contacts --out out --set scene=robot.gltf " + args);
}

TEST(RealAssetsCli, InfoListsWhatTheSceneHas) {
  Robot r;
  const auto run = run_graphrun(r.dir.path(), "--info robot.gltf");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  for (const char* want : {"1 m per unit (glTF: metres)", "frames 0..60 at 30 fps (from the file)",
                           "nodes[0]", "primitive:body/1  material:pin_mat  3 vertices, 1 triangles, skinned",
                           "materials (material:NAME): plate_mat pin_mat pad_mat",
                           "joints (joint:NAME, triangles skinned mostly to each): hip (3) knee (1)"})
    EXPECT_NE(run.output.find(want), std::string::npos) << want << "\n" << run.output;
  const auto js = run_graphrun(r.dir.path(), "--info robot.gltf --info-json");
  ASSERT_EQ(js.exit_code, 0) << js.output;
  const json doc = json::parse(js.output.substr(js.output.find('{')));
  EXPECT_EQ(doc["animation"]["fps"], 30.0);
  EXPECT_EQ(doc["materials"].size(), 3u);
  // The plate spans 2 m in x and z at frame 0 (hip at the origin); the pin is 1 m up.
  EXPECT_DOUBLE_EQ(doc["bounds"]["size"][0].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(doc["bounds"]["size_metres"][1].get<double>(), 1.0);
}

TEST(RealAssetsCli, ContactsWithAUnitAndNoWarnings) {
  Robot r;
  const auto run =
      run_robot(r, "--set scratcher=material:pin_mat --set scratchee=material:plate_mat --set threshold=5cm");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("warning"), std::string::npos) << run.output;
}

TEST(RealAssetsCli, EachWarningIsWorded) {
  Robot r;
  const std::string pin = "--set scratcher=material:pin_mat --set scratchee=material:plate_mat ";
  struct Case {
    std::string args;
    std::vector<std::string> want;
  };
  // At frame 20 the pin is 1 - 20/30 = 0.3333 m above the plate: its closest approach in frames 0..20.
  for (const Case& c : std::vector<Case>{
           {pin + "--set threshold=1mm --set frames=[0,20] --set sampling=vertices",
            {"no contacts: nothing came within the threshold 0.001 scene units (1 mm)",
             "the closest approach seen was 0.3333",
             "at frame 20 ('material:pin_mat' to 'material:plate_mat')"}},
           {pin + "--set threshold=5cm --set frames=[0,100]",
            {"frames [0, 100] go outside the animation's own range [0, 60] at 30 fps (the file's): 40 "
             "frame(s) "
             "after it hold the last pose"}},
           {pin + "--set threshold=5cm --set frames=[-5,10]",
            {"frames start at -5: negative frame numbers", "5 frame(s) before it hold the first pose"}},
           {pin + "--set threshold=1", {"is more than 10% of scratchee 'material:plate_mat'"}},
           // The plate is 2.83 m across: floats resolve about 1e-7 of that, and 1e-5 of it is the floor.
           {pin + "--set threshold=0.00001 --set sampling=vertices",
            {"is below what float positions resolve on scratchee 'material:plate_mat'"}},
           {pin + "--set threshold=1cm --set sampling=vertices",
            {"scratcher 'material:pin_mat' is sampled at 3 points about", "more than twice the threshold"}},
           {"--set scratcher=material:pad_mat --set scratchee=material:plate_mat --set threshold=5cm",
            {"never slid past each other faster than min_speed 0.0005"}}}) {
    const auto run = run_robot(r, c.args);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    for (const auto& w : c.want) EXPECT_NE(run.output.find(w), std::string::npos) << w << "\n" << run.output;
  }
  // min_speed 0: the resting pad's contacts are kept, so nothing is said about it.
  const auto kept = run_robot(r,
                              "--set scratcher=material:pad_mat --set scratchee=material:plate_mat "
                              "--set threshold=5cm --set contacts.min_speed=0");
  EXPECT_EQ(kept.output.find("no contacts"), std::string::npos) << kept.output;
}

TEST(RealAssetsCli, OutIsCheckedBeforeAnythingIsComputed) {
  Robot r;
  write_file(r.dir / "afile", "x");
  const auto run = run_graphrun(r.dir.path(), "scratch_default.json --no-cache --out afile/sub");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("is a file, not a folder"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("nodes computed"), std::string::npos) << run.output;
}

TEST(RealAssetsCli, DryRunResolvesSelectorsAgainstTheScene) {
  Robot r;
  auto dry = [&](const std::string& args) {
    return run_graphrun(r.dir.path(),
                        "scratch_default.json --dry-run --out out --set scene=robot.gltf " + args);
  };
  const auto bad = dry("--set scratcher=material:pin_mat --set scratchee=material:nope");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  for (const char* want : {"scratch_default.json: node 'sample' param 'scratchee'",
                           "no material matches 'nope'", "plate_mat, pin_mat, pad_mat"})
    EXPECT_NE(bad.output.find(want), std::string::npos) << want << "\n" << bad.output;
  const auto bad_pair = dry("--set 'sample.pairs=[\"material:pin_mat>joint:elbow\"]'");
  EXPECT_EQ(bad_pair.exit_code, 2) << bad_pair.output;
  EXPECT_NE(bad_pair.output.find("node 'sample' param 'pairs'"), std::string::npos) << bad_pair.output;
  EXPECT_NE(bad_pair.output.find("hip, knee"), std::string::npos) << bad_pair.output;
  const auto good = dry("--set scratcher=material:pin_mat --set scratchee=material:plate_mat");
  EXPECT_EQ(good.exit_code, 0) << good.output;
  EXPECT_NE(good.output.find("would compute"), std::string::npos) << good.output;
  // Still nothing written: no output folder.
  EXPECT_FALSE(fs::exists(r.dir / "out")) << good.output;
}

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The maps follow the base texture's size unless 'resolution' is set; an explicit resolution wins, and
// a base of another size or aspect is then said to differ.
TEST(RealAssetsCli, MapsFollowTheBaseTextureUnlessResolutionIsSet) {
  TempDir dir("base_size");
  auto run = [&](int w, int h, const std::string& extra) {
    const std::string name = "base_" + std::to_string(w) + "x" + std::to_string(h) + ".png";
    EXPECT_TRUE(write_png(dir / name, w, h, std::vector<uint8_t>(size_t(w) * size_t(h) * 3, 128)));
    fs::remove_all(dir / "out");
    return run_graphrun(dir.path(), "scratch_default.json --no-cache --out out --set base=" + name + extra);
  };
  auto size_of = [&](const char* file) {
    const Picture p = read_picture(dir / "out" / file);
    return std::to_string(p.width) + "x" + std::to_string(p.height);
  };
  for (auto [w, h] : {std::pair{200, 100}, std::pair{512, 512}}) {
    const std::string base = std::to_string(w) + "x" + std::to_string(h);
    const auto follow = run(w, h, "");
    EXPECT_EQ(follow.exit_code, 0) << follow.output;
    EXPECT_EQ(follow.output.find("'resolution'"), std::string::npos) << follow.output;
    for (const char* file : {"counts.exr", "density.exr", "heatmap.png", "overlay.png", "albedo.png",
                             "height.png", "normal.png"})
      EXPECT_EQ(size_of(file), base) << file << "\n" << follow.output;
  }
  // Sharded, the merge takes the shards' size: the bytes of the whole run (the 512x512 one above).
  const std::string base = " --no-cache --set base=base_512x512.png";
  for (const char* k : {"0/2", "1/2"}) {
    const auto shard =
        run_graphrun(dir.path(), std::string("scratch_default.json --out shards --shard ") + k + base);
    EXPECT_EQ(shard.exit_code, 0) << shard.output;
  }
  const auto merged =
      run_graphrun(dir.path(), "scratch_default.json --out merged --merge-shards shards" + base);
  EXPECT_EQ(merged.exit_code, 0) << merged.output;
  const std::string whole = file_bytes(dir / "out" / "counts.exr");
  EXPECT_FALSE(whole.empty());
  EXPECT_EQ(file_bytes(dir / "merged" / "counts.exr"), whole) << merged.output;
  // Explicit [1024, 1024] against a 200x100 base: another size and another aspect.
  const auto wide = run(200, 100, " --set resolution=[1024,1024]");
  EXPECT_EQ(wide.exit_code, 0) << wide.output;
  for (const char* want : {"base_200x100.png' is 200x100 but 'resolution' is [1024, 1024]",
                           "will differ in size, and its aspect differs, so contacts are stretched over it",
                           "set resolution to [200, 100] to match"})
    EXPECT_NE(wide.output.find(want), std::string::npos) << want << "\n" << wide.output;
  EXPECT_EQ(size_of("counts.exr"), "1024x1024") << wide.output;
  EXPECT_EQ(size_of("heatmap.png"), "1024x1024") << wide.output;
  EXPECT_EQ(size_of("albedo.png"), "200x100") << wide.output;
  // Explicit [300, 300] against 512x512: another size, the same aspect.
  const auto square = run(512, 512, " --set resolution=[300,300]");
  EXPECT_NE(square.output.find("is 512x512 but 'resolution' is [300, 300]"), std::string::npos)
      << square.output;
  EXPECT_EQ(square.output.find("aspect differs"), std::string::npos) << square.output;
  EXPECT_EQ(size_of("counts.exr"), "300x300") << square.output;
  // Explicitly the base's size: nothing to say.
  const auto same = run(512, 512, " --set resolution=[512,512]");
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_EQ(same.output.find("'resolution'"), std::string::npos) << same.output;
  EXPECT_EQ(size_of("counts.exr"), "512x512") << same.output;
}

// Assimp numbers meshes in the order the scene reaches them, not the file's: here the scene lists the
// node carrying mesh 1 ("single", 3 triangles, material c) before the node carrying mesh 0 ("pair":
// primitive 0 with 2 triangles and material a, primitive 1 with 1 triangle and material b). Each name
// must land on its own triangles.
TEST(RealAssets, GltfMeshesAreNamedThroughTheNodesThatCarryThem) {
  GltfBuilder b;
  b.doc["materials"] = json::array({{{"name", "a"}}, {{"name", "b"}}, {{"name", "c"}}});
  b.add_mesh("pair", {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}, {}, {0, 1, 2, 0, 2, 3}, 0);
  b.add_mesh("moved", {{0, 1, 0}, {1, 1, 0}, {1, 1, 1}}, {}, {0, 1, 2}, 1);
  b.doc["meshes"][0]["primitives"].push_back(b.doc["meshes"][1]["primitives"][0]);
  b.doc["meshes"].erase(1);
  b.add_mesh("single", {{0, 2, 0}, {1, 2, 0}, {1, 2, 1}, {0, 2, 1}, {0.5f, 2, 2}}, {},
             {0, 1, 2, 0, 2, 3, 3, 2, 4}, 2);
  b.add_node({{"name", "carries_single"}, {"mesh", 1}}, true);
  b.add_node({{"name", "carries_pair"}, {"mesh", 0}}, true);
  TempDir dir("gltf_order");
  write_file(dir / "order.gltf", b.gltf_text());
  auto s = scene::load_scene((dir / "order.gltf").string(), {});
  struct Want {
    std::string selector, node;
    size_t triangles;
  };
  for (const Want& w : std::vector<Want>{{"mesh:single", "carries_single", 3},
                                         {"material:c", "carries_single", 3},
                                         {"primitive:single/0", "carries_single", 3},
                                         {"mesh:pair", "carries_pair", 3},
                                         {"primitive:pair/0", "carries_pair", 2},
                                         {"material:a", "carries_pair", 2},
                                         {"primitive:pair/1", "carries_pair", 1},
                                         {"material:b", "carries_pair", 1}}) {
    const auto parts = scene::select_parts(*s, w.selector, SceneInput::Scratchee);
    ASSERT_EQ(parts.size(), 1u) << w.selector;
    EXPECT_EQ(parts[0].triangle_count(*s), w.triangles) << w.selector;
    for (const auto& piece : parts[0].pieces) EXPECT_EQ(s->nodes[piece.node].name, w.node) << w.selector;
  }
}

// Khronos BoxAnimated (its JSON: node 2 carries mesh 0 "inner_box", 62 triangles, material "inner";
// node 3 carries mesh 1 "outer_box", 192 triangles, material "outer"; the scene lists node 3 first).
TEST(RealAssets, KhronosBoxAnimatedPartsByMeshMaterialAndPrimitive) {
  const fs::path file = fs::path(TEXGRAPH_SHARED_DIR) / "data/gltf/BoxAnimated/BoxAnimated.gltf";
  if (!fs::exists(file)) GTEST_SKIP() << "Khronos samples not found at " << file;
  auto s = scene::load_scene(file.string(), {});
  for (auto [selector, node, triangles] : {std::tuple{"mesh:inner_box", "nodes[2]", 62},
                                           {"material:inner", "nodes[2]", 62},
                                           {"primitive:inner_box/0", "nodes[2]", 62},
                                           {"mesh:outer_box", "nodes[3]", 192},
                                           {"material:outer", "nodes[3]", 192},
                                           {"primitive:outer_box/0", "nodes[3]", 192},
                                           {"nodes[2]", "nodes[2]", 62}}) {
    const auto parts = scene::select_parts(*s, std::string(selector), SceneInput::Scratcher);
    ASSERT_EQ(parts.size(), 1u) << selector;
    EXPECT_EQ(parts[0].triangle_count(*s), size_t(triangles)) << selector;
    ASSERT_EQ(parts[0].pieces.size(), 1u) << selector;
    EXPECT_EQ(s->nodes[parts[0].pieces[0].node].name, node) << selector;
  }
}

TEST(RealAssets, KhronosCesiumManPartsByJoint) {
  const fs::path file = fs::path(TEXGRAPH_SOURCE_DIR) / "../shared/data/gltf/CesiumMan/CesiumMan.glb";
  if (!fs::exists(file)) GTEST_SKIP() << "Khronos samples not found at " << file;
  auto s = scene::load_scene(file.string(), {});
  const auto joints = scene::joint_names(*s);
  EXPECT_EQ(joints.size(), 19u);  // CesiumMan's skin has 19 joints
  // Every triangle goes to exactly one joint: the joint parts add up to the mesh.
  size_t total = 0, sum = 0;
  for (const auto& m : s->meshes) total += m.triangles.size();
  for (const auto& part : scene::select_parts(*s, std::vector<std::string>{"joint:*"}, SceneInput::Scratchee))
    sum += part.triangle_count(*s);
  EXPECT_EQ(sum, total);
  EXPECT_GT(s->time_end, s->time_begin);
  // One mesh, one primitive, one material: 4672 triangles (the file's index count / 3) by each kind.
  for (const char* sel :
       {"mesh:Cesium_Man", "material:Cesium_Man-effect", "primitive:Cesium_Man/0", "Cesium_Man"})
    EXPECT_EQ(scene::select_parts(*s, std::string(sel), SceneInput::Scratchee).at(0).triangle_count(*s),
              4672u)
        << sel;
  // The triangles whose three vertices' JOINTS_0/WEIGHTS_0 sum highest for leg_joint_L_5 (counted from
  // the file with numpy): 172.
  EXPECT_EQ(scene::select_parts(*s, std::string("joint:leg_joint_L_5"), SceneInput::Scratchee)
                .at(0)
                .triangle_count(*s),
            172u);
}

}  // namespace
}  // namespace files
TEXGRAPH_END_NAMESPACE  // namespace texgraph
