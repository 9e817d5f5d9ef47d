// A 1,000-node chain of trivial nodes: what the scheduler itself costs per node. Targets (issue 2):
// cold evaluation under 5 ms, fully cached evaluation (same Evaluator, nothing changed) under 1 ms.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "texgraph/json.h"
#include "texgraph/texgraph.h"

namespace {

using texgraph::json;

std::string chain_text(int n) {
  json nodes = json::object();
  for (int i = 0; i < n; ++i) {
    std::string id = "n";
    id.append(std::to_string(i));
    json node = {{"type", "math.add"}, {"params", {{"offset", 1}}}};
    if (i > 0) {
      std::string prev = "n";
      prev.append(std::to_string(i - 1));
      node["inputs"] = {{"values", {prev}}};
    }
    nodes[id] = node;
  }
  return json{{"texgraph", 1}, {"nodes", nodes}}.dump();
}

const std::filesystem::path& out_dir() {
  static const auto p = std::filesystem::temp_directory_path() / "texgraph-bench-framework-out";
  return p;
}

void BM_ChainLoad(benchmark::State& state) {
  std::string text = chain_text(int(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(texgraph::Graph::load_string(text, out_dir()));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_ChainResolve(benchmark::State& state) {
  auto g = texgraph::Graph::load_string(chain_text(int(state.range(0))), out_dir());
  for (auto _ : state) benchmark::DoNotOptimize(g.resolve(out_dir()));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// A fresh Evaluator each time, disk cache off: every node computes.
void BM_ChainEvaluateCold(benchmark::State& state) {
  int n = int(state.range(0));
  auto rg = texgraph::Graph::load_string(chain_text(n), out_dir()).resolve(out_dir());
  texgraph::EvalOptions opt;
  opt.threads = int(state.range(1));
  for (auto _ : state) {
    texgraph::CacheOptions c;
    c.use_disk = false;
    texgraph::Evaluator ev(c);
    auto r = ev.evaluate(rg, opt);
    if (r.computed_count() != size_t(n)) state.SkipWithError("not every node computed");
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * n);
}

// The same Evaluator again with nothing changed: the output is a memory hit.
void BM_ChainEvaluateCached(benchmark::State& state) {
  int n = int(state.range(0));
  auto rg = texgraph::Graph::load_string(chain_text(n), out_dir()).resolve(out_dir());
  texgraph::EvalOptions opt;
  opt.threads = int(state.range(1));
  texgraph::CacheOptions c;
  c.use_disk = false;
  texgraph::Evaluator ev(c);
  ev.evaluate(rg, opt);
  for (auto _ : state) {
    auto r = ev.evaluate(rg, opt);
    if (r.computed_count() != 0) state.SkipWithError("something was recomputed");
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * n);
}

BENCHMARK(BM_ChainLoad)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChainResolve)->Arg(1000)->Unit(benchmark::kMillisecond);
// Second argument: --threads (0 = all cores).
BENCHMARK(BM_ChainEvaluateCold)->Args({1000, 0})->Args({1000, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChainEvaluateCached)->Args({1000, 0})->Args({1000, 1})->Unit(benchmark::kMillisecond);

}  // namespace
