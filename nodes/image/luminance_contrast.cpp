#include "image/luminance_contrast.h"

#include <algorithm>
#include <stdexcept>

#include "image/buffer.h"
#include "image/parallel.h"
#include "image/srgb.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

ImageBuffer desaturate_contrast(const ImageBuffer& src, bool src_is_color, LumaSpace space, float contrast,
                                float pivot, bool invert, int threads) {
  const int C = src.channels;
  if (C < 1) throw std::invalid_argument("image has no channels");
  const bool rgb = C >= 3;
  const bool encode = src_is_color && space == LumaSpace::Srgb;
  ImageBuffer dst = make_buffer(src.width, src.height, 1);
  const size_t W = size_t(src.width);
  parallel_rows(
      0, src.height, threads,
      [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const float* in = src.pixels.data() + size_t(y) * W * size_t(C);
          float* out = dst.pixels.data() + size_t(y) * W;
          for (size_t x = 0; x < W; ++x) {
            const float* p = in + x * size_t(C);
            float L;
            if (rgb) {
              float r = p[0], g = p[1], b = p[2];
              if (encode) {
                r = linear_to_srgb(r);
                g = linear_to_srgb(g);
                b = linear_to_srgb(b);
              }
              L = kLumaR * r + kLumaG * g + kLumaB * b;
            } else {
              L = encode ? linear_to_srgb(p[0]) : p[0];
            }
            float v = std::clamp((L - pivot) * contrast + pivot, 0.f, 1.f);
            out[x] = invert ? 1.f - v : v;
          }
        }
      },
      32);
  return dst;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
