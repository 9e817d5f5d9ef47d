// The threads callbacks run on, as evaluate.h documents them: by default the node's thread; with
// callbacks_on_calling_thread every call on the caller's. And evaluate_async's cancellable future.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <set>
#include <thread>

#include "api_support.h"
#include "texgraph/texgraph.h"

namespace {

using namespace texgraph;
using namespace api_test;

// Two independent branches that take a while and report progress, joined by a sum.
constexpr const char* kBranches = R"({"texgraph": 1, "nodes": {
    "a":   {"type": "util.sleep", "params": {"ms": 150, "add": 1}},
    "b":   {"type": "util.sleep", "params": {"ms": 150, "add": 2}},
    "sum": {"type": "math.add", "inputs": {"values": ["a", "b"]}}}})";

struct Recorded {
  std::mutex m;
  std::vector<std::thread::id> threads;
  std::vector<std::string> events;  // "started a", "finished a computed", "progress a"

  void note(const std::string& what) {
    std::lock_guard lock(m);
    threads.push_back(std::this_thread::get_id());
    events.push_back(what);
  }
  void attach(EvalOptions& opt) {
    opt.progress = [this](const std::string& node, double) { note("progress " + node); };
    opt.on_node = [this](const NodeEvent& e) {
      note(e.kind == NodeEvent::Kind::Started ? "started " + e.node : "finished " + e.node + " " + e.source);
      if (e.kind == NodeEvent::Kind::Finished && e.computed) {
        EXPECT_GT(e.seconds, 0) << e.node;
      }
    };
  }
  size_t count(const std::string& what) { return size_t(std::count(events.begin(), events.end(), what)); }
};

TEST(ApiCallbacks, OnTheCallingThreadEveryCallIsOnTheCallersThread) {
  TempDir tmp;
  ResolvedGraph g = Graph::load_string(kBranches, tmp.path()).resolve(tmp.path() / "out");
  Evaluator ev(memory_only());
  Recorded rec;
  EvalOptions opt;
  opt.threads = 2;
  opt.callbacks_on_calling_thread = true;
  rec.attach(opt);
  EvalResult r = ev.evaluate(g, opt);
  EXPECT_EQ(r.computed_count(), 3u);
  ASSERT_FALSE(rec.threads.empty());
  for (size_t i = 0; i < rec.threads.size(); ++i)
    EXPECT_EQ(rec.threads[i], std::this_thread::get_id()) << rec.events[i] << " came from another thread";
  for (const char* id : {"a", "b", "sum"}) {
    EXPECT_EQ(rec.count(std::string("started ") + id), 1u) << id;
    EXPECT_EQ(rec.count(std::string("finished ") + id + " computed"), 1u) << id;
  }
  EXPECT_GE(rec.count("progress a"), 1u);
  // Order: a node's events come between its start and finish, and sum starts after both branches finish.
  auto at = [&](const std::string& e) {
    return std::find(rec.events.begin(), rec.events.end(), e) - rec.events.begin();
  };
  EXPECT_LT(at("started a"), at("progress a"));
  EXPECT_LT(at("progress a"), at("finished a computed"));
  EXPECT_LT(at("finished a computed"), at("started sum"));
  EXPECT_LT(at("finished b computed"), at("started sum"));

  // Hits: one finished event each, from memory, also on the caller's thread.
  Recorded hits;
  rec.attach(opt);
  hits.attach(opt);
  ev.evaluate(g, opt);
  EXPECT_EQ(hits.count("finished sum memory"), 1u);
  EXPECT_EQ(hits.count("started sum"), 0u);
  for (auto& t : hits.threads) EXPECT_EQ(t, std::this_thread::get_id());
}

TEST(ApiCallbacks, ByDefaultANodesEventsComeFromTheThreadThatRunsIt) {
  TempDir tmp;
  ResolvedGraph g = Graph::load_string(kBranches, tmp.path()).resolve(tmp.path() / "out");
  Evaluator ev(memory_only());
  Recorded rec;
  EvalOptions opt;
  opt.threads = 2;
  rec.attach(opt);
  ev.evaluate(g, opt);
  // Each node's started, progress and finished calls share one thread (the one that ran it).
  std::map<std::string, std::set<std::thread::id>> by_node;
  for (size_t i = 0; i < rec.events.size(); ++i) {
    const std::string& e = rec.events[i];
    const std::string node = e.substr(e.find(' ') + 1, e.find(' ', e.find(' ') + 1) - e.find(' ') - 1);
    by_node[node].insert(rec.threads[i]);
  }
  for (const char* id : {"a", "b", "sum"}) EXPECT_EQ(by_node[id].size(), 1u) << id;
  std::set<std::thread::id> all(rec.threads.begin(), rec.threads.end());
  std::cout << "callbacks came from " << all.size() << " thread(s), "
            << (all.count(std::this_thread::get_id()) ? "including" : "not including") << " the caller's\n";
}

TEST(ApiCallbacks, EvaluateAsyncReturnsAFutureThatCanBeCancelled) {
  TempDir tmp;
  Graph graph = Graph::load_string(R"({"texgraph": 1, "nodes": {
      "long": {"type": "util.sleep", "params": {"ms": 60000}}}})",
                                   tmp.path());
  Evaluator ev(memory_only());
  PendingEvaluation pending = ev.evaluate_async(graph.resolve(tmp.path() / "out"));
  EXPECT_FALSE(pending.wait_for(std::chrono::milliseconds(200))) << "a 60 s node finished at once";
  const auto t = std::chrono::steady_clock::now();
  pending.cancel();
  EXPECT_THROW(pending.get(), CancelledError);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(), 1.0);

  graph.set("long.ms", 0);
  graph.set("long.add", 5);
  PendingEvaluation quick = ev.evaluate_async(graph.resolve(tmp.path() / "out"));
  EvalResult r = quick.get();
  EXPECT_EQ(std::dynamic_pointer_cast<const Number>(r.value("long"))->value, 5.0);

  CancelToken own;
  EvalOptions with_token;
  with_token.cancel = &own;
  EXPECT_THROW(ev.evaluate_async(graph.resolve(tmp.path() / "out"), with_token), std::invalid_argument);
}

TEST(ApiCallbacks, AHandleLeftUnreadCancelsItsEvaluation) {
  TempDir tmp;
  Graph graph = Graph::load_string(R"({"texgraph": 1, "nodes": {
      "long": {"type": "util.sleep", "params": {"ms": 60000}}}})",
                                   tmp.path());
  Evaluator ev(memory_only());
  const auto t = std::chrono::steady_clock::now();
  {
    PendingEvaluation pending = ev.evaluate_async(graph.resolve(tmp.path() / "out"));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(), 2.0);
}

}  // namespace
