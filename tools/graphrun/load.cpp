#include "load.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace graphrun {

namespace {

// "node.param" naming one of `removed` (a graph parameter's name has no dot).
bool targets_removed(const std::string& name, const std::vector<std::string>& removed) {
  const size_t dot = name.find('.');
  return dot != std::string::npos &&
         std::find(removed.begin(), removed.end(), name.substr(0, dot)) != removed.end();
}

}  // namespace

void apply_set_file(texgraph::Graph& graph, const std::string& file,
                    std::vector<texgraph::Diagnostic>& problems,
                    const std::vector<std::string>& removed_nodes) {
  if (file.empty()) return;
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    problems.push_back({file, "", "", "", "cannot read the --set-file"});
    return;
  }
  std::stringstream text;
  text << in.rdbuf();
  texgraph::json values = texgraph::json::parse(text.str(), nullptr, false);
  if (values.is_discarded() || !values.is_object()) {
    problems.push_back({file, "", "", "",
                        "a --set-file holds one JSON object: {\"threshold\": 2, \"albedo.padding\": 0.3}"});
    return;
  }
  for (auto& [name, value] : values.items()) {
    if (targets_removed(name, removed_nodes)) continue;
    try {
      graph.set(name, value, "--set");
    } catch (const texgraph::GraphError& e) {
      for (auto d : e.diagnostics()) {
        d.message += " (in --set-file " + file + ")";
        problems.push_back(d);
      }
    }
  }
}

LoadedGraph load_graph(const GraphRequest& r) {
  LoadedGraph l;
  l.path = texgraph::find_graph_file(r.graph);
  l.graph = texgraph::Graph::load_file(l.path);
  if (r.rewrite) {
    // The file loaded above, so it is readable JSON: its own errors were reported from the file as written.
    std::ifstream in(l.path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    texgraph::json doc = texgraph::json::parse(text.str());
    r.rewrite(doc);
    l.graph = texgraph::Graph::load_string(doc.dump(), std::filesystem::absolute(l.path).parent_path(),
                                           l.path.string());
  }
  std::vector<texgraph::Diagnostic> problems;
  apply_set_file(l.graph, r.set_file, problems, r.removed_nodes);
  for (auto& s : r.sets) {
    if (targets_removed(s.substr(0, s.find('=')), r.removed_nodes)) continue;
    try {
      l.graph.set_assignment(s);
    } catch (const texgraph::GraphError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!r.only.empty()) {
    try {
      l.graph.set_outputs(r.only);
    } catch (const texgraph::GraphError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  l.out_dir = r.out_dir.empty() ? (std::filesystem::path("out") / l.path.stem()).string() : r.out_dir;
  try {
    l.resolved = l.graph.resolve(l.out_dir, r.allow_outside_out);
  } catch (const texgraph::GraphError& e) {
    problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
  }
  if (!problems.empty()) throw texgraph::GraphError(problems);
  return l;
}

}  // namespace graphrun
