#include "image/contact_depth.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "image/box_filter.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

ImageBuffer contact_depth_map(const ImageBuffer& depth_sum, const ImageBuffer& counts, int radius,
                              double percentile, int threads) {
  if (depth_sum.width != counts.width || depth_sum.height != counts.height)
    throw std::invalid_argument("the depth and count histograms differ in size");
  if (depth_sum.channels < 1 || counts.channels < 1 || depth_sum.width <= 0 || depth_sum.height <= 0)
    throw std::invalid_argument("the depth or count histogram is empty");
  const int W = depth_sum.width, H = depth_sum.height;
  ImageBuffer d(W, H, 1), n(W, H, 1);
  for (size_t i = 0; i < size_t(W) * size_t(H); ++i) {
    d.pixels[i] = depth_sum.pixels[i * size_t(depth_sum.channels)];
    n.pixels[i] = counts.pixels[i * size_t(counts.channels)];
  }
  if (radius > 0) {
    d = box_filter(d, radius, Edge::Wrap, threads);
    n = box_filter(n, radius, Edge::Wrap, threads);
  }
  ImageBuffer out(W, H, 1);
  std::vector<float> present;
  for (size_t i = 0; i < out.pixels.size(); ++i)
    if (n.pixels[i] > 0.f && d.pixels[i] > 0.f) {
      out.pixels[i] = d.pixels[i] / n.pixels[i];
      present.push_back(out.pixels[i]);
    }
  if (present.empty()) return out;
  // Nearest rank: the smallest value with at least percentile% of the values at or below it.
  const double q = std::clamp(percentile, 0.0, 100.0) / 100.0;
  const size_t rank = std::max<size_t>(1, size_t(std::ceil(q * double(present.size()))));
  std::nth_element(present.begin(), present.begin() + std::ptrdiff_t(rank - 1), present.end());
  const float top = present[rank - 1];
  for (float& v : out.pixels) v = top > 0.f ? std::min(1.f, v / top) : 0.f;
  return out;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
