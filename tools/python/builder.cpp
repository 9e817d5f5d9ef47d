#include "builder.h"

#include <pybind11/stl.h>

#include "convert.h"
#include "texgraph/graph_builder.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

namespace {
// A source or target: a NodeRef, or "node" / "node.port" as a graph file writes it.
NodeRef node_ref(py::handle h) {
  if (py::isinstance<NodeRef>(h)) return h.cast<NodeRef>();
  const std::string s = h.cast<std::string>();
  const auto dot = s.find('.');
  return dot == std::string::npos ? NodeRef{s, ""} : NodeRef{s.substr(0, dot), s.substr(dot + 1)};
}
}  // namespace

void bind_builder(py::module_& m) {
  py::class_<NodeRef>(m, "NodeRef", "A node of a GraphBuilder, or one of its output ports (ref.out('port')).")
      .def_readonly("id", &NodeRef::id)
      .def_readonly("port", &NodeRef::port)
      .def("out", &NodeRef::out, py::arg("port"), "the same node's output port `port`")
      .def("__repr__", [](const NodeRef& r) { return "<texgraph.NodeRef " + r.source() + ">"; });

  py::class_<GraphBuilder>(m, "GraphBuilder", R"doc(A graph built in code, validated like a graph file.

    b = texgraph.GraphBuilder()
    scene = b.add("scene.load", {"source": "builtin:pendulum"})
    sample = b.add("animation.sample", {"density": 100})
    b.connect(scene, sample)             # first output -> first input; or b.connect(scene, sample, "scene")
    graph = b.build()                    # raises GraphError like Graph.load_string
    text = json.dumps(b.to_json())       # the same graph as a file)doc")
      .def(py::init([](const std::string& base_dir, const std::string& name) {
             return GraphBuilder(
                 base_dir.empty() ? std::filesystem::current_path() : std::filesystem::path(base_dir), name);
           }),
           py::arg("base_dir") = "", py::arg("name") = "<builder>")
      .def(
          "add",
          [](GraphBuilder& b, const std::string& type, py::object params, const std::string& id) {
            return b.add(type, params.is_none() ? ParamValue::object() : to_param(params), id);
          },
          py::arg("type"), py::arg("params") = py::none(), py::arg("id") = "",
          "adds a node (id: the type's last word, numbered when taken) and returns its NodeRef")
      .def(
          "connect",
          [](GraphBuilder& b, py::handle from, py::handle to, const std::string& port) {
            b.connect(node_ref(from), node_ref(to), port);
          },
          py::arg("source"), py::arg("target"), py::arg("port") = "",
          "connects source (a NodeRef or 'node.port') to target's input `port` (default: its first input)")
      .def(
          "parameter",
          [](GraphBuilder& b, const std::string& name, py::handle default_value,
             std::vector<std::string> bind, const std::string& doc, py::object extra) {
            b.parameter(name, to_param(default_value), bind, doc,
                        extra.is_none() ? ParamValue::object() : to_param(extra));
          },
          py::arg("name"), py::arg("default"), py::arg("bind"), py::arg("doc") = "",
          py::arg("extra") = py::none(),
          "a graph parameter bound to node params ('node.param'); extra: {'min', 'max', 'enum'}")
      .def("describe", &GraphBuilder::describe, py::arg("description"))
      .def(
          "document",
          [](GraphBuilder& b, py::handle node, const std::string& doc) { b.document(node_ref(node), doc); },
          py::arg("node"), py::arg("doc"))
      .def(
          "output", [](GraphBuilder& b, py::handle node) { b.output(node_ref(node)); }, py::arg("node"))
      .def(
          "to_json", [](const GraphBuilder& b) { return from_json(b.to_json()); }, "the graph file's content")
      .def("build", &GraphBuilder::build, "the Graph, through the graph-file loader (raises GraphError)");
}

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
