// The proximity node types through the registry: declared ports and params, outputs, param errors.
#include <gtest/gtest.h>

#include <map>

#include "proximity/node_errors.h"
#include "test_meshes.h"
#include "test_samples.h"
#include "texgraph/domain/contacts.h"
#include "texgraph/domain/uv_layout.h"
#include "texgraph/json.h"
#include "texgraph/registry.h"

using namespace texgraph;

namespace {

// Runs one node type's compute with the spec's defaults overridden by `params`.
class FakeContext final : public ComputeContext {
 public:
  FakeContext(const NodeType& type, ParamValue params, ValuePtr samples)
      : params_json_(std::move(params)), samples_(std::move(samples)) {
    for (const auto& p : type.spec.params)
      if (!params_json_.contains(p.name)) params_json_[p.name] = p.default_value;
    view_ = std::make_unique<ParamView>(params_json_, type.spec, "n");
  }
  const ParamView& params() const override { return *view_; }
  ValuePtr input(const std::string& port) const override { return port == "samples" ? samples_ : nullptr; }
  std::vector<ValuePtr> inputs(const std::string& port) const override { return {input(port)}; }
  void set_output(const std::string& port, ValuePtr v) override { outputs[port] = std::move(v); }
  void progress(double f) override { last_progress = f; }
  void warn(std::string message) override { warnings.push_back(std::move(message)); }
  std::vector<std::string> warnings;
  bool cancelled() const override { return false; }
  void check_image_size(const std::string& param, int64_t w, int64_t h, int64_t) const override {
    if (w * h > (int64_t(1) << 26)) throw NodeError(param, "too big");
  }
  const std::filesystem::path& out_dir() const override { return dir_; }

  std::map<std::string, ValuePtr> outputs;
  double last_progress = -1;

 private:
  ParamValue params_json_;
  ValuePtr samples_;
  std::unique_ptr<ParamView> view_;
  std::filesystem::path dir_;
};

std::shared_ptr<test::TestSamples> plate_samples() {
  auto s = std::make_shared<test::TestSamples>();
  s->scratchee = test::grid_plate(2, 2, 2.f, 2.f);
  s->set_times(3);
  for (int t = 0; t < 3; ++t)
    s->points.push_back({{0.5f, 0.5f, 0.5f}, {1.5f, 1.5f, 2.5f}, {1.f, 1.2f, 0.9f}, {1.1f, 1.f, 1.1f}});
  s->scratcher_tris = {{0, 1, 2}, {0, 2, 3}};
  return s;
}

std::string param_error(const NodeType& type, const json& params) {
  FakeContext ctx(type, params, plate_samples());
  try {
    type.compute(ctx);
  } catch (const NodeError& e) {
    return e.param();
  }
  return "(none)";
}

}  // namespace

TEST(ProximityNodes, DeclaredInterface) {
  for (const char* name : {"proximity.filter", "proximity.texels"}) {
    const NodeType* t = find_node_type(name);
    ASSERT_NE(t, nullptr) << name;
    ASSERT_EQ(t->spec.inputs.size(), 1u);
    EXPECT_EQ(t->spec.inputs[0].name, "samples");
    EXPECT_EQ(t->spec.inputs[0].type, "samples");
    ASSERT_EQ(t->spec.outputs.size(), 2u);
    EXPECT_EQ(t->spec.outputs[0].name, "contacts");
    EXPECT_EQ(t->spec.outputs[1].name, "layout");
    EXPECT_EQ(t->spec.outputs[1].type, "uvlayout");
    std::map<std::string, const ParamSpec*> params;
    for (const auto& p : t->spec.params) params[p.name] = &p;
    ASSERT_TRUE(params.count("threshold"));
    EXPECT_EQ(params["threshold"]->default_value, 1.5);
    EXPECT_EQ(params["side"]->default_value, "outer");
  }
  const NodeType* tex = find_node_type("proximity.texels");
  EXPECT_EQ(tex->spec.params[1].name, "resolution");
  EXPECT_EQ(tex->spec.params[1].default_value, ParamValue::array({1024, 1024}));
}

TEST(ProximityNodes, FilterComputesContactsAndLayout) {
  const NodeType* t = find_node_type("proximity.filter");
  // The fixture's points stand still over the plate: min_speed 0 keeps them (the thesis)...
  FakeContext ctx(*t, {{"threshold", 1.0}, {"min_speed", 0.0}}, plate_samples());
  t->compute(ctx);
  auto stream = std::dynamic_pointer_cast<const ContactStream>(ctx.outputs["contacts"]);
  auto l = std::dynamic_pointer_cast<const UvLayout>(ctx.outputs["layout"]);
  ASSERT_TRUE(stream && l);
  auto c = stream->contacts();
  EXPECT_EQ(c->size(), 3u * 2u);  // points 0 and 2 at every time (distances 0.5, 0.9)
  // ...and the default, which wants sliding, drops them all.
  FakeContext still(*t, {{"threshold", 1.0}}, plate_samples());
  t->compute(still);
  auto none = std::dynamic_pointer_cast<const ContactStream>(still.outputs["contacts"]);
  ASSERT_TRUE(none);
  EXPECT_EQ(none->contacts()->size(), 0u);
  // Only the consumer learns that the stream is empty; the stream carries what it should say.
  ASSERT_TRUE(none->when_empty);
  const auto said = none->when_empty();
  ASSERT_EQ(said.size(), 1u);
  EXPECT_NE(said[0].find("no contacts: the parts came within the threshold"), std::string::npos) << said[0];
  EXPECT_NE(said[0].find("never slid past each other faster than min_speed 0.01"), std::string::npos)
      << said[0];
  EXPECT_EQ(c->threshold, 1.f);
  EXPECT_EQ(l->triangles.size(), 8u);
  EXPECT_EQ(ctx.last_progress, 1.0);
}

TEST(ProximityNodes, TexelsComputesContactsAndLayout) {
  const NodeType* t = find_node_type("proximity.texels");
  FakeContext ctx(*t, {{"threshold", 1.0}, {"resolution", {16, 16}}, {"min_speed", 0.0}}, plate_samples());
  t->compute(ctx);
  auto stream = std::dynamic_pointer_cast<const ContactStream>(ctx.outputs["contacts"]);
  ASSERT_TRUE(stream && ctx.outputs["layout"]);
  auto c = stream->contacts();
  EXPECT_GT(c->size(), 0u);
}

TEST(ProximityNodes, BadParamsAreNodeErrorsNamingTheParam) {
  const NodeType* f = find_node_type("proximity.filter");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(param_error(*f, {{"threshold", nan}}), "threshold");
  EXPECT_EQ(param_error(*f, {{"threshold", inf}}), "threshold");
  EXPECT_EQ(param_error(*f, {{"threshold", 1e300}}), "threshold");  // beyond float
  EXPECT_EQ(param_error(*f, {{"threshold", -2.0}}), "threshold");
  EXPECT_EQ(param_error(*f, {{"penetration", nan}}), "penetration");
  const NodeType* t = find_node_type("proximity.texels");
  EXPECT_EQ(param_error(*t, {{"resolution", {0, 16}}}), "resolution");
  EXPECT_EQ(param_error(*t, {{"resolution", {100000, 100000}}}), "resolution");
  EXPECT_EQ(param_error(*t, {{"threshold", nan}}), "threshold");
  EXPECT_EQ(param_error(*t, {{"resolution", {8, 8}}}), "(none)");
}

// The kernels name their inputs by proximity::ProximityInput; each maps to a param or the input port
// that both nodes (or, for the resolution, the texel node) declare.
TEST(ProximityNodes, EveryKernelInputMapsToWhatTheNodesDeclare) {
  using proximity::ProximityInput;
  auto declares = [](const char* type, const std::string& name) {
    const NodeType* t = find_node_type(type);
    for (const auto& p : t->spec.params)
      if (p.name == name) return true;
    for (const auto& p : t->spec.inputs)
      if (p.name == name) return true;
    return false;
  };
  for (ProximityInput in :
       {ProximityInput::Samples, ProximityInput::Threshold, ProximityInput::Penetration}) {
    EXPECT_TRUE(declares("proximity.filter", proximity::node_param(in))) << proximity::node_param(in);
    EXPECT_TRUE(declares("proximity.texels", proximity::node_param(in))) << proximity::node_param(in);
  }
  EXPECT_TRUE(declares("proximity.texels", proximity::node_param(ProximityInput::Resolution)));
  EXPECT_EQ(std::string(proximity::node_param(ProximityInput::Samples)), "samples");
  EXPECT_EQ(std::string(proximity::node_param(ProximityInput::Resolution)), "resolution");
}

// A kernel error thrown after the node's compute, while a consumer reads the stream, still names the
// node's param: here a deforming scratchee that loses a vertex at the second sampled time.
TEST(ProximityNodes, StreamErrorsNameTheParam) {
  for (const char* type : {"proximity.filter", "proximity.texels"}) {
    auto s = plate_samples();
    s->rigid = false;
    const std::vector<glm::vec3> rest = s->scratchee.positions;
    s->deformed = [rest](size_t t) {
      std::vector<glm::vec3> p = rest;
      if (t > 0) p.pop_back();
      return p;
    };
    const NodeType* t = find_node_type(type);
    json params = {{"threshold", 1.0}, {"min_speed", 0.0}};
    if (std::string(type) == "proximity.texels") params["resolution"] = {16, 16};
    FakeContext ctx(*t, params, s);
    t->compute(ctx);  // checked and prepared: the first time is fine
    auto stream = std::dynamic_pointer_cast<const ContactStream>(ctx.outputs["contacts"]);
    ASSERT_TRUE(stream) << type;
    try {
      stream->stream(0, stream->time_count(), [](const Contacts&, size_t) {});
      ADD_FAILURE() << type << ": streamed a scratchee that changes its vertex count";
    } catch (const NodeError& e) {
      EXPECT_EQ(e.param(), "samples") << type;
      EXPECT_NE(std::string(e.what()).find("vertices at time index 1"), std::string::npos) << e.what();
    }
    EXPECT_THROW(stream->contacts(), NodeError) << type;
  }
}

// The generic mapping: a kernel's own input enum to whatever the adapter calls it.
TEST(KernelErrors, MapToTheAdaptersParamAndKeepTheMessage) {
  enum class In { Mesh, Size };
  using Error = KernelError<In>;
  auto param_of = [](In in) { return in == In::Mesh ? "scene" : "resolution"; };
  try {
    map_kernel_errors<In>(param_of, [] { throw Error(In::Size, "must be at least 1"); });
    FAIL() << "nothing thrown";
  } catch (const NodeError& e) {
    EXPECT_EQ(e.param(), "resolution");
    EXPECT_STREQ(e.what(), "must be at least 1");
  }
  EXPECT_EQ(map_kernel_errors<In>(param_of, [] { return 7; }), 7);
  // Another kernel's errors and other exceptions pass through unchanged.
  enum class Other { X };
  EXPECT_THROW(map_kernel_errors<In>(param_of, [] { throw KernelError<Other>(Other::X, "x"); }),
               KernelError<Other>);
  EXPECT_THROW(map_kernel_errors<In>(param_of, [] { throw std::runtime_error("io"); }), std::runtime_error);
}
