#pragma once
// Evaluating a resolved graph: plan from the requested outputs, reuse cached values, run the rest
// on oneTBB (independent branches concurrently), and report what happened.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "texgraph/cache_options.h"
#include "texgraph/graph.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

// Set from any thread (or a signal handler) to stop an evaluation; it ends within about a second.
class CancelToken {
 public:
  void cancel() { flag_.store(true, std::memory_order_relaxed); }
  void reset() { flag_.store(false, std::memory_order_relaxed); }
  bool cancelled() const { return flag_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> flag_{false};
};

struct NodeStats {
  std::string id, type;
  double seconds = 0;  // compute or load time in this evaluation
  // false = cache hit (in memory, on disk, or not needed because downstream was a hit)
  bool computed = false;
  // "computed", "memory", "disk", "skipped", or "shared": computed meanwhile by a concurrent evaluation
  // on the same Evaluator, which this one waited for
  std::string source;
  size_t bytes = 0;
  std::string summary;
};

// A result that is probably not what the user meant (zero contacts, frames past the animation), said by
// a node through ComputeContext::warn. The run still succeeds.
struct Warning {
  std::string node, type, message;  // node id, node type, one line
};

struct EvalResult {
  std::map<std::string, std::map<std::string, ValuePtr>> values;  // output node id -> port -> value
  std::map<std::string, std::string> main_port;  // output node id -> its first declared output port
  std::vector<NodeStats> nodes;  // every node the requested outputs depend on, in topological order
  double total_seconds = 0;
  // Every warning of the nodes this evaluation needed, in topological order, each once; a node served
  // from the cache replays the warnings it and everything upstream of it gave when computed.
  std::vector<Warning> warnings;
  size_t computed_count() const;
  // The value on `port` of an output node; with no port, on the node's first declared output.
  ValuePtr value(const std::string& node, const std::string& port = "") const;
};

// What happened to one node during an evaluation (EvalOptions::on_node). Every node the requested outputs
// need gets one Finished event; a computed or shared node gets a Started event before it (a shared node's
// once this evaluation waits for the concurrent one).
struct NodeEvent {
  enum class Kind { Started, Finished };
  Kind kind = Kind::Started;
  std::string node, type;  // node id and type
  double seconds = 0;      // Finished: compute or load time
  bool computed = false;   // Finished: computed in this evaluation (false: a cache hit)
  std::string source;      // Finished: "computed", "memory", "disk" or "shared" (see NodeStats)
};

struct EvalOptions {
  int threads = 0;  // 0 = all cores
  // Callbacks and their threads. By default `progress` and `on_node` are called on the thread that runs
  // the node: a oneTBB worker thread, or the thread that called evaluate(); independent nodes run
  // concurrently, so the callbacks must be thread-safe. Cache hits are reported from the thread that called
  // evaluate(). With callbacks_on_calling_thread, every call happens on the thread that called evaluate(),
  // one at a time, in the order the events happened (progress coalesced to the latest fraction of each
  // node); the evaluation then runs on a helper thread while that thread delivers them.
  std::function<void(const std::string& node, double fraction)> progress{};
  std::function<void(const NodeEvent& event)> on_node{};
  bool callbacks_on_calling_thread = false;
  const CancelToken* cancel = nullptr;
  int64_t max_image_pixels = int64_t(1) << 28;  // ceiling checked before allocation (256 Mpixel)
  bool dry_run = false;                         // plan only: stats say what would be a hit
  // Ceiling on what one node may allocate for its working set, checked by nodes before they allocate
  // (they refuse with a NodeError naming the params that drive the size). 0: default_max_memory().
  uint64_t max_memory_bytes = 0;
};

// A running evaluate_async(): a future for its result that can also cancel it.
class PendingEvaluation {
 public:
  PendingEvaluation(PendingEvaluation&&) noexcept;
  PendingEvaluation& operator=(PendingEvaluation&&) noexcept;
  // Cancels and waits if the result was not taken: the evaluation never outlives its handle.
  ~PendingEvaluation();
  // Waits for the result; throws what evaluate() throws (CancelledError after cancel()). Once only.
  EvalResult get();
  bool ready() const;
  bool wait_for(std::chrono::milliseconds timeout) const;  // true when the result is ready
  // Asks the evaluation to stop (it ends within about a second); get() then throws CancelledError,
  // unless it had already finished.
  void cancel();

 private:
  friend class Evaluator;
  struct State;  // the token and the future (evaluate_async.cpp): <future> stays out of this header
  explicit PendingEvaluation(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// Three quarters of physical memory (or of the cgroup's limit, when lower).
uint64_t default_max_memory();

class Cache;

// Owns the in-process cache; evaluations through one Evaluator share it (thread-safe). Concurrent
// evaluations (threads or evaluate_async) also share work in flight: a node that another evaluation is
// computing under the same cache key is waited for, not computed again (its stats and events say
// "shared"). Cancelling one evaluation leaves the others whole (a waiter then computes the node itself);
// a node's failure is the failure of every evaluation waiting for it.
class Evaluator {
 public:
  explicit Evaluator(CacheOptions cache = {});
  ~Evaluator();
  Evaluator(const Evaluator&) = delete;
  Evaluator& operator=(const Evaluator&) = delete;

  // Throws ComputeError (a node failed) or CancelledError.
  EvalResult evaluate(const ResolvedGraph& graph, const EvalOptions& options = {});
  // Starts evaluate() on a thread of its own and returns at once. The evaluation has its own CancelToken
  // (options.cancel must be null) and copies the graph; the Evaluator must outlive it. Throws
  // std::invalid_argument for options.cancel or callbacks_on_calling_thread (nobody waits to deliver).
  PendingEvaluation evaluate_async(ResolvedGraph graph, EvalOptions options = {});

  Cache& cache();
  static std::filesystem::path default_cache_dir() { return texgraph::default_cache_dir(); }

 private:
  struct Impl;  // the cache and the work in flight (evaluator.cpp): the class can grow without an ABI break
  std::unique_ptr<Impl> impl_;
};

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
