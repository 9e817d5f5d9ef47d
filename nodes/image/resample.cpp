#include "image/resample.h"

#include <stdexcept>

#include "image/buffer.h"
#include "image/oiio_module.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

ImageBuffer resize(const ImageBuffer& src, int width, int height, int threads) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("resize to a non-positive size");
  if (src.width == width && src.height == height) return src;
  const oiio::Api& oiio = oiio_module("resampling an image");
  ImageBuffer dst = make_buffer(width, height, src.channels);
  oiio.resize(src.pixels.data(), src.width, src.height, src.channels, dst.pixels.data(), width, height,
              threads);
  return dst;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
