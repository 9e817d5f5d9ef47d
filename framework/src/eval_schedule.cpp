// The nodes left to compute, as a dependency-counted task graph on oneTBB. Kernels may use TBB inside
// their node: they run in the same arena, so --threads bounds everything and nothing oversubscribes.
#include <fmt/format.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <chrono>
#include <functional>
#include <mutex>

#include "eval_nodes.h"
#include "in_flight.h"
#include "logger.h"
#include "node_compute.h"
#include "texgraph/registry.h"
#include "warning_list.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

// Values (and the warnings that go with them) into the memory cache, as the node's policy allows.
void store_in_memory(const EvalNode& n, Cache& cache) {
  const NodeSpec& spec = n.node->type->spec;
  if (spec.cache == CachePolicy::None) return;
  for (size_t p = 0; p < spec.outputs.size(); ++p)
    cache.memory_put(n.port_keys[p], n.values.at(spec.outputs[p].name));
  if (!n.warnings.empty()) {
    auto list = std::make_shared<WarningList>();
    list->warnings = n.warnings;
    cache.memory_put(warnings_key(n.key), list);
  }
}

// The same onto the disk cache, for nodes whose policy is Disk (held back while the cache defers them).
void store_on_disk(const EvalNode& n, Cache& cache) {
  const NodeSpec& spec = n.node->type->spec;
  if (spec.cache != CachePolicy::Disk) return;
  for (size_t p = 0; p < spec.outputs.size(); ++p)
    cache.disk_store_later(n.port_keys[p], n.values.at(spec.outputs[p].name));
  if (!n.warnings.empty()) {
    auto list = std::make_shared<WarningList>();
    list->warnings = n.warnings;
    cache.disk_store_later(warnings_key(n.key), list);
  }
}

// A node's failure, as graphrun prints it.
ComputeError compute_error(const ResolvedGraph& g, const EvalNode& n) {
  const std::string& id = n.node->id;
  const std::string& type = n.node->type->spec.type;
  try {
    throw;
  } catch (const NodeError& e) {
    return ComputeError(id, e.param(), format_node_error(g, id, e.param(), e.what()));
  } catch (const std::bad_alloc&) {
    // Nodes estimate what they allocate against --max-memory first; this is what slipped past.
    return ComputeError(
        id, "",
        format_node_error(g, id, "",
                          fmt::format("{} ran out of memory (an allocation was refused by the "
                                      "system); lower the params that size its work, or free memory",
                                      type)));
  } catch (const std::exception& e) {
    return ComputeError(id, "", format_node_error(g, id, "", fmt::format("{} failed: {}", type, e.what())));
  } catch (...) {  // `throw 42;` in a host's node: reported, never std::terminate
    return ComputeError(
        id, "",
        format_node_error(g, id, "",
                          fmt::format("{} failed: it threw something that is not a std::exception", type)));
  }
}

// Values of a node that a concurrent evaluation computed and cached after this one planned it, with
// the warnings cached beside them; false if any port is missing. A file-writing node is always computed
// (its hit depends on its files, which plan() checks).
bool take_from_memory(EvalNode& n, Cache& cache) {
  const NodeSpec& spec = n.node->type->spec;
  if (spec.cache == CachePolicy::None || spec.writes_files) return false;
  std::map<std::string, ValuePtr> values;
  for (size_t p = 0; p < spec.outputs.size(); ++p) {
    ValuePtr v = cache.memory_get(n.port_keys[p]);
    if (!v) return false;
    values[spec.outputs[p].name] = std::move(v);
  }
  n.values = std::move(values);
  if (auto list = std::dynamic_pointer_cast<const WarningList>(cache.memory_get(warnings_key(n.key))))
    n.warnings = list->warnings;
  return true;
}

// A shared node's warnings as this evaluation's: the owner's graph may name the node differently.
std::vector<Warning> as_own(std::vector<Warning> warnings, const EvalNode& n) {
  for (auto& w : warnings) {
    w.node = n.node->id;
    w.type = n.node->type->spec.type;
  }
  return warnings;
}

// How one scheduled node ended in this evaluation.
enum class Ran { Done, Stopped, Failed };

// Runs one node: computes it, or, when a concurrent evaluation of the same Evaluator is computing the
// same key, waits for that result. The owner's cancellation hands the work over (the loop claims it
// again); the owner's failure is this node's failure.
Ran run_node(EvalNode& n, const EvalNodes& nodes, EvalRun& run, std::exception_ptr& error) {
  const NodeSpec& spec = n.node->type->spec;
  const EvalOptions& opt = run.options;
  bool started = false;
  auto start = [&] {
    if (opt.on_node && !started) opt.on_node({NodeEvent::Kind::Started, n.node->id, spec.type, 0, false, ""});
    started = true;
  };
  const auto t = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(); };
  using Work = InFlightTable::Work;
  for (;;) {
    InFlightTable::Claim claim = run.in_flight.claim(n.key);
    if (!claim.owner) {
      start();  // after joining: a Started event means this evaluation waits for the running work
      Work::Result r = claim.work->wait([&] { return run.cancel_requested(); });
      if (r.outcome == Work::Outcome::Running) return Ran::Stopped;
      if (r.outcome == Work::Outcome::Abandoned) continue;
      if (r.outcome == Work::Outcome::Failed) {
        error = r.error;
        return Ran::Failed;
      }
      n.values = std::move(r.values);
      for (size_t d : n.deps) append_new(n.warnings, nodes[d].warnings);
      append_new(n.warnings, as_own(std::move(r.warnings), n));
      n.seconds = elapsed();
      n.state = NodeState::Shared;
      return Ran::Done;
    }
    if (take_from_memory(n, run.cache)) {
      run.in_flight.finish(n.key, claim.work, {Work::Outcome::Abandoned, {}, {}, nullptr});
      n.seconds = elapsed();
      n.state = NodeState::InMemory;
      return Ran::Done;
    }
    start();
    try {
      std::vector<Warning> own;
      // Isolated: while a kernel waits for its own parallel work, this thread runs none of the other
      // nodes' tasks, so it never waits on a concurrent evaluation from inside another node's compute.
      n.values = tbb::this_task_arena::isolate([&] { return compute_node(n, nodes, run, own); });
      n.seconds = elapsed();
      n.state = NodeState::Computed;
      for (size_t d : n.deps) append_new(n.warnings, nodes[d].warnings);
      append_new(n.warnings, own);
      for (auto& w : own) logger().debug("{} ({}) warned: {}", w.node, w.type, w.message);
      store_in_memory(n, run.cache);
      run.in_flight.finish(n.key, claim.work, {Work::Outcome::Done, n.values, std::move(own), nullptr});
      return Ran::Done;
    } catch (const CancelledError&) {
      run.in_flight.finish(n.key, claim.work, {Work::Outcome::Abandoned, {}, {}, nullptr});
      return Ran::Stopped;
    } catch (...) {
      error = std::current_exception();
      run.in_flight.finish(n.key, claim.work, {Work::Outcome::Failed, {}, {}, error});
      return Ran::Failed;
    }
  }
}

}  // namespace

void compute_planned(EvalNodes& nodes, EvalRun& run, tbb::task_arena& arena) {
  std::vector<size_t> roots;
  for (size_t i = 0; i < nodes.size(); ++i) {
    EvalNode& n = nodes[i];
    if (n.state != NodeState::ToCompute) continue;
    int deps = 0;
    for (size_t d : n.deps) deps += nodes[d].state == NodeState::ToCompute;
    n.pending = deps;
    if (deps == 0) roots.push_back(i);
  }
  if (roots.empty()) return;  // a fully cached run needs no worker at all
  std::mutex error_mutex;
  std::exception_ptr first_error;
  tbb::task_group tg;
  std::function<void(size_t)> compute = [&](size_t i) {
    EvalNode& n = nodes[i];
    if (run.cancel_requested()) return;
    std::exception_ptr error;
    const Ran ran = run_node(n, nodes, run, error);
    if (ran != Ran::Done) {
      if (ran == Ran::Failed) {
        std::lock_guard lock(error_mutex);
        if (!first_error) {
          try {
            std::rethrow_exception(error);
          } catch (...) {
            first_error = std::make_exception_ptr(compute_error(run.graph, n));
          }
        }
      }
      run.abort = true;
      return;
    }
    if (run.options.on_node) {
      const bool computed = n.state == NodeState::Computed;
      const char* source = computed ? "computed" : n.state == NodeState::Shared ? "shared" : "memory";
      run.options.on_node(
          {NodeEvent::Kind::Finished, n.node->id, n.node->type->spec.type, n.seconds, computed, source});
    }
    for (size_t c : n.consumers) {
      EvalNode& consumer = nodes[c];
      if (consumer.state == NodeState::ToCompute && --consumer.pending == 0)
        tg.run([&compute, c] { compute(c); });
    }
    // After the consumers are on their way: writing a map to the disk cache and syncing it (tens of
    // milliseconds on a busy disk) is then off the path to the outputs.
    if (n.state != NodeState::Computed) return;
    try {
      store_on_disk(n, run.cache);
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!first_error) first_error = std::make_exception_ptr(compute_error(run.graph, n));
      run.abort = true;
    }
  };
  arena.execute([&] {
    for (size_t r : roots) tg.run([&compute, r] { compute(r); });
    tg.wait();
  });
  if (first_error) std::rethrow_exception(first_error);
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
