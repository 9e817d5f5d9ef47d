#pragma once
// Node types defined in Python: texgraph.register_node_type(type, compute, inputs=..., outputs=...,
// params=...). Usable from graph files like a built-in type. compute(ctx) runs on a worker thread
// with the GIL held; a texgraph.NodeError it raises names the node (and param) like a C++ node's.
#include <pybind11/pybind11.h>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

namespace py = pybind11;

void bind_nodes(py::module_& m);

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
