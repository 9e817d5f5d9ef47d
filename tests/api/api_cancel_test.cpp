// Cancelling from another thread: the evaluation stops within a second and throws CancelledError,
// whether the running node is a built-in or the host's own; the evaluator stays usable.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>

#include "api_support.h"
#include "host_nodes.h"
#include "texgraph/texgraph.h"

namespace {

using namespace texgraph;
using namespace api_test;
using Clock = std::chrono::steady_clock;

// Starts evaluating, cancels from this thread after 200 ms, returns seconds from cancel() to the
// evaluation's end; `outcome` says how it ended.
double cancel_after_start(Evaluator& ev, const ResolvedGraph& g, std::string& outcome) {
  CancelToken token;
  EvalOptions opt;
  opt.cancel = &token;
  auto run = std::async(std::launch::async, [&] {
    try {
      ev.evaluate(g, opt);
      return std::string("finished");
    } catch (const CancelledError&) {
      return std::string("cancelled");
    } catch (const std::exception& e) {
      return std::string("error: ") + e.what();
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(run.wait_for(std::chrono::seconds(0)), std::future_status::timeout) << "ended before the cancel";
  auto t = Clock::now();
  token.cancel();
  outcome = run.get();
  return std::chrono::duration<double>(Clock::now() - t).count();
}

TEST(ApiCancel, BuiltInNodeStopsWithinASecond) {
  TempDir tmp;
  Graph g = Graph::load_string(R"({"texgraph": 1, "nodes": {
      "first":  {"type": "util.sleep", "params": {"ms": 60000}},
      "second": {"type": "util.sleep", "inputs": {"in": "first"}, "params": {"ms": 60000}}}})",
                               tmp.path());
  Evaluator ev(memory_only());
  std::string outcome;
  double seconds = cancel_after_start(ev, g.resolve(tmp.path() / "out"), outcome);
  EXPECT_EQ(outcome, "cancelled");
  EXPECT_LT(seconds, 1.0);

  // The evaluator is still usable.
  g.set("first.ms", 0);
  g.set("second.ms", 0);
  EXPECT_EQ(ev.evaluate(g.resolve(tmp.path() / "out")).computed_count(), 2u);
}

TEST(ApiCancel, HostNodeStopsWithinASecond) {
  register_host_nodes();
  TempDir tmp;
  Graph g = Graph::load_string(R"({"texgraph": 1, "nodes": {"spin": {"type": "apitest.spin"}}})", tmp.path());
  Evaluator ev(memory_only());
  std::string outcome;
  double seconds = cancel_after_start(ev, g.resolve(tmp.path() / "out"), outcome);
  EXPECT_EQ(outcome, "cancelled");
  EXPECT_LT(seconds, 1.0);
}

TEST(ApiCancel, AlreadyCancelledTokenComputesNothing) {
  TempDir tmp;
  Graph g = Graph::load_string(
      R"({"texgraph": 1, "nodes": {"wait": {"type": "util.sleep", "params": {"ms": 5000}}}})", tmp.path());
  Evaluator ev(memory_only());
  CancelToken token;
  token.cancel();
  EvalOptions opt;
  opt.cancel = &token;
  auto t = Clock::now();
  EXPECT_THROW(ev.evaluate(g.resolve(tmp.path() / "out"), opt), CancelledError);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t).count(), 1.0);
}

}  // namespace
