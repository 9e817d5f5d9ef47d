#pragma once
// What one evaluation works on: the nodes the requested outputs need, in topological order, each with
// its cache key and its state, and the pieces of Evaluator::evaluate that move them from state to state:
//   collect_needed_nodes -> compute_keys -> plan -> load_disk_hits -> compute_planned -> collect_result.
#include <tbb/task_arena.h>

#include <atomic>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "texgraph/cache.h"
#include "texgraph/evaluate.h"
#include "texgraph/hash.h"

TEXGRAPH_BEGIN_NAMESPACE

class InFlightTable;

// Where a node's values come from in this evaluation. plan() sets Unneeded, InMemory, OnDisk,
// LoadedFromDisk (a file-writing node's hit, read while planning) or ToCompute; loading turns OnDisk
// into LoadedFromDisk, computing turns ToCompute into Computed, or into Shared (a concurrent evaluation
// computed the same key meanwhile and handed its values over: see in_flight.h) or InMemory (it had
// cached them before this node's turn came).
enum class NodeState { Unneeded, InMemory, OnDisk, LoadedFromDisk, ToCompute, Computed, Shared };

inline bool is_cache_hit(NodeState s) {
  return s == NodeState::InMemory || s == NodeState::OnDisk || s == NodeState::LoadedFromDisk;
}
// Computed in this evaluation, or about to be: what makes a node's sources needed.
inline bool is_computing(NodeState s) { return s == NodeState::ToCompute || s == NodeState::Computed; }

// Per-node lists point into the flat arrays of EvalNodes: a 1,000-node run makes a handful of
// allocations, not several per node (they dominated the time of a fully cached run).
struct EvalNode {
  const ResolvedNode* node = nullptr;
  Hash128 key;
  const Hash128* port_keys = nullptr;  // per output port, spec order
  NodeState state = NodeState::Unneeded;
  std::map<std::string, ValuePtr> values;
  std::span<const size_t> consumers;  // indices of needed nodes that read this one
  std::span<const size_t> deps;       // indices of needed nodes this one reads (each once)
  const size_t* sources = nullptr;    // index of every source, port by port in node->inputs order
  bool is_output = false;
  std::atomic<int> pending{0};  // sources still computing, while scheduled
  double seconds = 0;           // compute or load time
  // This node's warnings and those of everything upstream (from its compute or from the cache).
  std::vector<Warning> warnings;
};

struct EvalNodes {
  std::unique_ptr<EvalNode[]> storage;
  std::vector<EvalNode*> list;  // topological order
  // Flat arrays sized up front, so the pointers and spans into them stay valid.
  std::vector<size_t> sources, deps, consumers;
  std::vector<Hash128> port_keys;
  size_t size() const { return list.size(); }
  EvalNode& operator[](size_t i) const { return *list[i]; }
};

// What every piece of one evaluation shares.
struct EvalRun {
  const ResolvedGraph& graph;
  const EvalOptions& options;
  Cache& cache;
  InFlightTable& in_flight;        // the Evaluator's: work being computed by any of its evaluations
  std::atomic<bool> abort{false};  // a node failed or was cancelled: start nothing more
  bool cancel_requested() const {
    return abort.load(std::memory_order_relaxed) || (options.cancel && options.cancel->cancelled());
  }
};

// The nodes the graph's outputs depend on, in topological order, with their sources, dependencies and
// consumers (eval_nodes.cpp).
EvalNodes collect_needed_nodes(const ResolvedGraph& graph);
// Every node's key and port keys (eval_keys.cpp; how a key is made is in cache_key.h).
void compute_keys(EvalNodes& nodes);
// Outputs first: a node is loaded or computed only if an output or a computed consumer needs it
// (eval_plan.cpp). Nodes already Computed keep their values.
void plan(EvalNodes& nodes, Cache& cache);
// Loads the OnDisk nodes in parallel. Returns false if an entry was missing or corrupt (it is deleted):
// the plan must be made again (eval_load.cpp).
bool load_disk_hits(EvalNodes& nodes, Cache& cache, tbb::task_arena& arena);
// A hit's warnings were cached beside its values (only when there were any).
void load_cached_warnings(EvalNodes& nodes, Cache& cache);
// --dry-run: the checks nodes make against their inputs (eval_dry_run.cpp).
void run_dry_run_checks(EvalNodes& nodes, EvalRun& run);
// Computes the ToCompute nodes as a dependency-counted task graph; throws the first node's failure as
// ComputeError (eval_schedule.cpp).
void compute_planned(EvalNodes& nodes, EvalRun& run, tbb::task_arena& arena);
// Stats, warnings and the output nodes' values, materialized (eval_result.cpp).
EvalResult collect_result(EvalNodes& nodes, EvalRun& run);

std::string format_node_error(const ResolvedGraph& g, const std::string& node, const std::string& param,
                              const std::string& msg);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
