#pragma once
// Loading a graph as the command line asks: the file (or a shipped graph's bare name), --set-file, --set
// and --only applied, resolved against --out. One place, so a watch session reloads exactly as a run loads.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "texgraph/json.h"
#include "texgraph/texgraph.h"

namespace graphrun {

struct GraphRequest {
  std::string graph;              // path or bare name
  std::string set_file;           // JSON object {"NAME" or "node.param": value}; empty = none
  std::vector<std::string> sets;  // NAME=VALUE, applied after the set file (the command line wins)
  std::vector<std::string> only;  // evaluate these nodes instead of the outputs
  std::string out_dir;            // empty = out/<graph stem>
  bool allow_outside_out = false;
  // Edits the graph document before it is loaded (sharding swaps node types); empty = none.
  std::function<void(texgraph::json&)> rewrite;
  // Nodes the rewrite removed: a --set node.param (or --set-file entry) for them is skipped, not refused.
  std::vector<std::string> removed_nodes;
};

struct LoadedGraph {
  std::filesystem::path path;  // the graph file found
  texgraph::Graph graph;
  texgraph::ResolvedGraph resolved;
  std::string out_dir;
};

// Throws texgraph::GraphError listing every problem (exit code 2).
LoadedGraph load_graph(const GraphRequest& request);

// Applies a --set-file: a JSON object whose keys are what --set takes before '='. Problems are appended.
void apply_set_file(texgraph::Graph& graph, const std::string& file,
                    std::vector<texgraph::Diagnostic>& problems,
                    const std::vector<std::string>& removed_nodes = {});

}  // namespace graphrun
