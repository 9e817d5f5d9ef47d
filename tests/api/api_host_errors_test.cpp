// A host node's mistakes are errors where they are made, naming node and port; anything it throws is a
// node error, never std::terminate. And errors raised through the API use no command-line wording.
#include <gtest/gtest.h>

#include "api_support.h"
#include "texgraph/texgraph.h"

namespace {

using namespace texgraph;
using namespace api_test;

// A host type whose compute is `fn`, on one image input and one image output.
void register_host_type(const std::string& type, ComputeFn fn) {
  if (find_node_type(type)) return;  // gtest may repeat a test in one process
  register_node_type({.type = type,
                      .doc = "A host node of the embedding tests.",
                      .inputs = {{.name = "image", .type = "image", .doc = "image in"}},
                      .outputs = {{.name = "image", .type = "image", .doc = "image out"}}},
                     std::move(fn), {.salt = type});
}

// Evaluates grad -> `type` and returns the ComputeError's message ("" if none).
std::string error_of(const std::string& type) {
  TempDir tmp;
  Graph g = Graph::load_string(R"({"texgraph": 1, "nodes": {
      "grad": {"type": "util.gradient", "params": {"resolution": [4, 4], "channels": 1}},
      "host": {"type": ")" + type + R"(", "inputs": {"image": "grad"}}}})",
                               tmp.path(), "host.json");
  try {
    Evaluator(memory_only()).evaluate(g.resolve(tmp.path() / "out"));
  } catch (const ComputeError& e) {
    EXPECT_EQ(e.node(), "host");
    return e.what();
  }
  return "";
}

TEST(ApiHostErrors, AnUnknownInputPortIsAnErrorAtTheCall) {
  register_host_type("hosterr.input_typo", [](ComputeContext& ctx) {
    auto in = ctx.input("imagee");
    ctx.set_output("image", in);
  });
  EXPECT_EQ(error_of("hosterr.input_typo"),
            "host.json: node 'host': hosterr.input_typo has no input port 'imagee' (did you mean 'image'?); "
            "inputs: image");
}

TEST(ApiHostErrors, AnUnknownOutputPortIsAnErrorAtTheCall) {
  register_host_type("hosterr.output_typo",
                     [](ComputeContext& ctx) { ctx.set_output("imag", ctx.input("image")); });
  EXPECT_EQ(error_of("hosterr.output_typo"),
            "host.json: node 'host': hosterr.output_typo has no output port 'imag' (did you mean 'image'?); "
            "outputs: image");
}

TEST(ApiHostErrors, AValueOfTheWrongTypeForItsPortIsAnErrorAtTheCall) {
  register_host_type("hosterr.wrong_type",
                     [](ComputeContext& ctx) { ctx.set_output("image", std::make_shared<Number>(1.0)); });
  EXPECT_EQ(error_of("hosterr.wrong_type"),
            "host.json: node 'host': hosterr.wrong_type set output port 'image' (type image) to a value of "
            "type number");
}

TEST(ApiHostErrors, AnythingThrownIsANodeError) {
  register_host_type("hosterr.throws_int", [](ComputeContext&) { throw 42; });
  EXPECT_EQ(error_of("hosterr.throws_int"),
            "host.json: node 'host': hosterr.throws_int failed: it threw something that is not a "
            "std::exception");
  // The process and the registry are fine afterwards.
  register_host_type("hosterr.fine",
                     [](ComputeContext& ctx) { ctx.set_output("image", ctx.input("image")); });
  EXPECT_EQ(error_of("hosterr.fine"), "");
}

TEST(ApiHostErrors, ValuesSetThroughTheApiAreNotBlamedOnACommandLineOption) {
  TempDir tmp;
  Graph g = Graph::load_string(R"({"texgraph": 1,
      "parameters": {"ms": {"default": 1, "bind": ["wait.ms"], "min": 0}},
      "nodes": {"wait": {"type": "util.sleep"}}})",
                               tmp.path(), "wait.json");
  auto message_of = [&](auto&& f) {
    try {
      f();
    } catch (const GraphError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string unknown = message_of([&] { g.set("msec", 2); });
  EXPECT_EQ(unknown.find("--set"), std::string::npos) << unknown;
  EXPECT_EQ(unknown.rfind("wait.json: param 'msec': 'msec' is not a parameter of wait.json", 0), 0u)
      << unknown;
  g.set("ms", -5);
  const std::string range = message_of([&] { g.resolve(tmp.path() / "out"); });
  EXPECT_EQ(range.find("--set"), std::string::npos) << range;
  EXPECT_NE(range.find("wait.json: param 'ms'"), std::string::npos) << range;
  g.set("ms", 1);
  g.set("wait.ms", "soon");
  const std::string type = message_of([&] { g.resolve(tmp.path() / "out"); });
  EXPECT_EQ(type.find("--set"), std::string::npos) << type;
  EXPECT_NE(type.find("wait.json: node 'wait' param 'ms'"), std::string::npos) << type;
  // graphrun's --set keeps its own wording.
  g.set_assignment("wait.ms=\"soon\"");
  const std::string cli = message_of([&] { g.resolve(tmp.path() / "out"); });
  EXPECT_EQ(cli.rfind("--set: node 'wait' param 'ms'", 0), 0u) << cli;
}

}  // namespace
