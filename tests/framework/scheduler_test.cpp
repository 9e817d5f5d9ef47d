// The scheduler: it runs only what the requested outputs need, each node after its inputs,
// independent branches at once, the same results for any thread count, and it stops on request.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <mutex>
#include <random>
#include <thread>

#include "support.h"
#include "texgraph/json.h"

namespace {

using namespace tgtest;
using Clock = std::chrono::steady_clock;
using texgraph::ComputeContext;
using texgraph::EvalOptions;
using texgraph::Evaluator;
using texgraph::NodeSpec;
using texgraph::ParamType;

// test.record: sleeps `ms`, outputs 1 + the sum of its inputs, and logs when it ran.
struct NodeRun {
  std::string id;
  Clock::time_point start, end;
};
std::mutex g_log_mutex;
std::vector<NodeRun> g_log;

NodeSpec record_spec() {
  return {
      .type = "test.record",
      .doc = "Test node: sleeps, outputs 1 + sum of inputs, logs its start and end.",
      .inputs = {{.name = "in", .type = "number", .doc = "numbers", .required = false, .multi = true}},
      .outputs = {{.name = "out", .type = "number", .doc = "1 + sum"}},
      .params = {{.name = "ms",
                  .type = ParamType::Int,
                  .default_value = 0,
                  .doc = "sleep",
                  .min = 0.0,
                  .max = 10000.0}},
      .cache = texgraph::CachePolicy::None,
  };
}
void record_compute(ComputeContext& ctx) {
  NodeRun r{ctx.node_id(), Clock::now(), {}};
  std::this_thread::sleep_for(std::chrono::milliseconds(ctx.params().get_int("ms")));
  double sum = 1;
  for (auto& v : ctx.inputs("in")) sum += std::dynamic_pointer_cast<const texgraph::Number>(v)->value;
  ctx.set_output("out", std::make_shared<texgraph::Number>(sum));
  r.end = Clock::now();
  std::lock_guard lock(g_log_mutex);
  g_log.push_back(r);
}
TEXGRAPH_REGISTER_NODE(record_spec(), record_compute);

// test.throw: fails with an exception that is not a NodeError (a bug in a node).
NodeSpec throw_spec() {
  return {
      .type = "test.throw",
      .doc = "Test node: throws std::runtime_error.",
      .outputs = {{.name = "out", .type = "number", .doc = "never"}},
      .cache = texgraph::CachePolicy::None,
  };
}
TEXGRAPH_REGISTER_NODE(throw_spec(),
                       [](ComputeContext&) { throw std::runtime_error("vector index out of range"); });

double seconds_of(const std::function<void()>& fn) {
  auto t = Clock::now();
  fn();
  return std::chrono::duration<double>(Clock::now() - t).count();
}

TEST(Scheduler, EvaluatesOnlyWhatOutputsNeed) {
  TempDir dir;
  // `broken` would fail, `idle` would take 5 s: neither feeds the output.
  auto g = load(
      graph_doc(
          {{"a", {{"type", "util.sleep"}, {"params", {{"ms", 0}, {"add", 1}}}}},
           {"b", {{"type", "util.sleep"}, {"inputs", {{"in", "a"}}}, {"params", {{"ms", 0}, {"add", 2}}}}},
           {"broken", {{"type", "util.fail"}, {"inputs", {{"in", "a"}}}}},
           {"idle", {{"type", "util.sleep"}, {"params", {{"ms", 5000}}}}}},
          {"b"}),
      dir.path());
  Evaluator ev({.use_disk = false});
  texgraph::EvalResult r;
  double s = seconds_of([&] { r = ev.evaluate(g.resolve(dir / "out"), {}); });
  EXPECT_EQ(number(r, "b"), 3.0);
  EXPECT_LT(s, 2.0);
  std::vector<std::string> ids;
  for (auto& n : r.nodes) ids.push_back(n.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"a", "b"}));  // topological order, nothing else
  EXPECT_EQ(r.values.size(), 1u);
  EXPECT_TRUE(r.values.count("b"));
}

TEST(Scheduler, RequestedOutputsReplaceTheGraphsOutputs) {
  TempDir dir;
  auto g = load(graph_doc({{"a", {{"type", "util.sleep"}, {"params", {{"ms", 0}, {"add", 1}}}}},
                           {"broken", {{"type", "util.fail"}, {"inputs", {{"in", "a"}}}}}}),
                dir.path());
  Evaluator ev({.use_disk = false});
  EXPECT_THROW(ev.evaluate(g.resolve(dir / "out")), texgraph::ComputeError);
  g.set_outputs({"a"});
  auto r = ev.evaluate(g.resolve(dir / "out"));
  EXPECT_EQ(number(r, "a"), 1.0);
  EXPECT_EQ(stats_of(r, "broken"), nullptr);
  EXPECT_THROW(g.set_outputs({"nope"}), texgraph::GraphError);
}

TEST(Scheduler, NodeRunsAfterItsInputs) {
  TempDir dir;
  // Two chains that meet, and a fan-out: a -> {b, c}, b -> d, c -> d, d -> e, f -> e.
  json nodes = {{"a", {{"type", "test.record"}, {"params", {{"ms", 30}}}}},
                {"b", {{"type", "test.record"}, {"inputs", {{"in", {"a"}}}}, {"params", {{"ms", 10}}}}},
                {"c", {{"type", "test.record"}, {"inputs", {{"in", {"a"}}}}, {"params", {{"ms", 40}}}}},
                {"d", {{"type", "test.record"}, {"inputs", {{"in", {"b", "c"}}}}, {"params", {{"ms", 10}}}}},
                {"f", {{"type", "test.record"}, {"params", {{"ms", 60}}}}},
                {"e", {{"type", "test.record"}, {"inputs", {{"in", {"d", "f"}}}}}}};
  std::vector<std::pair<std::string, std::string>> edges{{"a", "b"}, {"a", "c"}, {"b", "d"},
                                                         {"c", "d"}, {"d", "e"}, {"f", "e"}};
  for (int threads : {1, 2}) {
    {
      std::lock_guard lock(g_log_mutex);
      g_log.clear();
    }
    Evaluator ev({.use_disk = false});
    auto r =
        ev.evaluate(load(graph_doc(nodes, {"e"}), dir.path()).resolve(dir / "out"), {.threads = threads});
    // By hand: a=1, b=c=2, d=5, f=1, e=7.
    EXPECT_EQ(number(r, "e"), 7.0);
    std::map<std::string, NodeRun> runs;
    for (auto& run : g_log) runs[run.id] = run;
    ASSERT_EQ(runs.size(), 6u);
    EXPECT_EQ(g_log.size(), 6u) << "each node runs once";
    for (auto& [from, to] : edges)
      EXPECT_LE(runs[from].end, runs[to].start) << from << " must finish before " << to << " starts";
  }
}

// Two independent 400 ms branches joined by a sum.
json two_branches() {
  return graph_doc({{"a", {{"type", "util.sleep"}, {"params", {{"ms", 400}, {"add", 1}}}}},
                    {"b", {{"type", "util.sleep"}, {"params", {{"ms", 400}, {"add", 2}}}}},
                    {"sum", {{"type", "math.add"}, {"inputs", {{"values", {"a", "b"}}}}}}},
                   {"sum"});
}

TEST(Scheduler, IndependentBranchesRunConcurrently) {
  TempDir dir;
  auto rg = load(two_branches(), dir.path()).resolve(dir / "out");
  double parallel = 0, serial = 0;
  {
    Evaluator ev({.use_disk = false});
    parallel = seconds_of([&] { EXPECT_EQ(number(ev.evaluate(rg, {.threads = 2}), "sum"), 3.0); });
  }
  {
    Evaluator ev({.use_disk = false});
    serial = seconds_of([&] { EXPECT_EQ(number(ev.evaluate(rg, {.threads = 1}), "sum"), 3.0); });
  }
  // One branch is 0.4 s: two threads take about that, one thread about twice.
  EXPECT_LT(parallel, 1.5 * 0.4) << "parallel " << parallel << " s";
  EXPECT_GE(serial, 2 * 0.4 * 0.98) << "serial " << serial << " s";
}

// A reproducible random DAG of math.add nodes; the reference sum is computed here by plain recursion.
struct RandomDag {
  json nodes = json::object();
  std::map<std::string, double> expected;
  std::vector<std::string> outputs;
};
RandomDag random_dag(int n, unsigned seed) {
  RandomDag d;
  std::mt19937 rng(seed);
  std::vector<std::string> ids;
  std::set<std::string> consumed;
  for (int i = 0; i < n; ++i) {
    std::string name = id("n", i);
    double offset = double(std::uniform_int_distribution<int>(-1000, 1000)(rng)) / 7.0;
    json srcs = json::array();
    double sum = offset;
    if (i > 0) {
      int k = std::uniform_int_distribution<int>(0, std::min(i, 4))(rng);
      for (int j = 0; j < k; ++j) {
        const std::string& src = ids[size_t(std::uniform_int_distribution<int>(0, i - 1)(rng))];
        srcs.push_back(src);
        sum += d.expected[src];
        consumed.insert(src);
      }
    }
    d.nodes[name] = {{"type", "math.add"}, {"params", {{"offset", offset}}}};
    if (!srcs.empty()) d.nodes[name]["inputs"] = {{"values", srcs}};
    d.expected[name] = sum;
    ids.push_back(name);
  }
  for (auto& id : ids)
    if (!consumed.count(id)) d.outputs.push_back(id);
  return d;
}

TEST(Scheduler, SameResultsForAnyThreadCount) {
  TempDir dir;
  RandomDag dag = random_dag(300, 12345);
  auto rg = load(graph_doc(dag.nodes, dag.outputs), dir.path()).resolve(dir / "out");
  std::map<std::string, double> by_threads[2];
  for (int t : {1, 2}) {
    Evaluator ev({.use_disk = false});
    auto r = ev.evaluate(rg, {.threads = t});
    for (auto& o : dag.outputs) by_threads[t - 1][o] = number(r, o);
  }
  ASSERT_EQ(by_threads[0].size(), dag.outputs.size());
  for (auto& o : dag.outputs) {
    // Bit-identical across thread counts, and equal to the reference (same additions in the same order).
    EXPECT_EQ(std::memcmp(&by_threads[0][o], &by_threads[1][o], sizeof(double)), 0) << o;
    EXPECT_EQ(by_threads[0][o], dag.expected[o]) << o;
  }
}

TEST(Scheduler, CancelFromAnotherThreadStopsWithinASecond) {
  TempDir dir;
  auto rg =
      load(graph_doc(
               {{"long", {{"type", "util.sleep"}, {"params", {{"ms", 20000}}}}},
                {"after", {{"type", "util.sleep"}, {"inputs", {{"in", "long"}}}, {"params", {{"ms", 0}}}}}}),
           dir.path())
          .resolve(dir / "out");
  Evaluator ev({.use_disk = false});
  texgraph::CancelToken token;
  Clock::time_point cancelled_at;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancelled_at = Clock::now();
    token.cancel();
  });
  bool threw = false;
  try {
    ev.evaluate(rg, {.threads = 2, .cancel = &token});
  } catch (const texgraph::CancelledError&) {
    threw = true;
  }
  auto stopped_at = Clock::now();
  canceller.join();
  EXPECT_TRUE(threw);
  EXPECT_LT(std::chrono::duration<double>(stopped_at - cancelled_at).count(), 1.0);
}

TEST(Scheduler, CancelledBeforeStartComputesNothing) {
  TempDir dir;
  auto rg = load(graph_doc({{"a", {{"type", "util.sleep"}, {"params", {{"ms", 2000}}}}}}), dir.path())
                .resolve(dir / "out");
  Evaluator ev({.use_disk = false});
  texgraph::CancelToken token;
  token.cancel();
  double s = seconds_of([&] { EXPECT_THROW(ev.evaluate(rg, {.cancel = &token}), texgraph::CancelledError); });
  EXPECT_LT(s, 1.0);
}

TEST(Scheduler, NodeErrorGivesComputeErrorNamingTheNode) {
  TempDir dir;
  auto rg =
      load(graph_doc(
               {{"a", {{"type", "util.sleep"}, {"params", {{"ms", 0}}}}},
                {"boom",
                 {{"type", "util.fail"}, {"inputs", {{"in", "a"}}}, {"params", {{"message", "kaput"}}}}}}),
           dir.path())
          .resolve(dir / "out");
  Evaluator ev({.use_disk = false});
  try {
    ev.evaluate(rg);
    FAIL() << "expected a ComputeError";
  } catch (const texgraph::ComputeError& e) {
    EXPECT_EQ(e.node(), "boom");
    EXPECT_EQ(e.param(), "message");
    EXPECT_EQ(std::string(e.what()), "test.json: node 'boom' param 'message': kaput");
  }
  // The upstream node finished before the failure and stays cached.
  auto g = load(graph_doc({{"a", {{"type", "util.sleep"}, {"params", {{"ms", 0}}}}}}), dir.path());
  auto r = ev.evaluate(g.resolve(dir / "out"));
  EXPECT_EQ(r.computed_count(), 0u);
}

TEST(Scheduler, UnexpectedExceptionGivesComputeErrorNamingTheNode) {
  TempDir dir;
  auto rg = load(graph_doc({{"buggy", {{"type", "test.throw"}}}}), dir.path()).resolve(dir / "out");
  Evaluator ev({.use_disk = false});
  try {
    ev.evaluate(rg);
    FAIL() << "expected a ComputeError";
  } catch (const texgraph::ComputeError& e) {
    EXPECT_EQ(e.node(), "buggy");
    std::string what = e.what();
    EXPECT_NE(what.find("node 'buggy'"), std::string::npos) << what;
    EXPECT_NE(what.find("test.throw failed: vector index out of range"), std::string::npos) << what;
  }
}

TEST(Scheduler, FailureStopsTheRunQuickly) {
  TempDir dir;
  // The failure comes first; the slow sibling must not hold the error for its whole 20 s.
  auto rg = load(graph_doc({{"slow", {{"type", "util.sleep"}, {"params", {{"ms", 20000}}}}},
                            {"boom", {{"type", "util.fail"}}}}),
                 dir.path())
                .resolve(dir / "out");
  Evaluator ev({.use_disk = false});
  double s = seconds_of([&] { EXPECT_THROW(ev.evaluate(rg, {.threads = 2}), texgraph::ComputeError); });
  EXPECT_LT(s, 2.0);
}

TEST(Scheduler, DryRunComputesNothing) {
  TempDir dir;
  auto rg = load(graph_doc({{"a", {{"type", "util.sleep"}, {"params", {{"ms", 5000}}}}},
                            {"b", {{"type", "util.sleep"}, {"inputs", {{"in", "a"}}}}}}),
                 dir.path())
                .resolve(dir / "out");
  Evaluator ev({.use_disk = false});
  texgraph::EvalResult r;
  double s = seconds_of([&] { r = ev.evaluate(rg, {.dry_run = true}); });
  EXPECT_LT(s, 1.0);
  EXPECT_TRUE(r.values.empty());
  ASSERT_EQ(r.nodes.size(), 2u);
  for (auto& n : r.nodes) EXPECT_EQ(n.source, "would compute") << n.id;
}

TEST(Scheduler, ProgressReachesTheCallback) {
  TempDir dir;
  auto rg = load(graph_doc({{"a", {{"type", "util.sleep"}, {"params", {{"ms", 60}}}}}}), dir.path())
                .resolve(dir / "out");
  Evaluator ev({.use_disk = false});
  std::mutex m;
  std::vector<double> seen;
  EvalOptions opt;
  opt.progress = [&](const std::string& node, double f) {
    std::lock_guard lock(m);
    if (node == "a") seen.push_back(f);
  };
  ev.evaluate(rg, opt);
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
}

}  // namespace
