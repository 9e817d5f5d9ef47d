#include "image/over.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "image/buffer.h"
#include "image/parallel.h"
#include "image/srgb.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

struct Layout {
  int colour;  // 1 or 3
  bool alpha;
};

Layout layout_of(const ImageBuffer& b) {
  switch (b.channels) {
    case 1:
      return {1, false};
    case 2:
      return {1, true};
    case 3:
      return {3, false};
    case 4:
      return {3, true};
  }
  throw std::invalid_argument("over: images must have 1 to 4 channels, not " + std::to_string(b.channels));
}

void same_size(const ImageBuffer& a, const ImageBuffer& b, const char* what) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument(std::string(what) + " is " + std::to_string(a.width) + "x" +
                                std::to_string(a.height) + " but bg is " + std::to_string(b.width) + "x" +
                                std::to_string(b.height));
}

// Colour channel c of a texel (grey broadcast).
inline float colour(const float* p, const Layout& l, int c) { return l.colour == 1 ? p[0] : p[c]; }
inline float alpha(const float* p, const Layout& l) { return l.alpha ? p[l.colour] : 1.f; }

template <class AlphaFn>
ImageBuffer blend(const ImageBuffer& fg, const ImageBuffer& bg, bool premultiplied, int threads,
                  AlphaFn&& fg_alpha) {
  const Layout lf = layout_of(fg), lb = layout_of(bg);
  const int oc = std::max(lf.colour, lb.colour);
  const bool oa = lb.alpha;
  const int OC = oc + (oa ? 1 : 0);
  ImageBuffer dst = make_buffer(bg.width, bg.height, OC);
  const size_t W = size_t(bg.width);
  parallel_rows(
      0, bg.height, threads,
      [&](int y0, int y1) {
        for (int y = y0; y < y1; ++y) {
          const size_t row = size_t(y) * W;
          for (size_t x = 0; x < W; ++x) {
            const float* f = fg.pixels.data() + (row + x) * size_t(fg.channels);
            const float* b = bg.pixels.data() + (row + x) * size_t(bg.channels);
            float* o = dst.pixels.data() + (row + x) * size_t(OC);
            const float af = fg_alpha(f, lf, row + x);
            const float ab = alpha(b, lb);
            const float k = ab * (1.f - af);
            const float ao = af + k;
            if (premultiplied) {
              for (int c = 0; c < oc; ++c) o[c] = colour(f, lf, c) + colour(b, lb, c) * (1.f - af);
            } else {
              for (int c = 0; c < oc; ++c) {
                const float co = colour(f, lf, c) * af + colour(b, lb, c) * k;
                // Over an opaque bg a_o is 1 exactly (a + (1 - a) may round below 1): no division.
                o[c] = !lb.alpha ? co : ao > 0.f ? co / ao : 0.f;
              }
            }
            if (oa) o[oc] = ao;
          }
        }
      },
      32);
  return dst;
}

}  // namespace

ImageBuffer over(const ImageBuffer& fg, const ImageBuffer& bg, AlphaMode mode, int threads) {
  same_size(fg, bg, "fg");
  return blend(fg, bg, mode == AlphaMode::Premultiplied, threads,
               [](const float* f, const Layout& lf, size_t) { return alpha(f, lf); });
}

float scratch_alpha(const float* m, int mc, bool mask_is_color, float padding) {
  float red;
  if (mc >= 3) {
    if ((m[0] == 0.f && m[1] == 0.f) || (mc >= 4 && m[3] == 0.f)) return 0.f;
    red = m[0];
  } else {
    if (!(m[0] > 0.f) || (mc == 2 && m[1] == 0.f)) return 0.f;
    red = m[0];
  }
  if (mask_is_color) red = linear_to_srgb(red);
  return std::clamp(red + padding, 0.f, 1.f);
}

ImageBuffer over_masked(const ImageBuffer& fg, const ImageBuffer& bg, const ImageBuffer& mask,
                        bool mask_is_color, float padding, int threads) {
  same_size(fg, bg, "fg");
  same_size(mask, bg, "mask");
  const int mc = mask.channels;
  if (mc < 1) throw std::invalid_argument("mask has no channels");
  return blend(fg, bg, false, threads, [&](const float* f, const Layout& lf, size_t i) {
    const float a = scratch_alpha(mask.pixels.data() + i * size_t(mc), mc, mask_is_color, padding);
    return lf.alpha ? a * f[lf.colour] : a;
  });
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
