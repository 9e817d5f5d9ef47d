#include "errors.h"

#include <pybind11/eval.h>
#include <pybind11/stl.h>

#include "texgraph/texgraph.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

namespace {
// Defined in Python so they are ordinary exception classes with keyword attributes.
constexpr const char* kClasses = R"py(
class Error(Exception):
    """Base class of texgraph's errors."""

class GraphError(Error):
    """The graph, or a value given to set(), is invalid; nothing was computed (graphrun exits 2).

    .diagnostics is a list of dicts: file, pointer (JSON pointer into the graph), node, param, message."""
    def __init__(self, message, diagnostics=()):
        super().__init__(message)
        self.diagnostics = list(diagnostics)

class ComputeError(Error):
    """A node failed while computing (graphrun exits 3). .node and .param name where."""
    def __init__(self, message, node="", param=""):
        super().__init__(message)
        self.node = node
        self.param = param

class Cancelled(Error):
    """The evaluation was cancelled through a CancelToken (graphrun exits 130)."""

class NodeError(Error):
    """Raise from a Python node's compute for a failure caused by its inputs or params;
    it reaches the caller as a ComputeError naming the node (and param, if given)."""
    def __init__(self, message, param=""):
        super().__init__(message)
        self.param = param
)py";

py::dict& classes() {
  static auto* d = new py::dict();  // never freed: outlives the interpreter without touching it
  return *d;
}

void raise(const char* cls, py::object instance) { PyErr_SetObject(classes()[cls].ptr(), instance.ptr()); }
}  // namespace

py::handle error_class(const char* name) { return classes()[name]; }

void bind_errors(py::module_& m) {
  py::dict scope;
  scope["__name__"] = "texgraph";
  scope["__builtins__"] = py::module_::import("builtins");
  py::exec(kClasses, scope);
  for (const char* name : {"Error", "GraphError", "ComputeError", "Cancelled", "NodeError"}) {
    classes()[name] = scope[name];
    m.attr(name) = scope[name];
  }
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    try {
      std::rethrow_exception(p);
    } catch (const GraphError& e) {
      py::list diags;
      for (auto& d : e.diagnostics()) {
        py::dict x;
        x["file"] = d.file;
        x["pointer"] = d.pointer;
        x["node"] = d.node;
        x["param"] = d.param;
        x["message"] = d.message;
        diags.append(x);
      }
      raise("GraphError", classes()["GraphError"](e.what(), diags));
    } catch (const ComputeError& e) {
      raise("ComputeError", classes()["ComputeError"](e.what(), e.node(), e.param()));
    } catch (const CancelledError& e) {
      raise("Cancelled", classes()["Cancelled"](e.what()));
    } catch (const NodeError& e) {
      raise("NodeError", classes()["NodeError"](e.what(), e.param()));
    }
  });
}

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
