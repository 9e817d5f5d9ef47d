#include "scene/uv_pack.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <numeric>

namespace texgraph::scene {

namespace {

double cross(glm::dvec2 o, glm::dvec2 a, glm::dvec2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain; counter-clockwise, no repeated points.
std::vector<glm::dvec2> convex_hull(std::vector<glm::dvec2> p) {
  std::sort(p.begin(), p.end(),
            [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<glm::dvec2> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

glm::dvec2 orient_to_bounding_rectangle(std::vector<glm::dvec2>& points) {
  if (points.empty()) return {0, 0};
  // The minimum-area rectangle has a side on a hull edge (Freeman and Shapira 1975): try each.
  const std::vector<glm::dvec2> hull = convex_hull(points);
  glm::dvec2 best_axis(1, 0);
  if (hull.size() == 2 && hull[1] != hull[0])  // collinear points (a degenerate triangle): along their line
    best_axis = (hull[1] - hull[0]) / std::hypot(hull[1].x - hull[0].x, hull[1].y - hull[0].y);
  double best_area = INFINITY;
  for (size_t i = 0; i < hull.size() && hull.size() >= 3; ++i) {
    glm::dvec2 e = hull[(i + 1) % hull.size()] - hull[i];
    const double len = std::hypot(e.x, e.y);
    if (!(len > 0)) continue;
    e /= len;
    double lo_u = INFINITY, hi_u = -INFINITY, lo_v = INFINITY, hi_v = -INFINITY;
    for (const glm::dvec2& q : hull) {
      const double u = q.x * e.x + q.y * e.y, v = -q.x * e.y + q.y * e.x;
      lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u), lo_v = std::min(lo_v, v), hi_v = std::max(hi_v, v);
    }
    const double area = (hi_u - lo_u) * (hi_v - lo_v);
    if (area < best_area * (1 - 1e-9))
      best_area = area, best_axis = (hi_u - lo_u >= hi_v - lo_v) ? e : glm::dvec2(-e.y, e.x);
  }
  glm::dvec2 lo(INFINITY), hi(-INFINITY);
  for (glm::dvec2& q : points) {
    q = {q.x * best_axis.x + q.y * best_axis.y, -q.x * best_axis.y + q.y * best_axis.x};
    lo = glm::min(lo, q), hi = glm::max(hi, q);
  }
  for (glm::dvec2& q : points) q -= lo;
  return hi - lo;
}

namespace {

// Shelves of width 1, filled left to right in `order`; false when the result is taller than 1.
bool shelf_fit(const std::vector<glm::dvec2>& sizes, const std::vector<size_t>& order, double scale,
               double padding, std::vector<glm::dvec2>* position) {
  double x = 0, y = 0, shelf = 0;
  for (size_t i : order) {
    const double w = sizes[i].x * scale + padding, h = sizes[i].y * scale + padding;
    if (w > 1) return false;
    if (x + w > 1) x = 0, y += shelf, shelf = 0;
    if (y + h > 1) return false;
    if (position) (*position)[i] = {x + padding / 2, y + padding / 2};
    x += w;
    shelf = std::max(shelf, h);
  }
  return true;
}

}  // namespace

ShelfPacking pack_rectangles(const std::vector<glm::dvec2>& sizes, double padding) {
  ShelfPacking out;
  out.position.assign(sizes.size(), glm::dvec2(0));
  if (sizes.empty()) return out;
  std::vector<size_t> order(sizes.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (sizes[a].y != sizes[b].y) return sizes[a].y > sizes[b].y;
    if (sizes[a].x != sizes[b].x) return sizes[a].x > sizes[b].x;
    return a < b;
  });
  double largest = 0, area = 0;
  for (const glm::dvec2& s : sizes) largest = std::max({largest, s.x, s.y}), area += s.x * s.y;
  padding = std::max(padding, 0.0);
  while (padding > 0 && !shelf_fit(sizes, order, 0, padding, nullptr)) padding /= 2;
  if (!(largest > 0)) {  // only points: lay them out at scale 1
    out.scale = 1;
  } else {
    // The scale is at most what the largest rectangle or the total area allows; bisect below that.
    double hi = std::min(1 / largest, 1 / std::sqrt(area)), lo = 0;
    if (shelf_fit(sizes, order, hi, padding, nullptr)) lo = hi;
    while (hi - lo > 1e-3 * hi) {
      const double mid = 0.5 * (lo + hi);
      (shelf_fit(sizes, order, mid, padding, nullptr) ? lo : hi) = mid;
    }
    out.scale = lo;
  }
  out.padding = padding;
  shelf_fit(sizes, order, out.scale, padding, &out.position);
  return out;
}

}  // namespace texgraph::scene
