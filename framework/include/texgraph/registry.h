#pragma once
// The node type registry: every node type registers its NodeSpec and compute function here.
#include <string>
#include <vector>

#include "texgraph/node.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

struct NodeType {
  NodeSpec spec{};
  ComputeFn compute{};
  // Identity of the implementation, part of every cache key: "builtin:<build_id()>" for the library's
  // own types, "host:<salt>" for a host's.
  std::string identity{};
  bool builtin = false;
};

// The library's version and a hash of the sources it was built from, e.g. "0.1.0+3f2a9c01d4e5b6a7".
const char* build_id();

// Declares a value type name a host's ports may use (its own Value subclass's type_name()); the built-ins'
// names and "any" are known already.
void register_port_type(const std::string& name);

// nullptr if unknown.
const NodeType* find_node_type(const std::string& type);
// Sorted by type name.
std::vector<const NodeType*> all_node_types();

// Documentation generated from the declarations.
std::string describe_node_type(const NodeType& t);  // --describe
ParamValue graph_json_schema();                     // --schema (dump(2) is the text)
// The first sentence of a node's doc, for tables and lists: it ends at a full stop followed by a space
// (or the end), not inside brackets, not after an abbreviation ("e.g.", "Rec. 709").
std::string first_sentence(const std::string& doc);
std::string node_types_markdown_table();  // README table

// Closest of `candidates` to `word` for "did you mean" (empty if none is close).
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
