#pragma once
// Loads texgraph's OpenImageIO module (oiio_module_api.h) the first time something needs it. It is
// looked for at $TEXGRAPH_OIIO_MODULE, then in texgraph/ beside the library (or program) this code is
// linked into (the installed layout: lib/libtexgraph.so and lib/texgraph/libtexgraph_oiio.so), then in the
// build tree this code was built in (tests that link the node objects directly).
#include <string>

#include "image/oiio_module_api.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// Throws std::runtime_error saying what needed OpenImageIO (`purpose`, e.g. "reading 'a.jpg'"), where
// the module was looked for and why it did not load.
// Exported (TEXGRAPH_API) for graphrun's contact sheet; not installed: no ABI promise.
TEXGRAPH_API const oiio::Api& oiio_module(const std::string& purpose);

// True once the module is loaded (for tests and --verbose: a PNG/EXR-only run never loads it).
bool oiio_module_loaded();

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
