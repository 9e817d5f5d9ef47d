// What an evaluation reports: per-node stats, every warning once, and the output nodes' values
// materialized (hosts get values, not the promise of one).
#include <fmt/format.h>

#include "eval_nodes.h"
#include "texgraph/part_set.h"
#include "texgraph/registry.h"
#include "warning_list.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

const char* source_name(NodeState s, bool dry_run) {
  switch (s) {
    case NodeState::Computed:
      return "computed";
    case NodeState::Shared:
      return "shared";
    case NodeState::ToCompute:
      return dry_run ? "would compute" : "skipped";
    case NodeState::InMemory:
      return "memory";
    case NodeState::LoadedFromDisk:
      return "disk";
    case NodeState::OnDisk:
      return dry_run ? "disk" : "skipped";
    case NodeState::Unneeded:
      break;
  }
  return "skipped";
}

NodeStats stats_of(const EvalNode& n, bool dry_run) {
  NodeStats s;
  s.id = n.node->id;
  s.type = n.node->type->spec.type;
  s.seconds = n.seconds;
  s.computed = n.state == (dry_run ? NodeState::ToCompute : NodeState::Computed);
  s.source = source_name(n.state, dry_run);
  for (auto& o : n.node->type->spec.outputs) {  // spec order: the first output is the main one
    auto it = n.values.find(o.name);
    if (it == n.values.end()) continue;
    s.bytes += it->second->byte_size();
    if (s.summary.empty()) s.summary = it->second->summary();
  }
  return s;
}

// An output's LazyValue, made now. What only making it tells (LazyValue::warnings_about: an empty
// stream nobody consumed, say) joins `warnings`; a value that fails to produce leaves the memory cache, to be
// made afresh by a later evaluation (see NodeComputeContext::produce).
ValuePtr produce_output(const LazyValue& lazy, const EvalNode& n, const std::string& port,
                        const std::string& part, EvalRun& run, std::vector<Warning>& warnings) {
  const ResolvedGraph& g = run.graph;
  try {
    try {
      ValuePtr made = lazy.materialize();
      if (made) {
        std::vector<Warning> about;
        for (auto& w : lazy.warnings_about(*made))
          about.push_back({n.node->id, n.node->type->spec.type,
                           part.empty() ? std::move(w) : "part '" + part + "': " + w});
        append_new(warnings, about);
      }
      return made;
    } catch (...) {
      auto& outs = n.node->type->spec.outputs;
      for (size_t p = 0; p < outs.size(); ++p)
        if (outs[p].name == port) run.cache.memory_erase(n.port_keys[p]);
      throw;
    }
  } catch (const NodeError& e) {
    throw ComputeError(n.node->id, e.param(),
                       format_node_error(g, n.node->id, e.param(),
                                         part.empty() ? e.what() : "part '" + part + "': " + e.what()));
  } catch (const std::bad_alloc&) {
    throw ComputeError(
        n.node->id, "",
        format_node_error(g, n.node->id, "",
                          fmt::format("{} ran out of memory producing '{}'", n.node->type->spec.type, port)));
  }
}

void materialize_outputs(EvalNode& n, EvalRun& run, std::vector<Warning>& warnings) {
  for (auto& [port, v] : n.values) {
    if (auto* lazy = dynamic_cast<const LazyValue*>(v.get())) {
      v = produce_output(*lazy, n, port, "", run, warnings);
    } else if (auto* set = dynamic_cast<const PartSet*>(v.get())) {
      std::shared_ptr<PartSet> made;
      for (size_t k = 0; k < set->parts.size(); ++k)
        if (auto* element = dynamic_cast<const LazyValue*>(set->parts[k].value.get())) {
          if (!made) made = std::make_shared<PartSet>(*set);
          made->parts[k].value = produce_output(*element, n, port, set->parts[k].name, run, warnings);
        }
      if (made) v = std::move(made);
    }
  }
}

}  // namespace

std::string format_node_error(const ResolvedGraph& g, const std::string& node, const std::string& param,
                              const std::string& msg) {
  return Diagnostic{g.file, "", node, param, msg}.format();
}

EvalResult collect_result(EvalNodes& nodes, EvalRun& run) {
  const bool dry_run = run.options.dry_run;
  EvalResult result;
  result.nodes.reserve(nodes.size());
  for (EvalNode* n : nodes.list) {
    result.nodes.push_back(stats_of(*n, dry_run));
    append_new(result.warnings, n->warnings);
    if (n->is_output && !dry_run) {
      materialize_outputs(*n, run, result.warnings);
      result.values[n->node->id] = n->values;
      result.main_port[n->node->id] = n->node->type->spec.outputs.front().name;
    }
  }
  return result;
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
