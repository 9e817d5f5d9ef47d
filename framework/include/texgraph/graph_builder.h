#pragma once
// Building a graph in code: the document a graph file holds, checked by the same loader and validation.
//
//   texgraph::GraphBuilder b;
//   auto scene = b.add("scene.load", {{"source", "builtin:pendulum"}});
//   auto sample = b.add("animation.sample", {{"density", 100}});
//   b.connect(scene, sample);                   // scene's first output -> sample's first input
//   auto contacts = b.add("proximity.filter");
//   b.connect(sample, contacts, "samples");     // or an explicit input port
//   b.output(contacts);
//   texgraph::Graph g = b.build();              // throws GraphError like Graph::load_string
//   std::string text = b.to_json().dump(2);     // the same graph as a file
#include <filesystem>
#include <string>
#include <vector>

#include "texgraph/graph.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

// A node of a GraphBuilder, or one of its output ports (node.out("contacts")).
struct NodeRef {
  std::string id;
  std::string port;  // empty: the node's first output
  NodeRef out(const std::string& output_port) const { return {id, output_port}; }
  std::string source() const { return port.empty() ? id : id + "." + port; }  // as a graph file writes it
};

class GraphBuilder {
 public:
  // Relative paths in params resolve against `base_dir`; `name` stands for the file in messages.
  explicit GraphBuilder(std::filesystem::path base_dir = std::filesystem::current_path(),
                        std::string name = "<builder>");

  // Adds a node; without an id it gets the type's last word ("filter.box" -> "box", then "box_2", ...).
  // Throws GraphError for an id already used or not of the form [A-Za-z_][A-Za-z0-9_]*.
  NodeRef add(const std::string& type, const ParamValue& params = ParamValue::object(),
              const std::string& id = "");
  // Connects `from` to the input `to_port` of `to` (empty: `to`'s first declared input). A multi input
  // collects every source connected to it, in order; connecting a single input twice is a GraphError.
  void connect(const NodeRef& from, const NodeRef& to, const std::string& to_port = "");
  // A graph parameter bound to node params ("node.param"), as in a file's "parameters".
  void parameter(const std::string& name, const ParamValue& default_value,
                 const std::vector<std::string>& bind, const std::string& doc = "",
                 const ParamValue& extra = ParamValue::object());  // extra: min, max, enum
  void describe(const std::string& description);
  void document(const NodeRef& node, const std::string& doc);  // a node's "doc"
  // The outputs to evaluate (default, as in a file without "outputs": every node nothing reads).
  void output(const NodeRef& node);

  // The graph file's document (to_json().dump(2) is its text; texgraph/json.h converts it to nlohmann).
  ParamValue to_json() const;
  // The graph, through the same loader as a file: every problem a file would have is a GraphError.
  Graph build() const;

 private:
  std::filesystem::path base_dir_;
  std::string name_;
  ParamValue doc_;
};

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
