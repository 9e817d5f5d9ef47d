#pragma once
// Separable Gaussian blur with the same edge modes and island-aware option as the box filter.
// The kernel has radius ceil(3 sigma) and weights exp(-i^2 / (2 sigma^2)) normalized to sum 1.
#include <vector>

#include "image/edge.h"
#include "image/island_map.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// The normalized 1-D kernel (2R+1 taps, centre at R). sigma <= 0 gives {1}.
std::vector<float> gaussian_kernel(double sigma);

ImageBuffer gaussian_filter(const ImageBuffer& src, double sigma, Edge edge, int threads = 0);
// Normalized convolution restricted to the centre texel's island; texels outside islands keep their value.
ImageBuffer gaussian_filter(const ImageBuffer& src, const IslandMap& islands, double sigma, Edge edge,
                            int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
