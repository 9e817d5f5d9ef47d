#pragma once
// Desaturate then contrast: the thesis' bump map made by hand in an image editor (section 3.4), as a
// 1-channel height image in [0, 1].
#include "texgraph/choice.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// Rec. 709 / sRGB luminance weights.
inline constexpr float kLumaR = 0.2126f, kLumaG = 0.7152f, kLumaB = 0.0722f;

enum class LumaSpace {
  Srgb,  // luminance of the sRGB-encoded (display) values, as an editor desaturating the image does (thesis)
  Linear,  // luminance of the linear-light values (physically meaningful relative luminance)
};
inline constexpr Choice<LumaSpace> kLumaSpaces[] = {{"srgb", LumaSpace::Srgb}, {"linear", LumaSpace::Linear}};

// L = 0.2126 R + 0.7152 G + 0.0722 B (grey images: the grey value; alpha is ignored), taken of the
// encoded values when `space` is Srgb and the image is a colour image (data images are used as they are);
// then out = clamp((L - pivot) * contrast + pivot, 0, 1) (MaterialX `contrast`), inverted (1 - out) if
// `invert` (so bright scratches become grooves).
ImageBuffer desaturate_contrast(const ImageBuffer& src, bool src_is_color, LumaSpace space, float contrast,
                                float pivot, bool invert = false, int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
