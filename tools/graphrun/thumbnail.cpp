#include "thumbnail.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace graphrun {

ImageStats image_stats(const texgraph::Image& image) {
  ImageStats s;
  s.tiles = image.tiles.size();
  s.color = image.role == texgraph::ImageRole::Color;
  if (image.tiles.empty()) return s;
  const auto& first = image.first();
  s.width = first.width, s.height = first.height, s.channels = first.channels;
  const int c = first.channels;
  std::vector<double> lo(size_t(c), std::numeric_limits<double>::infinity()), hi(size_t(c), -lo[0]),
      sum(size_t(c), 0);
  std::vector<size_t> finite(size_t(c), 0), nonzero(size_t(c), 0), bad(size_t(c), 0);
  for (auto& tile : image.tiles) {
    const auto& b = tile.buffer;
    if (b.channels != c) continue;  // tiles of one image share their channel count
    const size_t n = b.pixels.size();
    for (size_t i = 0; i < n; ++i) {
      const size_t ch = i % size_t(c);
      const float v = b.pixels[i];
      if (!std::isfinite(v)) {
        ++bad[ch];
        continue;
      }
      lo[ch] = std::min(lo[ch], double(v)), hi[ch] = std::max(hi[ch], double(v));
      sum[ch] += v, ++finite[ch], nonzero[ch] += v != 0.f;
    }
  }
  for (size_t ch = 0; ch < size_t(c); ++ch) {
    ChannelStats cs;
    if (finite[ch]) cs.min = lo[ch], cs.max = hi[ch], cs.mean = sum[ch] / double(finite[ch]);
    cs.non_finite = bad[ch], cs.nonzero = nonzero[ch];
    s.channel.push_back(cs);
  }
  return s;
}

texgraph::ImageBuffer downsample(const texgraph::ImageBuffer& src, int width, int height) {
  texgraph::ImageBuffer out(width, height, src.channels, 0.f);
  const double sx = double(src.width) / width, sy = double(src.height) / height;
  std::vector<double> acc(size_t(src.channels));
  for (int y = 0; y < height; ++y) {
    const double y0 = y * sy, y1 = (y + 1) * sy;
    for (int x = 0; x < width; ++x) {
      const double x0 = x * sx, x1 = (x + 1) * sx;
      std::fill(acc.begin(), acc.end(), 0.0);
      double total = 0;
      for (int j = int(y0); j < std::min(src.height, int(std::ceil(y1))); ++j) {
        const double wy = std::min(y1, j + 1.0) - std::max(y0, double(j));
        for (int i = int(x0); i < std::min(src.width, int(std::ceil(x1))); ++i) {
          const double w = wy * (std::min(x1, i + 1.0) - std::max(x0, double(i)));
          if (w <= 0) continue;
          total += w;
          for (int c = 0; c < src.channels; ++c) {
            const float v = src.at(i, j, c);
            acc[size_t(c)] += std::isfinite(v) ? w * v : 0.0;
          }
        }
      }
      for (int c = 0; c < src.channels; ++c)
        out.at(x, y, c) = total > 0 ? float(acc[size_t(c)] / total) : 0.f;
    }
  }
  return out;
}

Thumbnail make_thumbnail(const texgraph::Image& image, const ImageStats& stats, int max_side) {
  Thumbnail t;
  if (image.tiles.empty()) return t;
  const auto& src = image.first();
  const double scale = std::min(1.0, double(max_side) / std::max(src.width, src.height));
  const int w = std::max(1, int(std::lround(src.width * scale))),
            h = std::max(1, int(std::lround(src.height * scale)));
  texgraph::ImageBuffer small = downsample(src, w, h);
  if (stats.color) {
    t.srgb = true;
    for (auto& v : small.pixels) v = std::clamp(v, 0.f, 1.f);
    t.pixels = std::move(small);
    return t;
  }
  const int shown = std::min(src.channels, 3) == 2 ? 1 : std::min(src.channels, 3);
  double lo = 0, hi = 0;
  for (int c = 0; c < shown; ++c)
    lo = std::min(lo, stats.channel[size_t(c)].min), hi = std::max(hi, stats.channel[size_t(c)].max);
  if (hi <= 1 && lo >= 0) hi = 1;  // already a [0, 1] map (height, normal, mask): show it unstretched
  if (hi <= lo) hi = lo + 1;
  t.lo = lo, t.hi = hi;
  t.pixels = texgraph::ImageBuffer(w, h, shown);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < shown; ++c)
        t.pixels.at(x, y, c) = float(std::clamp((small.at(x, y, c) - lo) / (hi - lo), 0.0, 1.0));
  return t;
}

}  // namespace graphrun
