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
constexpr float colour(const float* p, const Layout& l, int c) { return l.colour == 1 ? p[0] : p[c]; }
constexpr float alpha(const float* p, const Layout& l) { return l.alpha ? p[l.colour] : 1.f; }

// One texel. The layouts are template parameters so that the per-channel branches on them vanish from
// the loop, where they cost more than the blend itself.
template <int FC, bool FA, int BC, bool BA, bool Premultiplied, class AlphaFn>
void blend_rows(const ImageBuffer& fg, const ImageBuffer& bg, ImageBuffer& dst, int y0, int y1,
                AlphaFn& fg_alpha) {
  constexpr Layout lf{FC, FA}, lb{BC, BA};
  constexpr int oc = FC > BC ? FC : BC, OC = oc + (BA ? 1 : 0), FN = FC + FA, BN = BC + BA;
  const size_t W = size_t(bg.width);
  for (int y = y0; y < y1; ++y) {
    const size_t row = size_t(y) * W;
    const float* f = fg.pixels.data() + row * FN;
    const float* b = bg.pixels.data() + row * BN;
    float* o = dst.pixels.data() + row * OC;
    for (size_t x = 0; x < W; ++x, f += FN, b += BN, o += OC) {
      const float af = fg_alpha(f, lf, row + x);
      const float ab = alpha(b, lb);
      const float k = ab * (1.f - af);
      const float ao = af + k;
      for (int c = 0; c < oc; ++c) {
        if constexpr (Premultiplied) {
          o[c] = colour(f, lf, c) + colour(b, lb, c) * (1.f - af);
        } else {
          const float co = colour(f, lf, c) * af + colour(b, lb, c) * k;
          // Over an opaque bg a_o is 1 exactly (a + (1 - a) may round below 1): no division.
          o[c] = !BA ? co : ao > 0.f ? co / ao : 0.f;
        }
      }
      if constexpr (BA) o[oc] = ao;
    }
  }
}

template <int FC, bool FA, bool Premultiplied, class AlphaFn>
void blend_bg(const Layout& lb, const ImageBuffer& fg, const ImageBuffer& bg, ImageBuffer& dst, int y0,
              int y1, AlphaFn& a) {
  if (lb.colour == 1)
    lb.alpha ? blend_rows<FC, FA, 1, true, Premultiplied>(fg, bg, dst, y0, y1, a)
             : blend_rows<FC, FA, 1, false, Premultiplied>(fg, bg, dst, y0, y1, a);
  else
    lb.alpha ? blend_rows<FC, FA, 3, true, Premultiplied>(fg, bg, dst, y0, y1, a)
             : blend_rows<FC, FA, 3, false, Premultiplied>(fg, bg, dst, y0, y1, a);
}

template <bool Premultiplied, class AlphaFn>
void blend_layouts(const Layout& lf, const Layout& lb, const ImageBuffer& fg, const ImageBuffer& bg,
                   ImageBuffer& dst, int y0, int y1, AlphaFn& a) {
  if (lf.colour == 1)
    lf.alpha ? blend_bg<1, true, Premultiplied>(lb, fg, bg, dst, y0, y1, a)
             : blend_bg<1, false, Premultiplied>(lb, fg, bg, dst, y0, y1, a);
  else
    lf.alpha ? blend_bg<3, true, Premultiplied>(lb, fg, bg, dst, y0, y1, a)
             : blend_bg<3, false, Premultiplied>(lb, fg, bg, dst, y0, y1, a);
}

template <class AlphaFn>
ImageBuffer blend(const ImageBuffer& fg, const ImageBuffer& bg, bool premultiplied, int threads,
                  AlphaFn&& fg_alpha) {
  const Layout lf = layout_of(fg), lb = layout_of(bg);
  const int oc = std::max(lf.colour, lb.colour);
  const int OC = oc + (lb.alpha ? 1 : 0);
  ImageBuffer dst = make_buffer(bg.width, bg.height, OC);
  parallel_rows(
      0, bg.height, threads,
      [&](int y0, int y1) {
        if (premultiplied)
          blend_layouts<true>(lf, lb, fg, bg, dst, y0, y1, fg_alpha);
        else
          blend_layouts<false>(lf, lb, fg, bg, dst, y0, y1, fg_alpha);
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
