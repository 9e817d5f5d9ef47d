#pragma once
// Checks of what a node's compute asks for and gives, made at the call that is wrong, so a host node's
// mistake is reported there, naming the node and port, instead of surfacing downstream.
#include <string>

#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE

// Throws NodeError for a port name the node's type does not declare as an input.
void check_input_port(const NodeType& type, const std::string& port);
// Throws NodeError for an undeclared output port, a null value, or (for a host's type) a value whose
// type_name() is not the port's declared type.
void check_output_value(const NodeType& type, const std::string& port, const Value* value);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
