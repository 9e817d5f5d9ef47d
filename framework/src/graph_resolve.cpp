// Graph::resolve: every check that must pass before anything is computed, each problem collected, in
// the steps of resolve_steps.h; then each node's local cache key.
#include <fmt/format.h>

#include "cache_key.h"
#include "resolve_steps.h"
#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE

ResolvedGraph Graph::resolve(const std::filesystem::path& out_dir, bool allow_outside_out) const {
  std::vector<Diagnostic> diags = pending_;
  ResolvedGraph rg;
  rg.file = file_;
  rg.out_dir = std::filesystem::absolute(out_dir).lexically_normal();
  rg.allow_outside_out = allow_outside_out;
  const ResolveInput in{file_, base_dir_, nodes_};

  const MergedParams merged = merge_params(in, parameters_, set_node_params_, set_origins_, diags);
  std::vector<std::string> type_names;
  for (auto* t : all_node_types()) type_names.push_back(t->spec.type);
  for (auto& [id, n] : nodes_) {
    ResolvedNode& rn = rg.nodes[id];
    rn.id = id;
    rn.type = find_node_type(n.type);
    if (!rn.type) {
      if (!n.type.empty()) {
        std::string hint = did_you_mean(n.type, type_names);
        diags.push_back({file_, "/nodes/" + id + "/type", id, "",
                         fmt::format("unknown node type '{}'{}; see graphrun --list-nodes", n.type,
                                     hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint))});
      } else {
        // The loader reports it too; resolve() must never return a node without a type.
        diags.push_back({file_, "/nodes/" + id + "/type", id, "", "missing or non-string \"type\""});
      }
      continue;
    }
    resolve_node_params(in, n, merged, rg, rn, diags);
    resolve_node_inputs(in, n, rn, diags);
  }
  rg.topo_order = topological_order(in, outputs_, diags);
  rg.outputs = outputs_;
  if (rg.outputs.empty() && !nodes_.empty() && diags.empty())
    diags.push_back({file_, "/outputs", "", "", "the graph has no outputs to evaluate"});
  if (!diags.empty()) throw GraphError(diags);

  for (auto& [id, rn] : rg.nodes) rn.local_key = local_key(rn);
  return rg;
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
