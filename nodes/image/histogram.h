#pragma once
// Contacts binned into texel grids, one grid per UDIM tile (thesis figure 3.6, generalized).
//
// Texel convention (common brief): texel (x, y), row 0 at the top, covers u in [x/W, (x+1)/W) and
// v in [1-(y+1)/H, 1-y/H) of its tile; a contact at (u, v) belongs to tile 1001 + floor(u) + 10 floor(v).
// Contacts with u outside [0, 10), v outside [0, 100) or NaN coordinates are dropped (and counted).
//
// Determinism: every texel accumulates its contributions in contact order (each row band is owned by
// one task), so results are identical for any thread count and equal a plain serial loop.
#include <cstddef>
#include <vector>

#include "texgraph/contacts.h"
#include "texgraph/image.h"

namespace texgraph::imaging {

enum class HistWeight { Count, Depth, Wear };
enum class Splat {
  Nearest,   // the thesis: the whole weight into the texel containing the contact
  Bilinear,  // split over the 4 texels around the contact by bilinear weights (texel centres)
  Segment,   // spread along the stroke from Contacts::previous[i] to the contact, by length inside each texel
};

struct HistogramParams {
  int width = 1024, height = 1024;
  HistWeight weight = HistWeight::Count;
  Splat splat = Splat::Nearest;
  bool direction = true;  // also build the direction map
};

struct HistogramResult {
  // Sorted by udim, always containing 1001. image: 1 channel (sum of weights).
  std::vector<ImageTile> image;
  // Same tiles, 2 channels: sum of w * (cos 2t, sin 2t) where t is the angle of Contacts::direction from +U
  // towards +V (UV space, V up). The axial mean direction of a texel is 0.5 * atan2(ch1, ch0); its length
  // divided by the weight sum is the coherence (1 = all contacts slid the same way). Contacts without a
  // direction ((0,0)) add nothing. Empty if params.direction is false.
  std::vector<ImageTile> direction;
  size_t dropped = 0;  // contacts outside the UDIM range
};

// Tile and texel of a UV; false if outside the UDIM range. Computed in double so that u = x/W exactly
// (representable) lands in texel x.
bool texel_of(float u, float v, int width, int height, int& udim, int& x, int& y);

// Throws std::invalid_argument if a weight array is missing or the resolution is not positive.
HistogramResult histogram(const Contacts& contacts, const HistogramParams& params, int threads = 0);

}  // namespace texgraph::imaging
