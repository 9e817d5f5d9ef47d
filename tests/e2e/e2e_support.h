#pragma once
// Runs the shipped default graph in memory with some params changed and returns one node's value.
#include <string>
#include <utility>
#include <vector>

#include "texgraph/texgraph.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace e2e {

inline std::string graphs_dir() { return std::string(TEXGRAPH_SOURCE_DIR) + "/graphs"; }

using Settings = std::vector<std::pair<std::string, ParamValue>>;

inline EvalResult run_default(Evaluator& ev, const Settings& settings,
                              const std::vector<std::string>& outputs, int threads = 0) {
  Graph g = Graph::load_file(graphs_dir() + "/scratch_default.json");
  for (auto& [k, v] : settings) g.set(k, v);
  g.set_outputs(outputs);
  EvalOptions opt;
  opt.threads = threads;
  return ev.evaluate(g.resolve("/nonexistent-out-dir-never-written"), opt);
}

inline std::shared_ptr<const Contacts> contacts_of(Evaluator& ev, const Settings& settings) {
  auto r = run_default(ev, settings, {"contacts"});
  return std::dynamic_pointer_cast<const Contacts>(r.value("contacts", "contacts"));
}

inline CacheOptions memory_only() {
  CacheOptions c;
  c.use_disk = false;
  return c;
}

}  // namespace e2e
TEXGRAPH_END_NAMESPACE  // namespace texgraph
