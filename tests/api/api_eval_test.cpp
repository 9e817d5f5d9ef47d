// Evaluating in memory through the public API: values come back without files being written, and
// evaluating again after a change recomputes only what the change reaches.
#include <gtest/gtest.h>

#include <mutex>

#include "api_support.h"
#include "host_nodes.h"
#include "texgraph/texgraph.h"

namespace {

using namespace texgraph;
using namespace api_test;

// A gradient image beside a number that a file-writing node writes.
constexpr const char* kImageAndWriter = R"({
  "texgraph": 1,
  "nodes": {
    "grad":  { "type": "util.gradient", "params": { "resolution": [5, 3], "channels": 4 } },
    "n":     { "type": "const.number", "params": { "value": 2.5 } },
    "write": { "type": "apitest.write_text", "inputs": { "in": "n" }, "params": { "path": "n.txt" } }
  }
})";

TEST(ApiEval, ImageInMemoryWithoutWritingFiles) {
  register_host_nodes();
  TempDir tmp;
  const auto out = tmp.path() / "out";
  Graph g = Graph::load_string(kImageAndWriter, tmp.path());
  g.set_outputs({"grad"});
  Evaluator ev(memory_only());
  EvalResult r = ev.evaluate(g.resolve(out));

  auto image = std::dynamic_pointer_cast<const Image>(r.value("grad"));
  ASSERT_TRUE(image);
  ASSERT_EQ(image->tiles.size(), 1u);
  EXPECT_EQ(image->tiles[0].udim, 1001);
  EXPECT_EQ(image->role, ImageRole::Data);
  const ImageBuffer& b = image->first();
  ASSERT_EQ(b.width, 5);
  ASSERT_EQ(b.height, 3);
  ASSERT_EQ(b.channels, 4);
  // util.gradient's documented content: u and v of the texel centre (V up), an index ramp, 1.
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      EXPECT_FLOAT_EQ(b.at(x, y, 0), (x + 0.5f) / 5.f);
      EXPECT_FLOAT_EQ(b.at(x, y, 1), 1.f - (y + 0.5f) / 3.f);
      EXPECT_FLOAT_EQ(b.at(x, y, 2), float(y * 5 + x) / 15.f);
      EXPECT_EQ(b.at(x, y, 3), 1.f);
    }
  std::vector<std::string> evaluated;
  for (auto& n : r.nodes) evaluated.push_back(n.id);
  EXPECT_EQ(evaluated, std::vector<std::string>{"grad"});
  EXPECT_FALSE(std::filesystem::exists(out)) << "an in-memory evaluation created the out folder";
  EXPECT_EQ(count_files(tmp.path()), 0u);

  // The control: with the writer among the outputs, the same graph does write.
  Graph all = Graph::load_string(kImageAndWriter, tmp.path());
  ev.evaluate(all.resolve(out));
  EXPECT_EQ(read_text(out / "n.txt"), "2.5\n");
}

// a, b -> sum -> total; `other` stands apart. `gain` drives b.
constexpr const char* kChain = R"({
  "texgraph": 1,
  "parameters": { "gain": { "default": 2, "bind": ["b.value"], "doc": "the second term" } },
  "nodes": {
    "a":     { "type": "const.number", "params": { "value": 1 } },
    "b":     { "type": "const.number" },
    "sum":   { "type": "math.add", "inputs": { "values": ["a", "b"] } },
    "total": { "type": "math.add", "inputs": { "values": ["sum"] }, "params": { "offset": 10 } },
    "other": { "type": "const.number", "params": { "value": 7 } }
  },
  "outputs": ["total", "other"]
})";

double number(const EvalResult& r, const std::string& node) {
  auto n = std::dynamic_pointer_cast<const Number>(r.value(node));
  return n ? n->value : -1e300;
}

TEST(ApiEval, ParametersAreListedAndSet) {
  TempDir tmp;
  Graph g = Graph::load_string(kChain, tmp.path());
  ASSERT_EQ(g.parameters().size(), 1u);
  const GraphParameter& gain = g.parameters().at("gain");
  EXPECT_EQ(gain.default_value, 2);
  EXPECT_EQ(gain.bind, std::vector<std::string>{"b.value"});
  EXPECT_EQ(gain.doc, "the second term");
  EXPECT_EQ(g.nodes().at("sum").type, "math.add");

  g.set("gain", 4);
  EXPECT_EQ(g.parameters().at("gain").value, 4);
  g.set("total.offset", 100);  // any node param
  Evaluator ev(memory_only());
  EvalResult r = ev.evaluate(g.resolve(tmp.path() / "out"));
  EXPECT_EQ(number(r, "total"), 1 + 4 + 100);

  try {
    g.set("gian", 1);
    FAIL() << "an unknown parameter was accepted";
  } catch (const GraphError& e) {
    EXPECT_NE(std::string(e.what()).find("gain"), std::string::npos) << e.what();
  }
}

TEST(ApiEval, ChangingAParamRecomputesOnlyWhatItReaches) {
  TempDir tmp;
  Graph g = Graph::load_string(kChain, tmp.path());
  Evaluator ev(memory_only());
  EvalResult first = ev.evaluate(g.resolve(tmp.path() / "out"));
  EXPECT_EQ(computed_ids(first), (std::vector<std::string>{"a", "b", "other", "sum", "total"}));
  EXPECT_EQ(number(first, "total"), 1 + 2 + 10);

  EvalResult again = ev.evaluate(g.resolve(tmp.path() / "out"));
  EXPECT_EQ(again.computed_count(), 0u);
  EXPECT_EQ(number(again, "total"), 13);

  g.set("gain", 5);
  EvalResult changed = ev.evaluate(g.resolve(tmp.path() / "out"));
  EXPECT_EQ(computed_ids(changed), (std::vector<std::string>{"b", "sum", "total"}));
  EXPECT_EQ(number(changed, "total"), 1 + 5 + 10);
  EXPECT_EQ(number(changed, "other"), 7);

  g.set("a.value", 3);  // a node param, not an exposed parameter
  EvalResult changed_a = ev.evaluate(g.resolve(tmp.path() / "out"));
  EXPECT_EQ(computed_ids(changed_a), (std::vector<std::string>{"a", "sum", "total"}));
  EXPECT_EQ(number(changed_a, "total"), 3 + 5 + 10);

  // Back to an earlier state: still in the cache.
  g.set("gain", 2);
  g.set("a.value", 1);
  EvalResult back = ev.evaluate(g.resolve(tmp.path() / "out"));
  EXPECT_EQ(back.computed_count(), 0u);
  EXPECT_EQ(number(back, "total"), 13);
}

TEST(ApiEval, ProgressNamesTheNodeWithFractionsInOrder) {
  TempDir tmp;
  Graph g = Graph::load_string(
      R"({"texgraph": 1, "nodes": {"wait": {"type": "util.sleep", "params": {"ms": 120}}}})", tmp.path());
  std::mutex m;
  std::vector<std::pair<std::string, double>> calls;
  EvalOptions opt;
  opt.progress = [&](const std::string& node, double f) {
    std::lock_guard lock(m);
    calls.emplace_back(node, f);
  };
  Evaluator ev(memory_only());
  ev.evaluate(g.resolve(tmp.path() / "out"), opt);
  ASSERT_GE(calls.size(), 3u) << "a 120 ms node that reports every 5 ms reported too rarely";
  for (size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(calls[i].first, "wait");
    EXPECT_GE(calls[i].second, 0.0);
    if (i) {
      EXPECT_GE(calls[i].second, calls[i - 1].second);
    }
  }
  EXPECT_GT(calls.back().second, 0.5);
}

}  // namespace
