// The plan: walking back from the outputs, each needed node is served from memory, from disk, or
// computed. A file-writing node is a hit only while the files it wrote are still there, unchanged.
#include "eval_nodes.h"
#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

NodeState plan_node(EvalNode& n, Cache& cache) {
  const NodeSpec& spec = n.node->type->spec;
  if (spec.cache == CachePolicy::None) return NodeState::ToCompute;
  bool in_memory = true;
  for (size_t p = 0; p < spec.outputs.size(); ++p) {
    ValuePtr v = cache.memory_get(n.port_keys[p]);
    if (!v) {
      in_memory = false;
      break;
    }
    n.values[spec.outputs[p].name] = v;
  }
  bool on_disk = false;
  if (!in_memory) {
    n.values.clear();
    on_disk = spec.cache == CachePolicy::Disk;
    for (size_t p = 0; p < spec.outputs.size() && on_disk; ++p) on_disk = cache.disk_contains(n.port_keys[p]);
  }
  if (spec.writes_files && (in_memory || on_disk)) {
    ValuePtr v = in_memory ? n.values.begin()->second : cache.disk_load(n.port_keys[0]);
    WrittenFiles now;
    now.files = written_files(v);
    if (now.files.empty() || !now.still_on_disk()) {
      n.values.clear();
      return NodeState::ToCompute;
    }
    n.values[spec.outputs[0].name] = v;
    cache.memory_put(n.port_keys[0], v);
    return in_memory ? NodeState::InMemory : NodeState::LoadedFromDisk;
  }
  return in_memory ? NodeState::InMemory : on_disk ? NodeState::OnDisk : NodeState::ToCompute;
}

}  // namespace

void plan(EvalNodes& nodes, Cache& cache) {
  for (size_t r = nodes.size(); r-- > 0;) {
    EvalNode& n = nodes[r];
    if (n.state == NodeState::Computed) continue;  // values are in hand
    bool want = n.is_output;
    for (size_t c : n.consumers) want |= is_computing(nodes[c].state);
    n.values.clear();
    n.state = want ? plan_node(n, cache) : NodeState::Unneeded;
  }
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
