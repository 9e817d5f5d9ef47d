// The scene kernels' errors and the nodes' side of them: a kernel called without a node throws a
// SceneError naming its own input; scene.load and animation.sample turn it into a NodeError naming
// their param, with the kernel's message unchanged.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/host_scene.h"
#include "scene/lazy_samples.h"
#include "scene/node_errors.h"
#include "scene/part_select.h"
#include "scene/scene_load.h"
#include "test_util.h"
#include "texgraph/param_value.h"
#include "texgraph/registry.h"

using namespace texgraph;
using scene_test::expect_scene_error;

namespace {

struct Expected {
  SceneInput input;
  const char* param;
  const char* node_type;  // the node whose kernels take that input
};
// Written from the node types' docs (graphrun --describe), not from node_errors.h.
const std::vector<Expected> kExpected = {
    {SceneInput::Source, "source", "scene.load"},
    {SceneInput::Unit, "unit", "scene.load"},
    {SceneInput::Fps, "fps", "scene.load"},
    {SceneInput::Subdivisions, "subdivisions", "scene.load"},
    {SceneInput::FrameCount, "frame_count", "scene.load"},
    {SceneInput::NoiseAmplitude, "noise_amplitude", "scene.load"},
    {SceneInput::Scene, "scene", "animation.sample"},
    {SceneInput::Scratcher, "scratcher", "animation.sample"},
    {SceneInput::Scratchee, "scratchee", "animation.sample"},
    {SceneInput::Pairs, "pairs", "animation.sample"},
    {SceneInput::Frames, "frames", "animation.sample"},
    {SceneInput::Substeps, "substeps", "animation.sample"},
    {SceneInput::Fps, "fps", "animation.sample"},
    {SceneInput::Density, "density", "animation.sample"},
    {SceneInput::Threshold, "threshold", "animation.sample"},
    {SceneInput::Spacing, "spacing", "animation.sample"},
    {SceneInput::UvSet, "uv_set", "animation.sample"},
};

bool has_param_or_input(const NodeSpec& spec, const std::string& name) {
  for (const auto& p : spec.params)
    if (p.name == name) return true;
  for (const auto& p : spec.inputs)
    if (p.name == name) return true;
  return false;
}

}  // namespace

TEST(SceneNodeErrors, EveryInputMapsToTheParamOfTheNodeThatTakesIt) {
  std::set<int> covered;
  for (const Expected& e : kExpected) {
    EXPECT_EQ(std::string(scene::node_param(e.input)), e.param);
    const NodeType* type = find_node_type(e.node_type);
    ASSERT_NE(type, nullptr) << e.node_type;
    EXPECT_TRUE(has_param_or_input(type->spec, e.param)) << e.node_type << " has no '" << e.param << "'";
    covered.insert(int(e.input));
  }
  // Every enumerator, UvSet being the last.
  EXPECT_EQ(covered.size(), size_t(SceneInput::UvSet) + 1);
  for (int i = 0; i <= int(SceneInput::UvSet); ++i) EXPECT_TRUE(covered.count(i)) << i;
}

TEST(SceneNodeErrors, MappingKeepsTheMessageAndPassesOtherErrorsAndValuesThrough) {
  try {
    scene::map_scene_errors([]() -> int { throw SceneError(SceneInput::UvSet, "no UV set 'x'"); });
    FAIL() << "expected NodeError";
  } catch (const NodeError& e) {
    EXPECT_EQ(e.param(), "uv_set");
    EXPECT_STREQ(e.what(), "no UV set 'x'");
  }
  EXPECT_THROW(scene::map_scene_errors([] { throw std::runtime_error("disk"); }), std::runtime_error);
  EXPECT_EQ(scene::map_scene_errors([] { return 7; }), 7);
}

TEST(SceneNodeErrors, KernelsCalledWithoutANodeThrowSceneErrors) {
  const auto pendulum = scene::load_scene("builtin:pendulum", {});
  // A selector blames whichever input the caller says it came from, with the same message.
  std::set<std::string> messages;
  for (SceneInput in : {SceneInput::Scratcher, SceneInput::Scratchee, SceneInput::Pairs}) {
    const SceneError e = expect_scene_error([&] { scene::select_parts(*pendulum, std::string("cog"), in); });
    EXPECT_EQ(e.input(), in);
    messages.insert(e.what());
  }
  EXPECT_EQ(messages.size(), 1u);
  EXPECT_NE(messages.begin()->find("'cog'"), std::string::npos) << *messages.begin();

  scene::SampleSettings s;
  s.first_frame = 5, s.last_frame = 1;
  EXPECT_EQ(expect_scene_error([&] { scene::check_settings(s); }).input(), SceneInput::Frames);
  s = {};
  s.spacing = 0;
  EXPECT_EQ(expect_scene_error([&] { scene::check_settings(s); }).input(), SceneInput::Spacing);
  // A length with a unit for a scene that declares none: the length's own check, blamed on the input.
  s = {};
  s.sampling = scene::SamplingMode::Surface;
  s.threshold = parse_length(texgraph::ParamValue("2mm"), "threshold");
  const SceneError unit_less = expect_scene_error([&] { scene::LazySamples::create(pendulum, s); });
  EXPECT_EQ(unit_less.input(), SceneInput::Threshold);
  EXPECT_NE(std::string(unit_less.what()).find("has a unit, but the scene declares none"), std::string::npos)
      << unit_less.what();
  EXPECT_EQ(expect_scene_error([] { scene::find_host_scene("host:nobody-registered-this"); }).input(),
            SceneInput::Source);
  scene::LoadOptions unit;
  unit.unit = "furlong";
  EXPECT_EQ(expect_scene_error([&] { scene::load_scene("builtin:pendulum", unit); }).input(),
            SceneInput::Unit);
  scene::LoadOptions sub;
  sub.subdivisions = -1;
  EXPECT_EQ(expect_scene_error([&] { scene::load_scene("builtin:pendulum", sub); }).input(),
            SceneInput::Subdivisions);
}
