// --dry-run: the checks nodes make against their inputs (NodeSpec::dry_run_check), with what they
// read computed or loaded in memory; nothing is written to the cache or elsewhere. A check whose
// inputs would need a file written, or a node run per part, is left out.
#include <algorithm>

#include "eval_nodes.h"
#include "node_compute.h"
#include "texgraph/registry.h"
#include "warning_list.h"

TEXGRAPH_BEGIN_NAMESPACE

void run_dry_run_checks(EvalNodes& nodes, EvalRun& run) {
  std::vector<char> upstream(nodes.size(), 0), checked(nodes.size(), 0);
  for (size_t i = nodes.size(); i-- > 0;) {
    if (nodes[i].node->type->spec.dry_run_check) checked[i] = 1;
    if (checked[i] || upstream[i])
      for (size_t d : nodes[i].deps) upstream[d] = 1;
  }
  if (std::find(checked.begin(), checked.end(), 1) == checked.end()) return;
  for (size_t i = 0; i < nodes.size(); ++i)
    if (upstream[i] && nodes[i].node->type->spec.writes_files) return;
  auto fail = [&](const EvalNode& n, const NodeError& e) {
    const std::string pointer =
        "/nodes/" + json_pointer_token(n.node->id) + (e.param().empty() ? "" : "/params/" + e.param());
    throw GraphError({Diagnostic{run.graph.file, pointer, n.node->id, e.param(), e.what()}});
  };
  for (size_t i = 0; i < nodes.size(); ++i) {
    EvalNode& n = nodes[i];
    const NodeSpec& spec = n.node->type->spec;
    if (upstream[i]) {
      bool have = !n.values.empty();
      if (!have && spec.cache == CachePolicy::Disk) {
        have = true;
        for (size_t p = 0; p < spec.outputs.size() && have; ++p)
          if (ValuePtr v = run.cache.disk_load(n.port_keys[p]))
            n.values[spec.outputs[p].name] = v;
          else
            have = false;
      }
      if (!have) try {
          std::vector<Warning> ignored;
          n.values = compute_node(n, nodes, run, ignored);
        } catch (const NodeError& e) {
          fail(n, e);
        }
    }
    if (checked[i] && !input_parts(n, nodes)) {
      NodeComputeContext ctx(n, nodes, run, n.node->params);
      try {
        spec.dry_run_check(ctx);
      } catch (const NodeError& e) {
        fail(n, e);
      }
      append_new(n.warnings, ctx.warnings_);
    }
  }
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
