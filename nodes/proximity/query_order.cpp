#include "proximity/query_order.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {
namespace {

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Cells per axis for about `cells` cubic cells over a box of `extent`: a flat or thin box gets one
// cell across its thin axes, not cells of its own thinness.
std::array<uint32_t, 3> grid_for(const glm::vec3& extent, double cells) {
  std::array<int, 3> axis{0, 1, 2};
  std::sort(axis.begin(), axis.end(), [&](int a, int b) { return extent[a] > extent[b]; });
  double h = 0.0;
  for (int dims = 3; dims >= 1; --dims) {
    double measure = 1.0;
    for (int k = 0; k < dims; ++k) measure *= double(extent[axis[size_t(k)]]);
    if (!(measure > 0.0)) continue;
    h = std::pow(measure / cells, 1.0 / dims);
    if (double(extent[axis[size_t(dims - 1)]]) >= h) break;
  }
  std::array<uint32_t, 3> n{1, 1, 1};
  if (!(h > 0.0)) return n;  // all points in one place
  for (int a = 0; a < 3; ++a)
    n[size_t(a)] = uint32_t(std::clamp(std::ceil(double(extent[a]) / h), 1.0, 4096.0));
  return n;
}

}  // namespace

std::span<const uint32_t> SpatialOrder::operator()(std::span<const glm::vec3> points) {
  const size_t n = points.size();
  order_.resize(n);
  identity_ = n < kMinPoints;
  if (identity_) {
    for (size_t i = 0; i < n; ++i) order_[i] = uint32_t(i);
    return order_;
  }
  // The bounding box in a loop the compiler vectorizes; only if it is not finite (a NaN or infinite
  // point somewhere) again, skipping those.
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : points) {
    lo.x = std::min(lo.x, p.x), lo.y = std::min(lo.y, p.y), lo.z = std::min(lo.z, p.z);
    hi.x = std::max(hi.x, p.x), hi.y = std::max(hi.y, p.y), hi.z = std::max(hi.z, p.z);
  }
  const bool all_finite = finite(lo) && finite(hi) && finite(hi - lo);
  if (!all_finite) {
    lo = glm::vec3(INFINITY), hi = glm::vec3(-INFINITY);
    for (const glm::vec3& p : points)
      if (finite(p)) lo = glm::min(lo, p), hi = glm::max(hi, p);
  }
  const glm::vec3 extent = glm::max(hi - lo, glm::vec3(0.f));  // (0,0,0) if no point is finite
  // Cells of about 16 points: finer cells cost more to sort than their locality gains (measured 8 to 32
  // best on the benchmark scratchees: a 20k plate and sphere, a 1M plate).
  constexpr double kPointsPerCell = 16.0;
  constexpr double kMaxCells = double(1 << 22);
  const std::array<uint32_t, 3> g = grid_for(extent, std::min(double(n) / kPointsPerCell, kMaxCells));
  const glm::vec3 scale(extent.x > 0.f ? float(g[0]) / extent.x : 0.f,
                        extent.y > 0.f ? float(g[1]) / extent.y : 0.f,
                        extent.z > 0.f ? float(g[2]) / extent.z : 0.f);
  const glm::vec3 top(float(g[0] - 1), float(g[1] - 1), float(g[2] - 1));
  // Key 0 holds the non-finite points; a cell's key is 1 + its raster index.
  const size_t keys = size_t(g[0]) * g[1] * g[2] + 1;
  key_.resize(n);
  start_.assign(keys + 1, 0);
  const auto cell = [&](const glm::vec3& p) {
    const glm::vec3 c = glm::clamp((p - lo) * scale, glm::vec3(0.f), top);
    return 1 + uint32_t(c.x) + g[0] * (uint32_t(c.y) + g[1] * uint32_t(c.z));
  };
  if (all_finite) {
    for (size_t i = 0; i < n; ++i) key_[i] = cell(points[i]);
  } else {
    for (size_t i = 0; i < n; ++i) key_[i] = finite(points[i]) ? cell(points[i]) : 0;
  }
  for (size_t i = 0; i < n; ++i) ++start_[key_[i] + 1];
  for (size_t k = 1; k <= keys; ++k) start_[k] += start_[k - 1];
  for (size_t i = 0; i < n; ++i) order_[start_[key_[i]]++] = uint32_t(i);
  return order_;
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
