#pragma once
// Edge padding: texels outside the UV islands take values from the islands so that mipmaps and bilinear
// lookups near island borders do not mix in the background (seams). Island texels are never changed.
#include <cstdint>
#include <vector>

#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// inside[i] != 0 marks island texels (size width * height of src).
// pixels > 0: each outside texel within `pixels` (Euclidean) of an island texel copies its nearest island
//   texel (exact nearest by a separable distance transform, O(texels) whatever `pixels` is; ties go to
//   the smaller column, then the smaller row); farther texels keep their value.
// pixels == 0: every outside texel is filled by OpenImageIO's push-pull hole filling
//   (ImageBufAlgo::fillholes_pushpull), a smooth extrapolation of the islands.
// An image without any island texel is returned unchanged.
ImageBuffer dilate(const ImageBuffer& src, const std::vector<uint8_t>& inside, int pixels, int threads = 0);

// For each texel the index (y * W + x) of its nearest inside texel and the squared distance to it, or
// -1 / -1 when there is no inside texel. Exposed for tests.
struct NearestMap {
  std::vector<int64_t> index;
  std::vector<int64_t> dist2;
};
NearestMap nearest_inside(const std::vector<uint8_t>& inside, int width, int height, int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
