// Concurrent evaluations on one Evaluator share work in flight: the same graph evaluated twice at once
// computes each node once. A latch inside a host node holds the first evaluation in its compute until
// the second has joined it (its Started event for that node comes after joining), so both are in
// flight together on every run; compute calls are counted inside the node functions.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "api_support.h"
#include "texgraph/texgraph.h"

namespace {

using namespace texgraph;
using namespace api_test;
using namespace std::chrono_literals;

// Holds apitest.latch's compute until released (or cancelled); counts the computes that entered.
struct Latch {
  std::mutex m;
  std::condition_variable cv;
  bool open = false;
  int entered = 0;
  std::atomic<int> downstream_calls{0};

  void reset() {
    std::lock_guard lock(m);
    open = false;
    entered = 0;
    downstream_calls = 0;
  }
  void release() {
    {
      std::lock_guard lock(m);
      open = true;
    }
    cv.notify_all();
  }
  bool wait_entered(int n) {
    std::unique_lock lock(m);
    return cv.wait_for(lock, 30s, [&] { return entered >= n; });
  }
};

Latch& latch() {
  static Latch l;
  return l;
}

void latch_compute(ComputeContext& ctx) {
  Latch& l = latch();
  {
    std::unique_lock lock(l.m);
    ++l.entered;
    l.cv.notify_all();
    while (!l.cv.wait_for(lock, 5ms, [&] { return l.open; })) ctx.check_cancelled();
  }
  if (ctx.params().get_bool("fail")) throw NodeError("fail", "asked to fail");
  ctx.set_output("out", std::make_shared<Number>(ctx.params().get_float("value")));
}

void plus_one_compute(ComputeContext& ctx) {
  ++latch().downstream_calls;
  ctx.set_output("out", std::make_shared<Number>(ctx.input_as<Number>("in")->value + 1));
}

void register_types() {
  static std::once_flag once;
  std::call_once(once, [] {
    NodeSpec s;
    s.type = "apitest.latch";
    s.doc = "Outputs `value` once the test opens its latch. Defined by the embedding tests.";
    s.outputs = {{"out", "number", "the value"}};
    s.params = {{"value", ParamType::Float, 1.0, "the number"},
                {"fail", ParamType::Bool, false, "throw a NodeError once released"}};
    s.cache = CachePolicy::Memory;
    register_node_type(s, latch_compute);
    NodeSpec p;
    p.type = "apitest.plus_one";
    p.doc = "Adds one. Defined by the embedding tests.";
    p.inputs = {{"in", "number", "a number"}};
    p.outputs = {{"out", "number", "in + 1"}};
    p.cache = CachePolicy::Memory;
    register_node_type(p, plus_one_compute);
  });
}

ResolvedGraph latch_graph(const TempDir& tmp, bool fail = false) {
  register_types();
  latch().reset();
  Graph g = Graph::load_string(R"({"texgraph": 1, "nodes": {
      "held": {"type": "apitest.latch", "params": {"value": 41}},
      "next": {"type": "apitest.plus_one", "inputs": {"in": "held"}}}})",
                               tmp.path());
  if (fail) g.set("held.fail", true);
  return g.resolve(tmp.path() / "out");
}

// Evaluation options whose on_node marks `joined` when the latch node starts.
struct JoinWatch {
  std::mutex m;
  std::condition_variable cv;
  bool joined = false;
  EvalOptions options() {
    EvalOptions o;
    o.on_node = [this](const NodeEvent& e) {
      if (e.kind != NodeEvent::Kind::Started || e.node != "held") return;
      {
        std::lock_guard lock(m);
        joined = true;
      }
      cv.notify_all();
    };
    return o;
  }
  bool wait() {
    std::unique_lock lock(m);
    return cv.wait_for(lock, 30s, [&] { return joined; });
  }
};

const NodeStats& stats(const EvalResult& r, const std::string& id) {
  for (auto& n : r.nodes)
    if (n.id == id) return n;
  throw std::runtime_error("no stats for " + id);
}

double number(const EvalResult& r) { return std::dynamic_pointer_cast<const Number>(r.value("next"))->value; }

TEST(ApiSharedWork, TwoEvaluationsOfOneGraphComputeEachNodeOnce) {
  TempDir tmp;
  ResolvedGraph g = latch_graph(tmp);
  Evaluator ev(memory_only());
  PendingEvaluation first = ev.evaluate_async(g);
  ASSERT_TRUE(latch().wait_entered(1));
  JoinWatch watch;
  PendingEvaluation second = ev.evaluate_async(g, watch.options());
  ASSERT_TRUE(watch.wait());
  latch().release();
  EvalResult a = first.get(), b = second.get();

  EXPECT_EQ(latch().entered, 1);
  EXPECT_EQ(latch().downstream_calls.load(), 1);
  EXPECT_EQ(number(a), 42);
  EXPECT_EQ(number(b), 42);
  EXPECT_EQ(stats(a, "held").source, "computed");
  EXPECT_EQ(stats(b, "held").source, "shared");
  EXPECT_FALSE(stats(b, "held").computed);
  // Both evaluations reach "next" once "held" is done, in either order: one computes it, the other
  // waits for that result or takes it from memory; it is never computed twice.
  const std::string na = stats(a, "next").source, nb = stats(b, "next").source;
  EXPECT_EQ(int(na == "computed") + int(nb == "computed"), 1) << na << " / " << nb;
  for (const std::string& s : {na, nb}) EXPECT_TRUE(s == "computed" || s == "shared" || s == "memory") << s;
}

TEST(ApiSharedWork, ThreadsCallingEvaluateShareToo) {
  TempDir tmp;
  ResolvedGraph g = latch_graph(tmp);
  Evaluator ev(memory_only());
  std::optional<EvalResult> a, b;
  std::thread first([&] { a = ev.evaluate(g); });
  ASSERT_TRUE(latch().wait_entered(1));
  JoinWatch watch;
  EvalOptions opt = watch.options();
  std::thread second([&] { b = ev.evaluate(g, opt); });
  watch.wait();
  latch().release();
  first.join();
  second.join();
  EXPECT_EQ(latch().entered, 1);
  EXPECT_EQ(number(*a), 42);
  EXPECT_EQ(number(*b), 42);
}

TEST(ApiSharedWork, CancellingTheOwnerHandsTheWorkToTheWaiter) {
  TempDir tmp;
  ResolvedGraph g = latch_graph(tmp);
  Evaluator ev(memory_only());
  PendingEvaluation first = ev.evaluate_async(g);
  ASSERT_TRUE(latch().wait_entered(1));
  JoinWatch watch;
  PendingEvaluation second = ev.evaluate_async(g, watch.options());
  ASSERT_TRUE(watch.wait());
  first.cancel();
  EXPECT_THROW(first.get(), CancelledError);
  // The waiter computes the node itself (a second entry into the latch), then finishes normally.
  ASSERT_TRUE(latch().wait_entered(2));
  latch().release();
  EvalResult b = second.get();
  EXPECT_EQ(number(b), 42);
  EXPECT_EQ(stats(b, "held").source, "computed");
  EXPECT_EQ(latch().entered, 2);
}

TEST(ApiSharedWork, CancellingTheWaiterLeavesTheOwnerWhole) {
  TempDir tmp;
  ResolvedGraph g = latch_graph(tmp);
  Evaluator ev(memory_only());
  PendingEvaluation first = ev.evaluate_async(g);
  ASSERT_TRUE(latch().wait_entered(1));
  JoinWatch watch;
  PendingEvaluation second = ev.evaluate_async(g, watch.options());
  ASSERT_TRUE(watch.wait());
  second.cancel();
  EXPECT_THROW(second.get(), CancelledError);
  latch().release();
  EvalResult a = first.get();
  EXPECT_EQ(number(a), 42);
  EXPECT_EQ(latch().entered, 1);
}

TEST(ApiSharedWork, TheOwnersFailureIsBothEvaluationsFailure) {
  TempDir tmp;
  ResolvedGraph g = latch_graph(tmp, true);
  Evaluator ev(memory_only());
  PendingEvaluation first = ev.evaluate_async(g);
  ASSERT_TRUE(latch().wait_entered(1));
  JoinWatch watch;
  PendingEvaluation second = ev.evaluate_async(g, watch.options());
  ASSERT_TRUE(watch.wait());
  latch().release();
  for (PendingEvaluation* p : {&first, &second}) {
    try {
      p->get();
      ADD_FAILURE() << "no error";
    } catch (const ComputeError& e) {
      EXPECT_EQ(e.node(), "held");
      EXPECT_NE(std::string(e.what()).find("asked to fail"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(latch().entered, 1);
  EXPECT_EQ(latch().downstream_calls.load(), 0);
}

}  // namespace
