// Enum params: the spec's choices and the values compute reads come from one Choice table, a graph
// naming another choice is a one-line graph error naming node and param, and compute never falls back
// to a default for a name its table lacks.
#include <gtest/gtest.h>

#include "support.h"

namespace {

using namespace tgtest;
using texgraph::Choice;
using texgraph::ComputeContext;
using texgraph::Evaluator;
using texgraph::ParamType;

enum class Shade { Light, Dark };
constexpr Choice<Shade> kShades[] = {{"light", Shade::Light}, {"dark", Shade::Dark}};
// The same param read through a table that lacks "dark" (a spec and a compute that disagree).
constexpr Choice<Shade> kLightOnly[] = {{"light", Shade::Light}};

texgraph::NodeSpec shade_spec(const std::string& type) {
  return {
      .type = type,
      .doc = "Test node: 1 for a light shade, 2 for a dark one.",
      .outputs = {{.name = "out", .type = "number", .doc = "1 or 2"}},
      .params = {{.name = "shade",
                  .type = ParamType::Enum,
                  .default_value = "light",
                  .doc = "light or dark",
                  .choices = texgraph::choice_names(kShades)}},
      .cache = texgraph::CachePolicy::None,
  };
}
TEXGRAPH_REGISTER_NODE(shade_spec("test.shade"), [](ComputeContext& ctx) {
  const Shade s = ctx.params().get_enum("shade", kShades);
  ctx.set_output("out", std::make_shared<texgraph::Number>(s == Shade::Dark ? 2.0 : 1.0));
});
TEXGRAPH_REGISTER_NODE(shade_spec("test.shade_light_only"), [](ComputeContext& ctx) {
  const Shade s = ctx.params().get_enum("shade", kLightOnly);
  ctx.set_output("out", std::make_shared<texgraph::Number>(s == Shade::Dark ? 2.0 : 1.0));
});

TEST(EnumParam, SpecChoicesAreTheTableNamesInOrder) {
  EXPECT_EQ(texgraph::choice_names(kShades), (std::vector<std::string>{"light", "dark"}));
  EXPECT_EQ(*texgraph::find_choice(kShades, "dark"), Shade::Dark);
  EXPECT_EQ(texgraph::find_choice(kShades, "Dark"), nullptr);
  EXPECT_EQ(texgraph::choice_name(kShades, Shade::Light), "light");
}

TEST(EnumParam, ComputeReadsTheValueTheChoiceStandsFor) {
  TempDir dir;
  auto g = load(graph_doc({{"l", {{"type", "test.shade"}}},
                           {"d", {{"type", "test.shade"}, {"params", {{"shade", "dark"}}}}}}),
                dir.path());
  auto r = Evaluator({.use_disk = false}).evaluate(g.resolve(dir / "out"));
  EXPECT_EQ(number(r, "l"), 1.0);
  EXPECT_EQ(number(r, "d"), 2.0);
}

TEST(EnumParam, AnUnknownChoiceIsAOneLineGraphErrorNamingNodeAndParam) {
  TempDir dir;
  auto d = graph_errors([&] {
    load(graph_doc({{"tone", {{"type", "test.shade"}, {"params", {{"shade", "drak"}}}}}}), dir.path())
        .resolve(dir / "out");
  });
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].node, "tone");
  EXPECT_EQ(d[0].param, "shade");
  // Written out by hand from the diagnostic's format: file, node, param, pointer, message.
  EXPECT_EQ(d[0].format(),
            "test.json: node 'tone' param 'shade' (/nodes/tone/params/shade): expected one of light, dark, "
            "got \"drak\" (did you mean 'dark'?)");
}

TEST(EnumParam, AChoiceTheComputeTableLacksIsAnErrorNotADefault) {
  TempDir dir;
  auto g = load(graph_doc({{"tone", {{"type", "test.shade_light_only"}, {"params", {{"shade", "dark"}}}}}}),
                dir.path());
  auto rg = g.resolve(dir / "out");  // "dark" is one of the spec's choices
  try {
    Evaluator({.use_disk = false}).evaluate(rg);
    FAIL() << "expected a ComputeError";
  } catch (const texgraph::ComputeError& e) {
    EXPECT_EQ(e.node(), "tone");
    EXPECT_EQ(e.param(), "shade");
    EXPECT_NE(std::string(e.what()).find("unknown choice 'dark'"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

}  // namespace
