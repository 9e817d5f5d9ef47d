#pragma once
// Errors that reach graphrun and embedding apps. Each message is one line naming the file, node
// and param, the same text graphrun prints.
#include <stdexcept>
#include <string>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

// One problem found while loading or validating a graph.
struct Diagnostic {
  std::string file{};     // graph file (or "<string>" / "--set")
  std::string pointer{};  // JSON pointer into the graph document, e.g. /nodes/contacts/params/threshold
  std::string node{};     // node id, if any
  std::string param{};    // param or port name, if any
  std::string message{};
  // Another node the problem is about (a missing source, a bind's missing target), if any: the loader
  // drops problems about nodes it could not load by this field.
  std::string refers_to{};
  std::string format() const;  // "<file>: node 'x' param 'p' (/nodes/x/params/p): message"
};

// One reference token of a JSON pointer (RFC 6901): '~' becomes "~0" and '/' becomes "~1", so a key
// holding either still points at itself.
std::string json_pointer_token(const std::string& key);

// The graph (or a --set) is invalid: nothing was computed. graphrun exits 2.
class GraphError : public std::runtime_error {
 public:
  explicit GraphError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// A node failed while computing. graphrun exits 3.
class ComputeError : public std::runtime_error {
 public:
  ComputeError(std::string node, std::string param, const std::string& message);
  const std::string& node() const { return node_; }
  const std::string& param() const { return param_; }

 private:
  std::string node_, param_;
};

// Evaluation was cancelled (SIGINT or a host's token). graphrun exits 130. Nodes throw it through
// ComputeContext::check_cancelled(); never catch it in a node.
class CancelledError : public std::runtime_error {
 public:
  CancelledError() : std::runtime_error("interrupted") {}
};

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
