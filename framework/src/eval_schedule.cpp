// The nodes left to compute, as a dependency-counted task graph on oneTBB. Kernels may use TBB inside
// their node: they run in the same arena, so --threads bounds everything and nothing oversubscribes.
#include <fmt/format.h>
#include <tbb/task_group.h>

#include <chrono>
#include <functional>
#include <mutex>

#include "eval_nodes.h"
#include "logger.h"
#include "node_compute.h"
#include "texgraph/registry.h"
#include "warning_list.h"

namespace texgraph {
namespace {

// Values (and the warnings that go with them) into the cache, as the node's policy allows.
void store_in_cache(const EvalNode& n, Cache& cache) {
  const NodeSpec& spec = n.node->type->spec;
  if (spec.cache == CachePolicy::None) return;
  for (size_t p = 0; p < spec.outputs.size(); ++p) {
    const ValuePtr& v = n.values.at(spec.outputs[p].name);
    cache.memory_put(n.port_keys[p], v);
    if (spec.cache == CachePolicy::Disk) cache.disk_store(n.port_keys[p], *v);
  }
  if (!n.warnings.empty()) {
    auto list = std::make_shared<WarningList>();
    list->warnings = n.warnings;
    cache.memory_put(warnings_key(n.key), list);
    if (spec.cache == CachePolicy::Disk) cache.disk_store(warnings_key(n.key), *list);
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
    const NodeSpec& spec = n.node->type->spec;
    if (run.options.on_node)
      run.options.on_node({NodeEvent::Kind::Started, n.node->id, spec.type, 0, false, ""});
    const auto t = std::chrono::steady_clock::now();
    try {
      std::vector<Warning> own;
      n.values = compute_node(n, nodes, run, own);
      n.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
      n.state = NodeState::Computed;
      for (size_t d : n.deps) append_new(n.warnings, nodes[d].warnings);
      append_new(n.warnings, own);
      for (auto& w : own) logger().debug("{} ({}) warned: {}", w.node, w.type, w.message);
    } catch (const CancelledError&) {
      run.abort = true;
      return;
    } catch (...) {
      std::lock_guard lock(error_mutex);
      if (!first_error) first_error = std::make_exception_ptr(compute_error(run.graph, n));
      run.abort = true;
      return;
    }
    if (run.options.on_node)
      run.options.on_node({NodeEvent::Kind::Finished, n.node->id, spec.type, n.seconds, true, "computed"});
    for (size_t c : n.consumers) {
      EvalNode& consumer = nodes[c];
      if (consumer.state == NodeState::ToCompute && --consumer.pending == 0)
        tg.run([&compute, c] { compute(c); });
    }
    // After the consumers are on their way: writing a map to the disk cache and syncing it (tens of
    // milliseconds on a busy disk) is then off the path to the outputs.
    try {
      store_in_cache(n, run.cache);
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

}  // namespace texgraph
