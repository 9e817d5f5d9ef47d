#include "image/resample.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <stdexcept>

#include "image/buffer.h"

namespace texgraph::imaging {

ImageBuffer resize(const ImageBuffer& src, int width, int height, int threads) {
  using namespace OIIO;
  if (width <= 0 || height <= 0) throw std::invalid_argument("resize to a non-positive size");
  if (src.width == width && src.height == height) return src;
  const ImageSpec in_spec(src.width, src.height, src.channels, TypeDesc::FLOAT);
  // ImageBuf only reads through this pointer.
  const ImageBuf in(in_spec, const_cast<float*>(src.pixels.data()));
  ImageBuffer dst = make_buffer(width, height, src.channels);
  ImageBuf out(ImageSpec(width, height, src.channels, TypeDesc::FLOAT), dst.pixels.data());
  if (!ImageBufAlgo::resize(out, in, "triangle", 0.f, ROI(0, width, 0, height, 0, 1, 0, src.channels),
                            threads))
    throw std::runtime_error("resize failed: " + out.geterror());
  return dst;
}

}  // namespace texgraph::imaging
