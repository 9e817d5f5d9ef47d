#pragma once
// What a report shows of an image value: per-channel statistics over every tile, and a small 8-bit
// preview whose mapping from values to grey levels is stated (data images are stretched to their range).
#include <string>
#include <vector>

#include "texgraph/image.h"

namespace graphrun {

struct ChannelStats {
  double min = 0, max = 0, mean = 0;  // over finite values; all 0 when there are none
  size_t non_finite = 0;              // NaN and infinities
  size_t nonzero = 0;
};

struct ImageStats {
  int width = 0, height = 0, channels = 0;  // of the first tile
  size_t tiles = 0;
  bool color = false;
  std::vector<ChannelStats> channel;
};

ImageStats image_stats(const texgraph::Image& image);

// The first tile box-filtered to fit max_side x max_side, with values in [0, 1]: colour images as they
// are (the PNG writer sRGB-encodes them), data images mapped from [lo, hi] to [0, 1]. An alpha channel
// (2 or 4 channels of a colour image) is kept; data images show at most three channels.
struct Thumbnail {
  texgraph::ImageBuffer pixels;
  bool srgb = false;      // encode colour channels with the sRGB curve
  double lo = 0, hi = 1;  // the values shown as black and white
};

Thumbnail make_thumbnail(const texgraph::Image& image, const ImageStats& stats, int max_side);

// Box-filters `src` to `width` x `height` (each output texel the mean of the source texels it covers,
// weighted by overlap). Non-finite values count as 0.
texgraph::ImageBuffer downsample(const texgraph::ImageBuffer& src, int width, int height);

}  // namespace graphrun
