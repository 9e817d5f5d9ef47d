#pragma once
// Conversions between Python objects and texgraph's JSON params and edge values. Images become
// read-only numpy arrays that share the cached pixels (no copy); the array keeps the value alive.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "texgraph/json_value.h"
#include "texgraph/texgraph.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {

namespace py = pybind11;

// None, bool, int, float, str, list/tuple, dict, os.PathLike, numpy scalars and arrays. Throws
// py::type_error for anything else.
json to_json(py::handle obj);
py::object from_json(const json& j);
// The same through texgraph's param values.
inline ParamValue to_param(py::handle obj) { return to_param_value(to_json(obj)); }
inline py::object from_json(const ParamValue& v) { return from_json(texgraph::to_json(v)); }

// The Python class wrapping an image value (texgraph.Image).
struct PyImage {
  std::shared_ptr<const Image> image;
};
// Any other value (texgraph.Value): passed through Python untouched, e.g. from one Python node to another.
struct PyValue {
  ValuePtr value;
};

// number -> float, image -> texgraph.Image, contacts / uvlayout -> dict of numpy arrays, json -> its Python
// form, files -> list of paths, anything else -> texgraph.Value (type name and summary). nullptr -> None.
py::object from_value(const ValuePtr& value);
// float/int -> number, texgraph.Image -> image, a numpy array (H, W) or (H, W, C) -> data image (copied).
ValuePtr to_value(py::handle obj);

// A read-only (H, W, C) float32 view of one tile, sharing the image's memory.
py::array tile_array(const std::shared_ptr<const Image>& image, size_t tile);

void bind_values(py::module_& m);

}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
