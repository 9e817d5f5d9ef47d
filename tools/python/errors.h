#pragma once
// texgraph's exceptions as Python classes: texgraph.Error and its subclasses GraphError (with
// .diagnostics), ComputeError (.node, .param), Cancelled, and NodeError, raised by Python nodes.
// The messages are the ones graphrun prints.
#include <pybind11/pybind11.h>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

namespace py = pybind11;

void bind_errors(py::module_& m);
// The class object of a texgraph exception ("NodeError", "Cancelled", ...).
py::handle error_class(const char* name);

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
