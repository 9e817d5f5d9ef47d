// Deep and wide graphs: 10,000 nodes load, validate (the cycle check is iterative) and evaluate
// without recursion deep enough to overflow a stack.
#include <gtest/gtest.h>

#include "support.h"
#include "texgraph/json.h"

namespace {

using namespace tgtest;
constexpr int kNodes = 10000;

// n0 -> n1 -> ... -> n9999 of math.add with offset 1: the last one is 10,000.
json chain(bool closed_into_a_cycle = false) {
  json nodes = json::object();
  for (int i = 0; i < kNodes; ++i) {
    json n = {{"type", "math.add"}, {"params", {{"offset", 1}}}};
    if (i > 0) n["inputs"] = {{"values", {id("n", i - 1)}}};
    nodes[id("n", i)] = n;
  }
  if (closed_into_a_cycle) nodes["n0"]["inputs"] = {{"values", {id("n", kNodes - 1)}}};
  return graph_doc(nodes, {id("n", kNodes - 1)});
}

TEST(DeepGraph, TenThousandNodeChainEvaluates) {
  TempDir dir;
  auto rg = load(chain(), dir.path()).resolve(dir / "out");
  EXPECT_EQ(rg.topo_order.size(), size_t(kNodes));
  EXPECT_EQ(rg.topo_order.front(), "n0");
  EXPECT_EQ(rg.topo_order.back(), "n9999");
  texgraph::Evaluator ev({.use_disk = false});
  auto r = ev.evaluate(rg, {.threads = 2});
  EXPECT_EQ(number(r, "n9999"), double(kNodes));
  EXPECT_EQ(r.computed_count(), size_t(kNodes));
  EXPECT_EQ(ev.evaluate(rg).computed_count(), 0u);
}

TEST(DeepGraph, TenThousandNodeCycleIsFound) {
  TempDir dir;
  try {
    load(chain(true), dir.path()).resolve(dir / "out");
    FAIL() << "expected a GraphError";
  } catch (const texgraph::GraphError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const std::string& m = e.diagnostics()[0].message;
    EXPECT_EQ(m.rfind("cycle: ", 0), 0u);
    // The path closes on itself; a long one is shortened so the line stays readable.
    std::string path = m.substr(7, m.find(" (a node") - 7);
    EXPECT_EQ(path.substr(0, path.find(' ')), path.substr(path.rfind(' ') + 1)) << path;
    EXPECT_LT(m.size(), 1000u);
  }
}

TEST(DeepGraph, TenThousandNodeChainThroughGraphrun) {
  TempDir dir;
  json doc = chain();
  doc["nodes"]["w"] = {
      {"type", "util.write_number"}, {"inputs", {{"in", "n9999"}}}, {"params", {{"path", "n.txt"}}}};
  doc["outputs"] = {"w"};
  write_text(dir / "deep.json", doc.dump());
  auto r = graphrun({(dir / "deep.json").string(), "--out", (dir / "out").string(), "--no-cache", "-q"},
                    dir.path());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_text(dir / "out" / "n.txt"), "10000\n");
}

TEST(WideGraph, TenThousandSourcesIntoOneNode) {
  TempDir dir;
  json nodes = json::object();
  json sources = json::array();
  for (int i = 0; i < kNodes; ++i) {
    nodes[id("c", i)] = {{"type", "const.number"}, {"params", {{"value", i}}}};
    sources.push_back(id("c", i));
  }
  nodes["sum"] = {{"type", "math.add"}, {"inputs", {{"values", sources}}}};
  auto rg = load(graph_doc(nodes, {"sum"}), dir.path()).resolve(dir / "out");
  texgraph::Evaluator ev({.use_disk = false});
  // 0 + 1 + ... + 9999 = 9999 * 10000 / 2, exact in a double.
  EXPECT_EQ(number(ev.evaluate(rg, {.threads = 2}), "sum"), 49995000.0);
}

TEST(WideGraph, TenThousandIndependentOutputs) {
  TempDir dir;
  json nodes = json::object();
  nodes["root"] = {{"type", "const.number"}, {"params", {{"value", 2}}}};
  std::vector<std::string> outputs;
  for (int i = 0; i < kNodes; ++i) {
    nodes[id("a", i)] = {
        {"type", "math.add"}, {"inputs", {{"values", {"root"}}}}, {"params", {{"offset", i}}}};
    outputs.push_back(id("a", i));
  }
  auto rg = load(graph_doc(nodes, outputs), dir.path()).resolve(dir / "out");
  texgraph::Evaluator ev({.use_disk = false});
  auto r = ev.evaluate(rg, {.threads = 2});
  ASSERT_EQ(r.values.size(), size_t(kNodes));
  for (int i = 0; i < kNodes; i += 997) EXPECT_EQ(number(r, id("a", i)), 2.0 + i);
}

}  // namespace
