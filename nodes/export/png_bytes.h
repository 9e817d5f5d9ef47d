#pragma once
// An image as the bytes of a PNG file, for embedding in a .glb.
#include <string>

#include "image/png_writer.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

// `src` encoded by the project's PNG writer with `options` (8-bit; sRGB for colour images), through the
// process's store of encoded PNGs (image/png_memo.h): a map image.write wrote, or a texture of an earlier
// evaluation with the same pixels, is not encoded again. Throws std::runtime_error if the encoder fails.
std::string png_bytes(const ImageBuffer& src, const imaging::PngEncodeOptions& options);

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
