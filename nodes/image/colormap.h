#pragma once
// Scalar image -> RGBA heat map (thesis figure 3.7) and the normalization that maps values to [0, 1].
//
// The ramps are display values: the thesis' red = value/max, green = 1 - red, blue = 0 is what the written
// 8-bit PNG must show. Colour images are linear light inside texgraph, so the display colour is decoded
// with the sRGB curve (srgb_to_linear); image.write encodes it back, and the PNG shows round(255 * v/max)
// in red exactly. Texels whose value is <= 0 (or NaN) are (0, 0, 0, 0): no colour, transparent; every
// other texel has alpha 1.
#include <array>
#include <string>
#include <vector>

#include "texgraph/choice.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

enum class ColormapName { Thesis, Viridis, Inferno, Magma, Turbo };
enum class Normalize {
  Max,         // the largest value (the thesis)
  Percentile,  // nearest-rank percentile of the positive texels: one hot texel cannot wash out the rest
  Fixed,       // a given value
};

inline constexpr Choice<ColormapName> kColormaps[] = {{"thesis", ColormapName::Thesis},
                                                      {"viridis", ColormapName::Viridis},
                                                      {"inferno", ColormapName::Inferno},
                                                      {"magma", ColormapName::Magma},
                                                      {"turbo", ColormapName::Turbo}};
inline constexpr Choice<Normalize> kNormalizations[] = {
    {"max", Normalize::Max}, {"percentile", Normalize::Percentile}, {"fixed", Normalize::Fixed}};

// Display-referred colour of t (clamped to [0, 1]).
TEXGRAPH_API std::array<float, 3> colormap_display(ColormapName map, float t);

// The value that maps to t = 1, over channel 0 of all tiles. Max: the largest value; Percentile: the value
// of rank ceil(p/100 * n) among the n positive texels (p in [0, 100]); Fixed: `fixed`. 0 if no texel is
// positive (Max/Percentile).
TEXGRAPH_API double normalization(const std::vector<const ImageBuffer*>& tiles, Normalize mode,
                                  double percentile, double fixed, int threads = 0);

// RGBA linear-light heat map of channel 0 of `src` with t = clamp(value / norm, 0, 1).
ImageBuffer colormap(const ImageBuffer& src, ColormapName map, double norm, int threads = 0);

// Makes every texel of an RGBA heat map transparent and colourless where `mask` (channel 0) is <= 0:
// with the raw histogram as mask, the heat map of a smoothed histogram is transparent exactly where no
// contact landed. Returns false (and changes nothing) if the sizes differ.
bool apply_contact_mask(ImageBuffer& rgba, const ImageBuffer& mask);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
