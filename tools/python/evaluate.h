#pragma once
#include <pybind11/pybind11.h>

#include "texgraph/texgraph.h"

namespace texgraph::python {

namespace py = pybind11;

// Call with the GIL held; returns with it held. `progress` (None or callable(node, fraction)) is called on
// this thread. Throws what Evaluator::evaluate throws, or the Python error (KeyboardInterrupt, an
// exception from `progress`) that stopped it.
EvalResult evaluate_from_python(Evaluator& evaluator, const ResolvedGraph& graph, EvalOptions options,
                                const py::object& progress, const CancelToken* cancel);

}  // namespace texgraph::python
