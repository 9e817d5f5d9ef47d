#pragma once
// How deep the scratcher pressed into the surface, per texel, as a value in [0, 1] for the groove depth
// of procedural scratches.
//
// From two histograms of the same contacts: the sum of their depths (weight "depth": threshold -
// distance) and their count. Both are box-averaged over `radius` texels before the division, so a texel
// next to the track (where the smoothed wear starts strokes) gets its neighbours' mean depth, not 0.
// The mean is divided by its `percentile`-th percentile over the texels with contacts (nearest rank),
// so a few deep texels do not make everything else shallow; the result is clamped to 1, and 0 where
// no contact is within the radius.
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// Throws std::invalid_argument if the two images differ in size or are not 1-channel-or-more.
ImageBuffer contact_depth_map(const ImageBuffer& depth_sum, const ImageBuffer& counts, int radius,
                              double percentile = 99.5, int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
