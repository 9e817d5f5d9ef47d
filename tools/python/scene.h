#pragma once
// texgraph.Scene: a scene built from numpy arrays by a host application, and the registry that
// graphs read it from (scene.load source "host:NAME").
#include <pybind11/pybind11.h>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace python {
void bind_scene(pybind11::module_& m);
}  // namespace python
TEXGRAPH_END_NAMESPACE  // namespace texgraph
