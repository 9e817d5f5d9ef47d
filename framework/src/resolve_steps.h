#pragma once
// The steps of Graph::resolve (graph_resolve.cpp), each collecting its problems into `diags`:
//   merge_params      node params as written, then graph parameters through their binds, then --set;
//   resolve_node      a node's type, params (checked, defaults filled, paths resolved) and inputs;
//   topological_order every node, dependencies first, reporting a cycle.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "texgraph/graph.h"
#include "texgraph/json.h"

TEXGRAPH_BEGIN_NAMESPACE

// Where a node param's value came from, so a message points at what the user wrote.
struct Origin {
  std::string file, pointer;
  bool set = false;  // given through Graph::set (or --set), not written in the graph
};

// Each node's params before checking, and where each came from.
struct MergedParams {
  std::map<std::string, json> params;
  std::map<std::string, std::map<std::string, Origin>> origin;
};

struct ResolveInput {
  const std::string& file;
  const std::filesystem::path& base_dir;
  const std::map<std::string, NodeInstance>& nodes;
};

MergedParams merge_params(const ResolveInput& in, const std::map<std::string, GraphParameter>& parameters,
                          const ParamValue& set_node_params,
                          const std::map<std::string, std::string>& set_origins,
                          std::vector<Diagnostic>& diags);

// A node's params: checked against the spec, defaults filled, InputPaths against the graph's folder
// (and fingerprinted when they name a file), OutputPaths against out_dir (and kept inside it), then
// NodeSpec::check_params (resolve_params.cpp).
void resolve_node_params(const ResolveInput& in, const NodeInstance& n, const MergedParams& merged,
                         const ResolvedGraph& rg, ResolvedNode& rn, std::vector<Diagnostic>& diags);

// A node's inputs: known ports, connected when required, sources that exist and give the right type,
// in the spec's port order (resolve_inputs.cpp).
void resolve_node_inputs(const ResolveInput& in, const NodeInstance& n, ResolvedNode& rn,
                         std::vector<Diagnostic>& diags);

// Every node, dependencies first, starting from the outputs in the order the graph lists them so the
// order (and --stats) follows the file; reports the first cycle (topological_order.cpp).
std::vector<std::string> topological_order(const ResolveInput& in, const std::vector<std::string>& outputs,
                                           std::vector<Diagnostic>& diags);

// Checks one param value against its spec; returns an error message or "" and normalises `v` (e.g. 3.0 ->
// 3) (param_check.cpp).
std::string check_param(const ParamSpec& p, json& v);
// A short rendering of a JSON value for messages.
std::string short_dump(const json& v);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
