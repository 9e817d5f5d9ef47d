#include "image/material_maps.h"

#include <stdexcept>
#include <string>

#include "image/buffer.h"
#include "image/over.h"
#include "image/parallel.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

ImageBuffer scratch_coverage(const ImageBuffer& mask, bool mask_is_color, float padding,
                             const ImageBuffer* fg, int threads) {
  if (mask.channels < 1) throw std::invalid_argument("mask has no channels");
  if (fg && (fg->width != mask.width || fg->height != mask.height))
    throw std::invalid_argument("scratches are " + std::to_string(fg->width) + "x" +
                                std::to_string(fg->height) + " but the mask is " +
                                std::to_string(mask.width) + "x" + std::to_string(mask.height));
  const bool fg_alpha = fg && (fg->channels == 2 || fg->channels == 4);
  ImageBuffer out = make_buffer(mask.width, mask.height, 1);
  const size_t W = size_t(mask.width);
  parallel_rows(
      0, mask.height, threads,
      [&](int y0, int y1) {
        for (size_t i = size_t(y0) * W; i < size_t(y1) * W; ++i) {
          float a = scratch_alpha(mask.pixels.data() + i * size_t(mask.channels), mask.channels,
                                  mask_is_color, padding);
          if (fg_alpha) a *= fg->pixels[i * size_t(fg->channels) + size_t(fg->channels - 1)];
          out.pixels[i] = a;
        }
      },
      64);
  return out;
}

ImageBuffer lerp_by_coverage(const ImageBuffer& cov, float base, float scratched, int threads) {
  ImageBuffer out = make_buffer(cov.width, cov.height, 1);
  const size_t W = size_t(cov.width);
  parallel_rows(
      0, cov.height, threads,
      [&](int y0, int y1) {
        for (size_t i = size_t(y0) * W; i < size_t(y1) * W; ++i) {
          const float c = cov.pixels[i * size_t(cov.channels)];
          out.pixels[i] = base + (scratched - base) * c;
        }
      },
      64);
  return out;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
