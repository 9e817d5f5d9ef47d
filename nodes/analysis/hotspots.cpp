#include "hotspots.h"

#include <cmath>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE

std::vector<Hotspot> find_hotspots(const ImageBuffer& map, const Contacts& contacts,
                                   std::span<const float> weights, const HotspotOptions& options) {
  const int w = map.width, h = map.height;
  std::vector<int> region(size_t(w) * size_t(h), -1);
  double total = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) total += std::max(0.f, map.at(x, y, 0));
  std::vector<Hotspot> out;
  if (total <= 0) return out;
  const double r = std::max(1.0, options.radius * w);
  const int ri = int(std::ceil(r));
  for (int k = 0; k < options.count; ++k) {
    // Largest unclaimed texel; ties go to the first in scan order, so the result is deterministic.
    int bx = -1, by = -1;
    float best = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (region[size_t(y) * w + x] < 0 && map.at(x, y, 0) > best) best = map.at(x, y, 0), bx = x, by = y;
    if (bx < 0) break;
    Hotspot hs;
    hs.x = bx, hs.y = by, hs.peak = best;
    hs.uv = {(bx + 0.5f) / float(w), 1.f - (by + 0.5f) / float(h)};
    double sum = 0;
    for (int y = std::max(0, by - ri); y <= std::min(h - 1, by + ri); ++y)
      for (int x = std::max(0, bx - ri); x <= std::min(w - 1, bx + ri); ++x) {
        size_t i = size_t(y) * w + x;
        if (region[i] >= 0 || double(x - bx) * (x - bx) + double(y - by) * (y - by) > r * r) continue;
        region[i] = k;
        sum += std::max(0.f, map.at(x, y, 0));
      }
    hs.share = sum / total;
    out.push_back(hs);
  }
  // 3D positions: the weighted mean of the contacts that fall in each region (tile 1001 only).
  std::vector<glm::dvec3> acc(out.size(), glm::dvec3(0));
  std::vector<double> wsum(out.size(), 0);
  for (size_t i = 0; i < contacts.size(); ++i) {
    glm::vec2 uv = contacts.uv[i];
    if (uv.x < 0 || uv.x >= 1 || uv.y < 0 || uv.y >= 1) continue;
    int x = std::min(w - 1, int(uv.x * w)), y = std::min(h - 1, int((1 - uv.y) * h));
    int k = region[size_t(y) * w + x];
    if (k < 0) continue;
    double wt = weights.empty() ? 1.0 : double(weights[i]);
    acc[size_t(k)] += glm::dvec3(contacts.position[i]) * wt;
    wsum[size_t(k)] += wt;
    out[size_t(k)].contacts++;
  }
  for (size_t k = 0; k < out.size(); ++k)
    if (wsum[k] > 0) out[k].position = glm::vec3(acc[k] / wsum[k]);
  return out;
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
