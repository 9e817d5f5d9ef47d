#pragma once
// Alpha-over compositing (Porter & Duff), and the thesis' scratch blend (figure 3.8).
//
// Channel layouts: 1 = grey, 2 = grey + alpha, 3 = RGB, 4 = RGBA (grey is broadcast to RGB when the other
// image has colour). The result has max(colour channels) colour channels, plus alpha only if bg has
// alpha (over an opaque bg the result is opaque). All blending is in linear light.
#include "texgraph/choice.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

enum class AlphaMode {
  Straight,       // colours are not multiplied by alpha (PNG convention); so is the result
  Premultiplied,  // colours are multiplied by alpha (OpenEXR convention); so is the result
};
inline constexpr Choice<AlphaMode> kAlphaModes[] = {{"straight", AlphaMode::Straight},
                                                    {"premultiplied", AlphaMode::Premultiplied}};

// fg over bg, same size (std::invalid_argument otherwise).
//   straight:      a_o = a_f + a_b (1 - a_f),  C_o = (C_f a_f + C_b a_b (1 - a_f)) / a_o  (0 where a_o = 0)
//   premultiplied: a_o = a_f + a_b (1 - a_f),  C_o = C_f + C_b (1 - a_f)
ImageBuffer over(const ImageBuffer& fg, const ImageBuffer& bg, AlphaMode mode, int threads = 0);

// The scratch alpha of one mask texel (thesis figure 3.8): a = min(red + padding, 1), and 0 where the heat
// map is empty (red and green both 0, or alpha 0). `red` is the display value the heat map shows: for a
// colour mask (mask_is_color) its linear red is sRGB-encoded first, so red = value/max as in the thesis.
// A 1-2 channel mask uses its first channel as red and is empty where it is <= 0.
float scratch_alpha(const float* mask_texel, int mask_channels, bool mask_is_color, float padding);

// The thesis blend, straight alpha: a_a = scratch_alpha(mask) (times fg's own alpha if it has one), then
// C_o = C_a a_a + C_b a_b (1 - a_a), a_o = a_a + a_b (1 - a_a), stored straight (C_o / a_o).
// All three images must have the same size.
ImageBuffer over_masked(const ImageBuffer& fg, const ImageBuffer& bg, const ImageBuffer& mask,
                        bool mask_is_color, float padding, int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
