// Errors reach the host as exceptions carrying the messages graphrun prints, naming the node.
#include <gtest/gtest.h>

#include "api_support.h"
#include "texgraph/texgraph.h"

namespace {

using namespace texgraph;
using namespace api_test;

std::string graphrun() { return TEXGRAPH_GRAPHRUN; }

TEST(ApiErrors, UnknownNodeTypeNamesTheNode) {
  TempDir tmp;
  try {
    Graph::load_string(R"({"texgraph": 1, "nodes": {"nap": {"type": "util.slep"}}})", tmp.path())
        .resolve(tmp.path() / "out");
    FAIL() << "an unknown node type was accepted";
  } catch (const GraphError& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("node 'nap'"), std::string::npos) << m;
    EXPECT_NE(m.find("util.sleep"), std::string::npos) << "no did-you-mean: " << m;
  }
}

TEST(ApiErrors, MalformedJsonIsAGraphError) {
  EXPECT_THROW(Graph::load_string(R"({"texgraph": 1, "nodes": {)", "."), GraphError);
}

TEST(ApiErrors, GraphErrorHasGraphrunsMessages) {
  TempDir tmp;
  const auto file = tmp.path() / "bad.json";
  write_text(file, R"({"texgraph": 1, "nodes": {
    "nap":  {"type": "util.sleep", "params": {"ms": -5}},
    "blur": {"type": "filter.bxo"}}})");
  std::vector<std::string> expected;
  try {
    Graph::load_file(file).resolve(tmp.path() / "out");
    FAIL() << "the bad graph was accepted";
  } catch (const GraphError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u) << e.what();
    for (auto& l : lines(e.what())) expected.push_back("graphrun: error: " + l);
    EXPECT_EQ(lines(e.what()).size(), 2u);
  }
  RunResult r =
      run(graphrun() + " --no-cache --out '" + (tmp.path() / "out").string() + "' '" + file.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.output), expected);
}

TEST(ApiErrors, ComputeErrorHasGraphrunsMessage) {
  TempDir tmp;
  const auto file = tmp.path() / "fails.json";
  write_text(file, R"({"texgraph": 1, "nodes": {
    "one":  {"type": "const.number", "params": {"value": 1}},
    "oops": {"type": "util.fail", "inputs": {"in": "one"}, "params": {"message": "no luck today"}}}})");
  Evaluator ev(memory_only());
  std::string message;
  try {
    ev.evaluate(Graph::load_file(file).resolve(tmp.path() / "out"));
    FAIL() << "util.fail did not fail";
  } catch (const ComputeError& e) {
    EXPECT_EQ(e.node(), "oops");
    message = e.what();
    EXPECT_NE(message.find("node 'oops'"), std::string::npos) << message;
    EXPECT_NE(message.find("no luck today"), std::string::npos) << message;
  }
  RunResult r = run(graphrun() + " -q --no-cache --out '" + (tmp.path() / "out").string() + "' '" +
                    file.string() + "'");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(lines(r.output), std::vector<std::string>{"graphrun: error: " + message});
}

}  // namespace
