#include "export/png_bytes.h"

#include "image/png_memo.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

std::string png_bytes(const ImageBuffer& src, const imaging::PngEncodeOptions& options) {
  return *imaging::encode_png_shared(src, options);
}

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
