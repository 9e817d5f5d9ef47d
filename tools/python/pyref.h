#pragma once
// A Python object held from C++ state that may outlive the interpreter (the node registry, the
// logger): copies share it, the last one releases it under the GIL, and after the interpreter has
// shut down it is left alone rather than touched without a GIL.
#include <pybind11/pybind11.h>

#include <atomic>
#include <memory>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

namespace py = pybind11;

// Set by the module's atexit hook: from then on held objects are never released.
inline std::atomic<bool>& interpreter_finalizing() {
  static std::atomic<bool> flag{false};
  return flag;
}

class PyRef {
 public:
  explicit PyRef(py::object obj)
      : ptr_(new py::object(std::move(obj)), [](py::object* p) {
          if (!interpreter_finalizing() && Py_IsInitialized()) {
            py::gil_scoped_acquire gil;
            delete p;
          } else {
            p->release();  // leak the reference: no interpreter to give it back to
            delete p;
          }
        }) {}
  // Only with the GIL held.
  const py::object& get() const { return *ptr_; }

 private:
  std::shared_ptr<py::object> ptr_;
};

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
