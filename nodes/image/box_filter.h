#pragma once
// Box filter (the thesis' smoothing of the grainy histogram): the mean over the (2r+1) x (2r+1) window.
//
// Cost is independent of the radius: running sums down the columns and along the rows, fused in one
// pass over the image. Sums are kept in double with a count of non-zero texels per window, so results
// match a naive double-precision reference to float rounding, and a window with no non-zero texel gives
// exactly 0 (no drift left behind by adding and subtracting the same values).
#include "image/edge.h"
#include "image/island_map.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// Mean over the window; texels beyond the border come from the edge mode (Zero: 0, still divided by the
// full window size). Any channel count. radius 0 copies.
ImageBuffer box_filter(const ImageBuffer& src, int radius, Edge edge, int threads = 0);

// Island-aware: normalized convolution restricted to the centre texel's island. Texel p of island k gets
// the mean of the window texels that belong to island k; texels outside every island keep their value.
// `islands` must have the image's size (std::invalid_argument otherwise).
ImageBuffer box_filter(const ImageBuffer& src, const IslandMap& islands, int radius, Edge edge,
                       int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
