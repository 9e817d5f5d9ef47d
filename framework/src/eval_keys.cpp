// Every needed node's key, sources before consumers (see cache_key.h for what a key hashes).
#include "cache_key.h"
#include "eval_nodes.h"
#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE

void compute_keys(EvalNodes& nodes) {
  for (EvalNode* n : nodes.list) {
    NodeKeyBuilder key(*n->node);
    const size_t* source = n->sources;
    for (auto& [port, srcs] : n->node->inputs) {
      key.port(port, srcs.size());
      for (auto& s : srcs) key.source(nodes[*source++].key, s.port);
    }
    n->key = key.finish();
    n->port_keys = nodes.port_keys.data() + nodes.port_keys.size();
    for (auto& o : n->node->type->spec.outputs) nodes.port_keys.push_back(port_key(n->key, o.name));
  }
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
