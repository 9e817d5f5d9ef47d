// Evaluator::evaluate: the pieces of eval_nodes.h in order. A corrupt disk
// entry found while loading is deleted and the plan made again (what loaded is
// in memory by then).
#include <tbb/task_arena.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "eval_nodes.h"
#include "evaluate_async.h"
#include "in_flight.h"
#include "texgraph/cache.h"
#include "texgraph/evaluate.h"
#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

// The Finished event of every node served from the cache, before anything computes.
void report_cache_hits(const EvalNodes& nodes, const EvalOptions& opt) {
  for (const EvalNode* n : nodes.list)
    if (n->state == NodeState::InMemory || n->state == NodeState::LoadedFromDisk)
      opt.on_node({NodeEvent::Kind::Finished, n->node->id, n->node->type->spec.type, n->seconds, false,
                   n->state == NodeState::InMemory ? "memory" : "disk"});
}

}  // namespace

size_t EvalResult::computed_count() const {
  size_t n = 0;
  for (auto& s : nodes) n += s.computed;
  return n;
}

ValuePtr EvalResult::value(const std::string& node, const std::string& port) const {
  auto it = values.find(node);
  if (it == values.end() || it->second.empty()) return nullptr;
  const std::string* want = &port;
  if (port.empty()) {
    auto m = main_port.find(node);
    if (m == main_port.end()) return it->second.begin()->second;
    want = &m->second;
  }
  auto p = it->second.find(*want);
  return p == it->second.end() ? nullptr : p->second;
}

uint64_t default_max_memory() {
  uint64_t physical = uint64_t(::sysconf(_SC_PHYS_PAGES)) * uint64_t(::sysconf(_SC_PAGE_SIZE));
  // A container's limit (cgroup v2) is what the kernel enforces, when lower.
  if (std::FILE* f = std::fopen("/sys/fs/cgroup/memory.max", "r")) {
    unsigned long long limit = 0;
    if (std::fscanf(f, "%llu", &limit) == 1 && limit > 0 && limit < physical) physical = limit;
    std::fclose(f);
  }
  return physical / 4 * 3;
}

struct Evaluator::Impl {
  explicit Impl(CacheOptions options) : cache(std::move(options)) {}
  Cache cache;
  InFlightTable in_flight;
};

Evaluator::Evaluator(CacheOptions cache) : impl_(std::make_unique<Impl>(std::move(cache))) {}
Evaluator::~Evaluator() = default;
Cache& Evaluator::cache() { return impl_->cache; }

EvalResult Evaluator::evaluate(const ResolvedGraph& g, const EvalOptions& opt) {
  if (opt.callbacks_on_calling_thread) return evaluate_delivering_callbacks(*this, g, opt);
  const auto t0 = std::chrono::steady_clock::now();
  EvalRun run{g, opt, impl_->cache, impl_->in_flight};
  EvalNodes nodes = collect_needed_nodes(g);
  compute_keys(nodes);
  tbb::task_arena arena(opt.threads > 0 ? opt.threads : tbb::task_arena::automatic);
  constexpr int kPlans = 5;
  for (int attempt = 1;; ++attempt) {
    plan(nodes, run.cache);
    if (opt.dry_run) break;
    if (!load_disk_hits(nodes, run.cache, arena) && attempt < kPlans) continue;
    load_cached_warnings(nodes, run.cache);
    if (opt.on_node) report_cache_hits(nodes, opt);
    compute_planned(nodes, run, arena);
    break;
  }
  if (opt.dry_run) run_dry_run_checks(nodes, run);
  for (EvalNode* n : nodes.list)
    if (n->state == NodeState::ToCompute && !opt.dry_run) throw CancelledError();
  EvalResult result = collect_result(nodes, run);
  // Deferred stores evict once they are written (Cache::write_one_deferred).
  if (!opt.dry_run && run.cache.disk_enabled() && result.computed_count() > 0 &&
      !run.cache.deferring_disk_stores())
    run.cache.disk_evict();
  result.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
