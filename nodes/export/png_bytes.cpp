#include "export/png_bytes.h"

#include "image/png_memo.h"

namespace texgraph::gltf {

std::string png_bytes(const ImageBuffer& src, const imaging::PngEncodeOptions& options) {
  return *imaging::encode_png_shared(src, options);
}

}  // namespace texgraph::gltf
