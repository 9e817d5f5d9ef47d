#include "scene/uv_pack.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <numeric>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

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

// The skyline: the top edge of everything placed so far, as segments left to right covering [0, 1].
struct Segment {
  double x, y, w;
};

class Skyline {
 public:
  Skyline() : segs_{{0, 0, 1}} {}

  // Where a w x h box would go: the lowest top (then the leftmost x) over the segments' starts.
  // False when it fits nowhere below 1.
  bool find(double w, double h, double& best_x, double& best_y) const {
    bool found = false;
    double best_top = INFINITY;
    for (size_t i = 0; i < segs_.size(); ++i) {
      const double x = segs_[i].x;
      if (x + w > 1 + 1e-12) break;
      double y = 0;
      for (size_t j = i; j < segs_.size() && segs_[j].x < x + w - 1e-15; ++j) y = std::max(y, segs_[j].y);
      if (y + h > 1 + 1e-12) continue;
      if (y + h < best_top) best_top = y + h, best_x = x, best_y = y, found = true;
    }
    return found;
  }

  void place(double x, double y, double w, double h) {
    std::vector<Segment> next;
    next.reserve(segs_.size() + 2);
    const double end = x + w;
    bool inserted = false;
    for (const Segment& s : segs_) {
      const double s_end = s.x + s.w;
      if (s_end <= x || s.x >= end) {
        if (s.x >= end && !inserted) next.push_back({x, y + h, w}), inserted = true;
        next.push_back(s);
        continue;
      }
      if (s.x < x) next.push_back({s.x, s.y, x - s.x});
      if (!inserted) next.push_back({x, y + h, w}), inserted = true;
      if (s_end > end) next.push_back({end, s.y, s_end - end});
    }
    if (!inserted) next.push_back({x, y + h, w});
    segs_.clear();
    for (const Segment& s : next) {  // neighbours at one height become one segment
      if (!segs_.empty() && segs_.back().y == s.y)
        segs_.back().w = s.x + s.w - segs_.back().x;
      else if (s.w > 0)
        segs_.push_back(s);
    }
  }

 private:
  std::vector<Segment> segs_;
};

// Places the rectangles in `order`, each upright or turned, wherever its top ends lowest; false when
// one does not fit.
bool skyline_fit(const std::vector<glm::dvec2>& sizes, const std::vector<size_t>& order, double scale,
                 double padding, RectanglePacking* out) {
  Skyline sky;
  for (size_t i : order) {
    const double w = sizes[i].x * scale + padding, h = sizes[i].y * scale + padding;
    double x = 0, y = 0, xt = 0, yt = 0;
    const bool upright = sky.find(w, h, x, y);
    const bool turned = w != h && sky.find(h, w, xt, yt);
    if (!upright && !turned) return false;
    const bool turn = turned && (!upright || yt + w < y + h || (yt + w == y + h && xt < x));
    if (turn) x = xt, y = yt;
    sky.place(x, y, turn ? h : w, turn ? w : h);
    if (out) out->position[i] = {x + padding / 2, y + padding / 2}, out->turned[i] = turn;
  }
  return true;
}

// Shelves of width 1, filled left to right in `order`, upright; false when the result is taller than 1.
// Linear time, so it also serves layouts of many thousands of charts, where the skyline's search
// grows too slow.
bool shelf_fit(const std::vector<glm::dvec2>& sizes, const std::vector<size_t>& order, double scale,
               double padding, RectanglePacking* out) {
  double x = 0, y = 0, shelf = 0;
  for (size_t i : order) {
    const double w = sizes[i].x * scale + padding, h = sizes[i].y * scale + padding;
    if (w > 1) return false;
    if (x + w > 1) x = 0, y += shelf, shelf = 0;
    if (y + h > 1) return false;
    if (out) out->position[i] = {x + padding / 2, y + padding / 2}, out->turned[i] = false;
    x += w;
    shelf = std::max(shelf, h);
  }
  return true;
}

constexpr size_t kMaxSkylineRectangles = 2000;

}  // namespace

RectanglePacking pack_rectangles(const std::vector<glm::dvec2>& sizes, double padding) {
  RectanglePacking out;
  out.position.assign(sizes.size(), glm::dvec2(0));
  out.turned.assign(sizes.size(), false);
  if (sizes.empty()) return out;
  // Orderings tried: tallest first, longest side first, largest area first (ties by index).
  std::vector<std::vector<size_t>> orders;
  std::vector<size_t> shelf_order(sizes.size());  // the shelves' own: tallest first as they stand
  std::iota(shelf_order.begin(), shelf_order.end(), size_t(0));
  std::sort(shelf_order.begin(), shelf_order.end(), [&](size_t a, size_t b) {
    if (sizes[a].y != sizes[b].y) return sizes[a].y > sizes[b].y;
    if (sizes[a].x != sizes[b].x) return sizes[a].x > sizes[b].x;
    return a < b;
  });
  for (int key = 0; key < 3; ++key) {
    std::vector<size_t> order(sizes.size());
    std::iota(order.begin(), order.end(), size_t(0));
    auto value = [&](size_t i) {
      const glm::dvec2 s = sizes[i];
      return key == 0   ? std::make_pair(std::min(s.x, s.y), std::max(s.x, s.y))
             : key == 1 ? std::make_pair(std::max(s.x, s.y), std::min(s.x, s.y))
                        : std::make_pair(s.x * s.y, std::max(s.x, s.y));
    };
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return value(a) > value(b); });
    if (std::find(orders.begin(), orders.end(), order) == orders.end()) orders.push_back(std::move(order));
  }
  double largest = 0, area = 0;
  for (const glm::dvec2& s : sizes) largest = std::max({largest, s.x, s.y}), area += s.x * s.y;
  padding = std::max(padding, 0.0);
  // Candidates: the shelves, then (for up to kMaxSkylineRectangles) the skyline in each ordering.
  struct Candidate {
    bool skyline;
    const std::vector<size_t>* order;
  };
  std::vector<Candidate> candidates = {{false, &shelf_order}};
  if (sizes.size() <= kMaxSkylineRectangles)
    for (const auto& o : orders) candidates.push_back({true, &o});
  auto fit = [&](const Candidate& c, double scale, RectanglePacking* result) {
    return c.skyline ? skyline_fit(sizes, *c.order, scale, padding, result)
                     : shelf_fit(sizes, *c.order, scale, padding, result);
  };
  while (padding > 0 && !fit(candidates[0], 0, nullptr)) padding /= 2;
  out.padding = padding;
  if (!(largest > 0)) {  // only points: lay them out at scale 1
    out.scale = 1;
    fit(candidates[0], 1, &out);
    return out;
  }
  // The scale is at most what the largest rectangle or the total area allows; bisect below that.
  // The largest scale wins; ties go to the earlier candidate.
  size_t best = 0;
  double best_scale = -1;
  for (size_t k = 0; k < candidates.size(); ++k) {
    double hi = std::min(1 / largest, 1 / std::sqrt(area)), lo = 0;
    if (fit(candidates[k], hi, nullptr)) lo = hi;
    while (hi - lo > 1e-3 * hi) {
      const double mid = 0.5 * (lo + hi);
      (fit(candidates[k], mid, nullptr) ? lo : hi) = mid;
    }
    if (lo > best_scale) best_scale = lo, best = k;
  }
  out.scale = best_scale;
  fit(candidates[best], out.scale, &out);
  return out;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
