#include "texgraph/graph_builder.h"

#include <fmt/format.h>

#include <regex>

#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE

GraphBuilder::GraphBuilder(std::filesystem::path base_dir, std::string name)
    : base_dir_(std::move(base_dir)), name_(std::move(name)) {
  doc_ = {{"texgraph", kGraphFormatVersion}, {"nodes", ParamValue::object()}};
}

NodeRef GraphBuilder::add(const std::string& type, const ParamValue& params, const std::string& id_in) {
  ParamValue& nodes = doc_["nodes"];
  std::string id = id_in;
  if (id.empty()) {
    const std::string word = type.substr(type.rfind('.') + 1);
    id = word.empty() ? "node" : word;
    for (int k = 2; nodes.contains(id); ++k) id = fmt::format("{}_{}", word, k);
  }
  static const std::regex id_re("^[A-Za-z_][A-Za-z0-9_]*$");
  if (!std::regex_match(id, id_re))
    throw GraphError({{name_, "", id, "", "node ids must match [A-Za-z_][A-Za-z0-9_]*"}});
  if (nodes.contains(id))
    throw GraphError({{name_, "", id, "", fmt::format("node '{}' already exists", id)}});
  ParamValue node = {{"type", type}};
  if (!params.is_null() && !(params.is_object() && params.empty())) node["params"] = params;
  nodes[id] = std::move(node);
  return {id, ""};
}

void GraphBuilder::connect(const NodeRef& from, const NodeRef& to, const std::string& to_port) {
  ParamValue& nodes = doc_["nodes"];
  for (const NodeRef* r : {&from, &to})
    if (!nodes.contains(r->id))
      throw GraphError({{name_, "", r->id, "", fmt::format("connect: no node '{}' in this builder", r->id)}});
  ParamValue& target = nodes[to.id];
  const NodeType* type = find_node_type(target["type"].get<std::string>());
  std::string port = to_port;
  const PortSpec* spec = nullptr;
  if (type) {
    for (auto& p : type->spec.inputs)
      if (port.empty() ? &p == &type->spec.inputs.front() : p.name == port) spec = &p;
    if (!spec && port.empty())
      throw GraphError({{name_, "", to.id, "", fmt::format("connect: {} has no inputs", type->spec.type)}});
    if (spec) port = spec->name;
  } else if (port.empty()) {
    throw GraphError({{name_, "", to.id, "",
                       fmt::format("connect: unknown node type '{}', so name the input port",
                                   target["type"].get<std::string>())}});
  }
  // An unknown port is left for build(), which reports it like a file's, with a did-you-mean.
  ParamValue& inputs = target["inputs"];
  if (inputs.is_null()) inputs = ParamValue::object();
  const std::string source = from.source();
  if (spec && spec->multi) {
    if (!inputs.contains(port)) inputs[port] = ParamValue::array();
    inputs[port].push_back(source);
  } else if (inputs.contains(port)) {
    throw GraphError(
        {{name_, "", to.id, port,
          fmt::format("connect: input '{}' is already connected (to {})", port, inputs[port].dump())}});
  } else {
    inputs[port] = source;
  }
}

void GraphBuilder::parameter(const std::string& name, const ParamValue& default_value,
                             const std::vector<std::string>& bind, const std::string& doc,
                             const ParamValue& extra) {
  ParamValue p = {{"default", default_value}, {"bind", bind}};
  if (!doc.empty()) p["doc"] = doc;
  if (extra.is_object())
    for (auto& [k, v] : extra.items()) p[k] = v;
  doc_["parameters"][name] = std::move(p);
}

void GraphBuilder::describe(const std::string& description) { doc_["description"] = description; }

void GraphBuilder::document(const NodeRef& node, const std::string& doc) {
  if (!doc_["nodes"].contains(node.id))
    throw GraphError(
        {{name_, "", node.id, "", fmt::format("document: no node '{}' in this builder", node.id)}});
  doc_["nodes"][node.id]["doc"] = doc;
}

void GraphBuilder::output(const NodeRef& node) {
  if (!doc_.contains("outputs")) doc_["outputs"] = ParamValue::array();
  doc_["outputs"].push_back(node.id);
}

ParamValue GraphBuilder::to_json() const { return doc_; }

Graph GraphBuilder::build() const { return Graph::load_string(doc_.dump(), base_dir_, name_); }

TEXGRAPH_END_NAMESPACE  // namespace texgraph
