#pragma once
// texgraph.GraphBuilder: a graph built in code, validated like a graph file (see texgraph/graph_builder.h).
#include <pybind11/pybind11.h>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

namespace py = pybind11;

void bind_builder(py::module_& m);

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
