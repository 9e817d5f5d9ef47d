#pragma once
// PNG (libpng) and EXR (OpenEXR) files read without OpenImageIO, delivering what OpenImageIO's readers
// deliver for them (oiio_module_api.h's FileReader): PNG palettes and low bit depths expanded to 8 bits,
// tRNS to alpha, channels Y / Y,A / R,G,B / R,G,B,A, colour space from the sRGB and gAMA chunks; EXR
// channels in OpenImageIO's order (R, G, B, A first, per layer) as floats, colour space "Linear".
#include <memory>
#include <string>

#include "image/oiio_module_api.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// The reader for `path` by its first bytes, or nullptr when it is neither PNG nor an EXR this reader
// handles (subsampled or integer channels, deep data: those go to OpenImageIO). Throws
// std::runtime_error for a file that cannot be opened or a corrupt header.
std::unique_ptr<oiio::FileReader> open_png_or_exr(const std::string& path);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
