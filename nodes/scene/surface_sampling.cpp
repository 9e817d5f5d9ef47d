#include "scene/surface_sampling.h"

#include <algorithm>
#include <cmath>

#include "scene/noise.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

size_t surface_point_count(double area, double density) {
  if (!(area > 0) || !(density > 0)) return 0;
  const double n = std::round(area * density);
  return n < 1 ? 1 : size_t(n);
}

std::vector<SurfacePoint> sample_surface(const std::vector<AreaTriangle>& tris, size_t count, uint64_t seed) {
  std::vector<SurfacePoint> out;
  std::vector<double> cdf(tris.size());
  double total = 0;
  for (size_t i = 0; i < tris.size(); ++i) {
    total += std::max(0.0, tris[i].area);
    cdf[i] = total;
  }
  if (!(total > 0) || count == 0) return out;
  out.reserve(count);
  // R2 sequence (Roberts 2018): generalized golden ratio steps, rotated by a seeded offset.
  const double g = 1.32471795724474602596;
  const double a1 = 1.0 / g, a2 = 1.0 / (g * g);
  const double off1 = unit_from_hash(mix64(seed ^ 0xA5A5A5A5ull)),
               off2 = unit_from_hash(mix64(seed ^ 0x5A5A5A5Aull));
  const uint64_t jitter_seed = mix64(seed + 0x1234567ull);
  for (size_t i = 0; i < count; ++i) {
    const double jitter = unit_from_hash(mix64(jitter_seed ^ uint64_t(i)));
    const double target = (double(i) + jitter) / double(count) * total;
    size_t t = size_t(std::upper_bound(cdf.begin(), cdf.end(), target) - cdf.begin());
    if (t >= tris.size()) t = tris.size() - 1;
    while (t > 0 && tris[t].area <= 0) --t;  // never land on a degenerate triangle
    double u = off1 + a1 * double(i), v = off2 + a2 * double(i);
    u -= std::floor(u);
    v -= std::floor(v);
    if (u + v > 1) {  // fold the unit square onto the triangle: uniform, keeps the sequence's spread
      u = 1 - u;
      v = 1 - v;
    }
    out.push_back({tris[t].part, tris[t].v, glm::dvec3(1 - u - v, u, v)});
  }
  return out;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
