// A node type defined by the host application, registered at run time, used from graph JSON like a
// built-in one: documented, validated, cached, and its errors reported like a built-in's.
#include <gtest/gtest.h>

#include "api_support.h"
#include "host_nodes.h"
#include "texgraph/texgraph.h"

namespace {

using namespace texgraph;
using namespace api_test;

constexpr const char* kScaled = R"({
  "texgraph": 1,
  "parameters": { "factor": { "default": 3, "bind": ["scale.factor"] } },
  "nodes": {
    "grad":  { "type": "util.gradient", "params": { "resolution": [4, 2], "channels": 1 } },
    "scale": { "type": "apitest.scale", "inputs": { "image": "grad" } }
  }
})";

TEST(ApiHostNode, IsListedAndDocumentedLikeABuiltIn) {
  register_host_nodes();
  const NodeType* t = find_node_type("apitest.scale");
  ASSERT_NE(t, nullptr);
  bool listed = false;
  for (auto* n : all_node_types()) listed |= n == t;
  EXPECT_TRUE(listed);
  EXPECT_NE(describe_node_type(*t).find("factor"), std::string::npos);
  EXPECT_NE(graph_json_schema().dump().find("apitest.scale"), std::string::npos);
}

TEST(ApiHostNode, ComputesFromJsonAndRecomputesAlone) {
  register_host_nodes();
  TempDir tmp;
  Graph g = Graph::load_string(kScaled, tmp.path());
  Evaluator ev(memory_only());
  const int calls_before = scale_compute_calls();
  EvalResult r = ev.evaluate(g.resolve(tmp.path() / "out"));
  auto image = std::dynamic_pointer_cast<const Image>(r.value("scale"));
  ASSERT_TRUE(image);
  const ImageBuffer& b = image->first();
  ASSERT_EQ(b.width, 4);
  ASSERT_EQ(b.height, 2);
  for (int x = 0; x < 4; ++x) EXPECT_FLOAT_EQ(b.at(x, 1, 0), 3.f * (x + 0.5f) / 4.f);
  EXPECT_EQ(scale_compute_calls() - calls_before, 1);

  g.set("factor", 0.5);
  EvalResult again = ev.evaluate(g.resolve(tmp.path() / "out"));
  EXPECT_EQ(computed_ids(again), std::vector<std::string>{"scale"}) << "the gradient should be a cache hit";
  EXPECT_EQ(scale_compute_calls() - calls_before, 2);
  auto half = std::dynamic_pointer_cast<const Image>(again.value("scale"));
  EXPECT_FLOAT_EQ(half->first().at(3, 0, 0), 0.5f * 3.5f / 4.f);
}

TEST(ApiHostNode, ParamsAreValidatedAgainstItsSpec) {
  register_host_nodes();
  TempDir tmp;
  Graph g = Graph::load_string(kScaled, tmp.path());
  g.set("factor", -1);  // below the declared minimum
  try {
    g.resolve(tmp.path() / "out");
    FAIL() << "a value below the declared minimum was accepted";
  } catch (const GraphError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].node, "scale");
    EXPECT_EQ(e.diagnostics()[0].param, "factor");
  }
}

TEST(ApiHostNode, ItsNodeErrorNamesNodeAndParam) {
  register_host_nodes();
  TempDir tmp;
  Graph g = Graph::load_string(kScaled, tmp.path(), "scaled.json");
  g.set("scale.fail", true);
  Evaluator ev(memory_only());
  try {
    ev.evaluate(g.resolve(tmp.path() / "out"));
    FAIL() << "the node's error did not reach the host";
  } catch (const ComputeError& e) {
    EXPECT_EQ(e.node(), "scale");
    EXPECT_EQ(e.param(), "factor");
    EXPECT_EQ(std::string(e.what()), "scaled.json: node 'scale' param 'factor': asked to fail");
  }
}

}  // namespace
