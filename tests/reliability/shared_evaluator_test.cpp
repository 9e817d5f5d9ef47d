// One Evaluator shared by several threads, all evaluating the same resolved graphs at once: every
// result is exact, and the disk cache they filled serves a fresh Evaluator with the same values.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "test_support.h"
#include "texgraph/cache.h"
#include "texgraph/json.h"

namespace {

using namespace reltest;
using texgraph::json;

// Variant v: k = v; s1..s5 sleep 2 ms and add i, so s5 = v + 15 and s3 = v + 6;
// sum = s5 + k + s3 = 3v + 21; img is 48x40x2 filled with v; grad holds its texel UVs.
json graph_for(double v) {
  json nodes = {{"k", {{"type", "const.number"}, {"params", {{"value", v}}}}}};
  for (int i = 1; i <= 5; ++i)
    nodes["s" + std::to_string(i)] = {{"type", "util.sleep"},
                                      {"inputs", {{"in", i == 1 ? "k" : "s" + std::to_string(i - 1)}}},
                                      {"params", {{"ms", 2}, {"add", i}}}};
  nodes["sum"] = {{"type", "math.add"}, {"inputs", {{"values", {"s5", "k", "s3"}}}}};
  nodes["img"] = {{"type", "util.image"},
                  {"params", {{"width", 48}, {"height", 40}, {"channels", 2}, {"value", v}}}};
  nodes["grad"] = {{"type", "util.gradient"}, {"params", {{"resolution", {32, 16}}, {"channels", 2}}}};
  return {{"texgraph", 1}, {"nodes", nodes}, {"outputs", {"sum", "img", "grad"}}};
}

// Checks one result against the hand-derived values; returns "" or what is wrong.
std::string check(const texgraph::EvalResult& r, double v) {
  auto sum = std::dynamic_pointer_cast<const texgraph::Number>(r.value("sum"));
  if (!sum || sum->value != 3 * v + 21) return "sum is wrong";
  auto img = std::dynamic_pointer_cast<const texgraph::Image>(r.value("img"));
  if (!img || img->first().width != 48 || img->first().height != 40 || img->first().channels != 2)
    return "img shape";
  for (float p : img->first().pixels)
    if (p != float(v)) return "img pixel";
  auto grad = std::dynamic_pointer_cast<const texgraph::Image>(r.value("grad"));
  if (!grad) return "grad missing";
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x)
      if (grad->first().at(x, y, 0) != float((x + 0.5) / 32) ||
          grad->first().at(x, y, 1) != float(1.0 - (y + 0.5) / 16))
        return "grad texel";
  return "";
}

void hammer(texgraph::Evaluator& evaluator, const std::vector<texgraph::ResolvedGraph>& graphs,
            const std::vector<double>& values, int threads, int iterations,
            std::vector<std::string>& problems) {
  std::vector<std::thread> pool;
  std::vector<std::string> found(static_cast<size_t>(threads));
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int it = 0; it < iterations && found[size_t(t)].empty(); ++it) {
        size_t g = size_t(t + it) % graphs.size();
        texgraph::EvalOptions opt;
        opt.threads = 2;
        try {
          found[size_t(t)] = check(evaluator.evaluate(graphs[g], opt), values[g]);
        } catch (const std::exception& e) {
          found[size_t(t)] = e.what();
        }
      }
    });
  for (auto& th : pool) th.join();
  for (auto& f : found)
    if (!f.empty()) problems.push_back(f);
}

TEST(SharedEvaluator, ThreadsEvaluatingTheSameGraphsGetExactResults) {
  TempDir dir;
  std::vector<double> values = {0.25, 1.5, -3, 7};
  std::vector<texgraph::ResolvedGraph> graphs;
  for (double v : values) graphs.push_back(load(graph_for(v), dir.path()).resolve(dir / "out"));
  texgraph::CacheOptions cache;
  cache.disk_dir = dir / "cache";
  {
    texgraph::Evaluator shared(cache);
    std::vector<std::string> problems;
    hammer(shared, graphs, values, 8, 12, problems);
    EXPECT_TRUE(problems.empty()) << problems.front();
  }
  // The disk level they filled concurrently serves a new Evaluator: every entry loads, values exact,
  // and nothing that is disk-cached is computed again.
  texgraph::Evaluator fresh(cache);
  for (size_t g = 0; g < graphs.size(); ++g) {
    auto r = fresh.evaluate(graphs[g]);
    EXPECT_EQ(check(r, values[g]), "");
    for (auto& n : r.nodes) {
      if (n.type == "util.sleep" || n.type == "util.image" || n.type == "util.gradient") {
        EXPECT_FALSE(n.computed) << n.id << " was recomputed";
      }
    }
  }
}

TEST(SharedEvaluator, TinyMemoryBudgetEvictsWhileThreadsRead) {
  // A budget smaller than two images: entries are evicted while other threads look them up.
  TempDir dir;
  std::vector<double> values = {1, 2, 3};
  std::vector<texgraph::ResolvedGraph> graphs;
  for (double v : values) graphs.push_back(load(graph_for(v), dir.path()).resolve(dir / "out"));
  texgraph::CacheOptions cache;
  cache.use_disk = false;
  cache.memory_budget_bytes = 20000;  // one 48x40x2 float image is 15,360 bytes
  texgraph::Evaluator shared(cache);
  std::vector<std::string> problems;
  hammer(shared, graphs, values, 6, 10, problems);
  EXPECT_TRUE(problems.empty()) << problems.front();
  EXPECT_LE(shared.cache().memory_bytes(), 20000u);
}

}  // namespace
