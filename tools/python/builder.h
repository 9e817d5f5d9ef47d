#pragma once
// texgraph.GraphBuilder: a graph built in code, validated like a graph file (see texgraph/graph_builder.h).
#include <pybind11/pybind11.h>

namespace texgraph::python {

namespace py = pybind11;

void bind_builder(py::module_& m);

}  // namespace texgraph::python
