// The two node types as the framework sees them: registered specs (names other engineers build
// against) and compute() run through a minimal ComputeContext.
#include <gtest/gtest.h>

#include <map>

#include "scene/lazy_samples.h"
#include "scene/part_select.h"
#include "scene/scene_load.h"
#include "scene/scene_model.h"
#include "test_util.h"
#include "texgraph/json.h"
#include "texgraph/registry.h"

using namespace texgraph;

namespace {

class FakeContext final : public ComputeContext {
 public:
  FakeContext(const NodeType& type, ParamValue params) : type_(type), params_(std::move(params)) {
    for (const auto& p : type.spec.params)
      if (!params_.contains(p.name)) params_[p.name] = p.default_value;
    view_ = std::make_unique<ParamView>(params_, type_.spec, "n");
  }
  const ParamView& params() const override { return *view_; }
  ValuePtr input(const std::string& port) const override {
    auto it = in.find(port);
    return it == in.end() ? nullptr : it->second;
  }
  std::vector<ValuePtr> inputs(const std::string& port) const override { return {input(port)}; }
  void set_output(const std::string& port, ValuePtr v) override { out[port] = std::move(v); }
  void progress(double) override {}
  void warn(std::string message) override { warnings.push_back(std::move(message)); }
  std::vector<std::string> warnings;
  bool cancelled() const override { return false; }
  void check_image_size(const std::string&, int64_t, int64_t, int64_t) const override {}
  const std::filesystem::path& out_dir() const override { return dir_; }
  void run() { type_.compute(*this); }

  std::map<std::string, ValuePtr> in, out;

 private:
  const NodeType& type_;
  ParamValue params_;
  std::unique_ptr<ParamView> view_;
  std::filesystem::path dir_ = "/tmp";
};

// Runs the node and returns the NodeError it throws.
NodeError node_error(FakeContext& node) {
  try {
    node.run();
  } catch (const NodeError& e) {
    return e;
  }
  ADD_FAILURE() << "expected NodeError";
  return NodeError("", "");
}

const ParamSpec* param(const NodeSpec& s, const std::string& name) {
  for (const auto& p : s.params)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace

TEST(SceneNodes, SpecsMatchTheAgreedInterface) {
  const NodeType* load = find_node_type("scene.load");
  ASSERT_NE(load, nullptr);
  EXPECT_EQ(load->spec.outputs.at(0).name, "scene");
  EXPECT_EQ(load->spec.outputs.at(0).type, "scene");
  ASSERT_TRUE(param(load->spec, "source"));
  EXPECT_EQ(param(load->spec, "source")->type, ParamType::InputPath);
  EXPECT_EQ(param(load->spec, "source")->default_value, "builtin:pendulum");
  EXPECT_EQ(param(load->spec, "subdivisions")->default_value, 0);
  EXPECT_EQ(param(load->spec, "frame_count")->default_value, 256);
  for (const char* p : {"noise_amplitude", "seed", "fps"}) EXPECT_TRUE(param(load->spec, p)) << p;
  EXPECT_TRUE(bool(load->spec.hash_extra));

  const NodeType* sample = find_node_type("animation.sample");
  ASSERT_NE(sample, nullptr);
  EXPECT_EQ(sample->spec.inputs.at(0).name, "scene");
  EXPECT_EQ(sample->spec.outputs.at(0).name, "samples");
  EXPECT_EQ(sample->spec.outputs.at(0).type, "samples");
  EXPECT_EQ(param(sample->spec, "scratcher")->type, ParamType::StringList);
  EXPECT_EQ(param(sample->spec, "scratcher")->default_value, "arm");
  EXPECT_EQ(param(sample->spec, "scratchee")->default_value, "plate");
  // The animation's own range unless [first, last] is given.
  EXPECT_EQ(param(sample->spec, "frames")->type, ParamType::Json);
  EXPECT_EQ(param(sample->spec, "frames")->default_value, "auto");
  EXPECT_EQ(param(sample->spec, "substeps")->default_value, 1);
  EXPECT_EQ(param(sample->spec, "substeps")->min, 1.0);
  EXPECT_EQ(param(sample->spec, "sampling")->choices, (std::vector<std::string>{"vertices", "surface"}));
  EXPECT_EQ(param(sample->spec, "uv_set")->default_value,
            "auto");  // follows the material (docs/conventions.md)
  for (const char* p : {"fps", "density", "seed"}) EXPECT_TRUE(param(sample->spec, p)) << p;
  ASSERT_NE(find_value_reader("scene"), nullptr);
  ASSERT_NE(find_value_reader("samples"), nullptr);
}

TEST(SceneNodes, DefaultGraphStagesCompute) {
  FakeContext load(*find_node_type("scene.load"),
                   json::object({{"subdivisions", 27}, {"noise_amplitude", 0.0}}));
  load.run();
  auto scene = std::dynamic_pointer_cast<const scene::Scene>(load.out.at("scene"));
  ASSERT_TRUE(scene);
  FakeContext sample(*find_node_type("animation.sample"),
                     json::object({{"frames", {1, 32}}, {"substeps", 2}}));
  sample.in["scene"] = scene;
  sample.run();
  auto samples = std::dynamic_pointer_cast<const Samples>(sample.out.at("samples"));
  ASSERT_TRUE(samples);
  EXPECT_EQ(samples->times().size(), 64u);
  EXPECT_EQ(samples->point_count(0), 226u);
  EXPECT_EQ(samples->type_name(), "samples");
  // Params reach the pure function: surface sampling at a density.
  FakeContext surf(*find_node_type("animation.sample"),
                   json::object({{"sampling", "surface"}, {"density", 2.0}, {"frames", {5, 5}}}));
  surf.in["scene"] = scene;
  surf.run();
  auto s2 = std::dynamic_pointer_cast<const Samples>(surf.out.at("samples"));
  const scene::PendulumGeometry g;
  EXPECT_EQ(s2->point_count(0),
            size_t(std::round(2.0 * (4 * g.arm_width * g.arm_length + 2 * g.arm_width * g.arm_width))));
}

TEST(SceneNodes, ErrorsNameTheParam) {
  FakeContext load(*find_node_type("scene.load"), json::object({{"source", "/no/such/file.glb"}}));
  EXPECT_EQ(node_error(load).param(), "source");
  FakeContext sample(*find_node_type("animation.sample"), json::object({{"frames", {9, 2}}}));
  sample.in["scene"] = scene::load_scene("builtin:pendulum", {});
  EXPECT_EQ(node_error(sample).param(), "frames");
}

// The adapters name the param of the kernel input at fault and keep the kernel's message as it is.
TEST(SceneNodes, ErrorsAreTheKernelsWithTheParamNamed) {
  const auto pendulum = scene::load_scene("builtin:pendulum", {});
  const std::string kernel = scene_test::expect_scene_error([&] {
                               scene::select_parts(*pendulum, std::string("cog"), SceneInput::Scratcher);
                             }).what();
  FakeContext sample(*find_node_type("animation.sample"), json::object({{"scratcher", "cog"}}));
  sample.in["scene"] = pendulum;
  const NodeError e = node_error(sample);
  EXPECT_EQ(e.param(), "scratcher");
  EXPECT_EQ(e.what(), kernel);
  FakeContext load(*find_node_type("scene.load"), json::object({{"unit", "furlong"}}));
  const NodeError u = node_error(load);
  EXPECT_EQ(u.param(), "unit");
  EXPECT_NE(std::string(u.what()).find("unknown unit 'furlong'"), std::string::npos) << u.what();
}

TEST(SceneNodes, CacheKeyMaterialCoversExternalGltfBuffers) {
  REQUIRE_GLTF_SAMPLES();
  const std::string f = (scene_test::gltf_dir() / "InterpolationTest" / "InterpolationTest.gltf").string();
  EXPECT_NE(scene::source_fingerprint(f).find("interpolation.bin"), std::string::npos);
  EXPECT_EQ(scene::source_fingerprint("builtin:pendulum"), "");
  EXPECT_EQ(scene::source_fingerprint((scene_test::gltf_dir() / "BoxAnimated" / "BoxAnimated.gltf").string()),
            "");
}
