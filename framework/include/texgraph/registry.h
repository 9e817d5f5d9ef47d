#pragma once
// The node type registry: every node type registers its NodeSpec and compute function here.
#include <string>
#include <vector>

#include "texgraph/node.h"

namespace texgraph {

struct NodeType {
  NodeSpec spec;
  ComputeFn compute;
};

// nullptr if unknown.
const NodeType* find_node_type(const std::string& type);
// Sorted by type name.
std::vector<const NodeType*> all_node_types();

// Documentation generated from the declarations.
std::string describe_node_type(const NodeType& t);  // --describe
json graph_json_schema();                           // --schema
// The first sentence of a node's doc, for tables and lists: it ends at a full stop followed by a space
// (or the end), not inside brackets, not after an abbreviation ("e.g.", "Rec. 709").
std::string first_sentence(const std::string& doc);
std::string node_types_markdown_table();  // README table

// Closest of `candidates` to `word` for "did you mean" (empty if none is close).
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace texgraph
