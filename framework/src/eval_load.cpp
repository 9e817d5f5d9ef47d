// Disk hits, loaded in parallel into memory, and the warnings cached beside every hit.
#include <tbb/parallel_for.h>

#include <chrono>

#include "eval_nodes.h"
#include "logger.h"
#include "texgraph/registry.h"
#include "warning_list.h"

TEXGRAPH_BEGIN_NAMESPACE

bool load_disk_hits(EvalNodes& nodes, Cache& cache, tbb::task_arena& arena) {
  std::vector<size_t> loads;
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].state == NodeState::OnDisk) loads.push_back(i);
  if (loads.empty()) return true;
  std::atomic<bool> complete{true};
  arena.execute([&] {
    tbb::parallel_for(size_t(0), loads.size(), [&](size_t k) {
      EvalNode& n = nodes[loads[k]];
      const auto t = std::chrono::steady_clock::now();
      auto& outs = n.node->type->spec.outputs;
      for (size_t p = 0; p < outs.size(); ++p) {
        std::string problem;
        ValuePtr v = cache.disk_load(n.port_keys[p], &problem);
        if (!v) {
          if (!problem.empty())
            logger().warn("cache entry for node '{}' recomputed ({})", n.node->id, problem);
          complete = false;
          return;
        }
        n.values[outs[p].name] = v;
        cache.memory_put(n.port_keys[p], v);
      }
      n.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
      n.state = NodeState::LoadedFromDisk;
    });
  });
  return complete;
}

void load_cached_warnings(EvalNodes& nodes, Cache& cache) {
  for (EvalNode* n : nodes.list) {
    if (!is_cache_hit(n->state)) continue;
    const Hash128 wkey = warnings_key(n->key);
    ValuePtr v = cache.memory_get(wkey);
    if (!v && n->node->type->spec.cache == CachePolicy::Disk && cache.disk_contains(wkey)) {
      v = cache.disk_load(wkey);
      if (v) cache.memory_put(wkey, v);
    }
    if (auto list = std::dynamic_pointer_cast<const WarningList>(v)) n->warnings = list->warnings;
  }
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
