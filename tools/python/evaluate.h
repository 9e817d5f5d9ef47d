#pragma once
#include <pybind11/pybind11.h>

#include "texgraph/texgraph.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

namespace py = pybind11;

// Call with the GIL held; returns with it held. `progress` (None or callable(node, fraction)) and
// `on_node` (None or callable(event dict)) are called on this thread, in the order things happened.
// Throws what Evaluator::evaluate throws, or the Python error (KeyboardInterrupt, an exception from a
// callback) that stopped it.
EvalResult evaluate_from_python(Evaluator& evaluator, const ResolvedGraph& graph, EvalOptions options,
                                const py::object& progress, const py::object& on_node,
                                const CancelToken* cancel);

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
