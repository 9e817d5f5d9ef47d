#pragma once
// Closest point on a triangle to a point (Ericson, Real-Time Collision Detection, 5.1.5): the
// Voronoi region of the query decides vertex, edge or face, so no square root and no clamping of
// barycentrics after the fact. Float on purpose (it is the inner loop of every proximity query), but in
// double for slivers, where float region tests go wrong (closest_on_prepared).
#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

struct TrianglePoint {
  glm::vec3 point;  // closest point
  float b1, b2;     // barycentric weights of vertices b and c (a has 1 - b1 - b2)
};

namespace detail {

template <class T>
struct TrianglePointT {
  glm::vec<3, T> point;
  T b1, b2;
};

// Closest point on segment a-b, as weight t of b.
template <class T>
T closest_on_segment(const glm::vec<3, T>& p, const glm::vec<3, T>& a, const glm::vec<3, T>& b) {
  const glm::vec<3, T> ab = b - a;
  const T len2 = glm::dot(ab, ab);
  if (!(len2 > T(0))) return T(0);
  const T t = glm::dot(p - a, ab) / len2;
  return t < T(0) ? T(0) : (t > T(1) ? T(1) : t);
}

// Degenerate (zero-area) triangles: the closest of the three edges, so slivers still count.
template <class T>
TrianglePointT<T> closest_on_degenerate(const glm::vec<3, T>& p, const glm::vec<3, T>& a,
                                        const glm::vec<3, T>& b, const glm::vec<3, T>& c) {
  const T tab = closest_on_segment(p, a, b), tac = closest_on_segment(p, a, c),
          tbc = closest_on_segment(p, b, c);
  const glm::vec<3, T> qab = a + tab * (b - a), qac = a + tac * (c - a), qbc = b + tbc * (c - b);
  const T dab = glm::dot(p - qab, p - qab), dac = glm::dot(p - qac, p - qac),
          dbc = glm::dot(p - qbc, p - qbc);
  if (dab <= dac && dab <= dbc) return {qab, tab, T(0)};
  if (dac <= dbc) return {qac, T(0), tac};
  return {qbc, T(1) - tbc, tbc};
}

template <class T>
TrianglePointT<T> closest_on_triangle(const glm::vec<3, T>& p, const glm::vec<3, T>& a,
                                      const glm::vec<3, T>& b, const glm::vec<3, T>& c) {
  using V = glm::vec<3, T>;
  const V ab = b - a, ac = c - a, ap = p - a;
  const T d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= T(0) && d2 <= T(0)) return {a, T(0), T(0)};
  const V bp = p - b;
  const T d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= T(0) && d4 <= d3) return {b, T(1), T(0)};
  const T vc = d1 * d4 - d3 * d2;
  if (vc <= T(0) && d1 >= T(0) && d3 <= T(0)) {
    if (!(d1 - d3 > T(0))) return closest_on_degenerate(p, a, b, c);  // a == b
    const T v = d1 / (d1 - d3);
    return {a + v * ab, v, T(0)};
  }
  const V cp = p - c;
  const T d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= T(0) && d5 <= d6) return {c, T(0), T(1)};
  const T vb = d5 * d2 - d1 * d6;
  if (vb <= T(0) && d2 >= T(0) && d6 <= T(0)) {
    if (!(d2 - d6 > T(0))) return closest_on_degenerate(p, a, b, c);  // a == c
    const T w = d2 / (d2 - d6);
    return {a + w * ac, T(0), w};
  }
  const T va = d3 * d6 - d5 * d4;
  if (va <= T(0) && (d4 - d3) >= T(0) && (d5 - d6) >= T(0)) {
    const T len2 = (d4 - d3) + (d5 - d6);
    if (!(len2 > T(0))) return closest_on_degenerate(p, a, b, c);  // b == c
    const T w = (d4 - d3) / len2;
    return {b + w * (c - b), T(1) - w, w};
  }
  const T sum = va + vb + vc;
  if (!(sum > T(0))) return closest_on_degenerate(p, a, b, c);
  const T v = vb / sum, w = vc / sum;
  return {a + ab * v + ac * w, v, w};
}

}  // namespace detail

// Closest point on segment a-b, as weight t of b.
inline float closest_on_segment(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  return detail::closest_on_segment(p, a, b);
}

inline TrianglePoint closest_on_degenerate(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                           const glm::vec3& c) {
  const auto r = detail::closest_on_degenerate(p, a, b, c);
  return {r.point, r.b1, r.b2};
}

// In float. On slivers (a height far below the longest edge) the region tests cancel large products
// and can pick the wrong region: closest_on_prepared takes those in double.
inline TrianglePoint closest_on_triangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                         const glm::vec3& c) {
  const auto r = detail::closest_on_triangle(p, a, b, c);
  return {r.point, r.b1, r.b2};
}

// The same in double precision, rounded to float at the end.
inline TrianglePoint closest_on_triangle_double(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                                const glm::vec3& c) {
  const auto r = detail::closest_on_triangle(glm::dvec3(p), glm::dvec3(a), glm::dvec3(b), glm::dvec3(c));
  return {glm::vec3(r.point), float(r.b1), float(r.b2)};
}

// A triangle's corners packed in one cache line (a BVH callback reads one line per candidate instead of
// an index triple and three scattered vertices), with whether it is a sliver, decided once.
// The edge Gram matrix is stored too, so the region tests' six dot products come from two
// (ab.bp = ab.ap - ab.ab, and so on): a fifth less arithmetic, as accurate as closest_on_triangle where
// the triangle is not a sliver.
struct alignas(64) PreparedTriangle {
  glm::vec3 a{0.f}, b{0.f}, c{0.f};
  float d00 = 0.f, d01 = 0.f, d11 = 0.f;  // ab.ab, ab.ac, ac.ac
  bool sliver = false;  // height below 1% of the longest edge: closest point in double precision
};
static_assert(sizeof(PreparedTriangle) == 64);

inline PreparedTriangle prepare_triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::dvec3 da(a), db(b), dc(c);
  const double twice_area = glm::length(glm::cross(db - da, dc - da));
  const double longest2 =
      std::max({glm::dot(db - da, db - da), glm::dot(dc - da, dc - da), glm::dot(dc - db, dc - db)});
  const glm::vec3 ab = b - a, ac = c - a;
  // height = twice_area / longest; a sliver when height < 0.01 * longest (degenerate ones included).
  return {a, b, c, glm::dot(ab, ab), glm::dot(ab, ac), glm::dot(ac, ac), !(twice_area >= 0.01 * longest2)};
}

inline TrianglePoint closest_on_prepared(const glm::vec3& p, const PreparedTriangle& t) {
  if (t.sliver) return closest_on_triangle_double(p, t.a, t.b, t.c);
  // closest_on_triangle's tests in its order, d3..d6 from the Gram matrix (no degenerate case here).
  const glm::vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.f && d2 <= 0.f) return {t.a, 0.f, 0.f};
  const float d3 = d1 - t.d00, d4 = d2 - t.d01;  // ab.bp, ac.bp
  if (d3 >= 0.f && d4 <= d3) return {t.b, 1.f, 0.f};
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.f && d1 >= 0.f && d3 <= 0.f) {
    const float v = d1 / (d1 - d3);
    return {t.a + v * ab, v, 0.f};
  }
  const float d5 = d1 - t.d01, d6 = d2 - t.d11;  // ab.cp, ac.cp
  if (d6 >= 0.f && d5 <= d6) return {t.c, 0.f, 1.f};
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.f && d2 >= 0.f && d6 <= 0.f) {
    const float w = d2 / (d2 - d6);
    return {t.a + w * ac, 0.f, w};
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.f && (d4 - d3) >= 0.f && (d5 - d6) >= 0.f) {
    const float w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {t.b + w * (t.c - t.b), 1.f - w, w};
  }
  const float sum = va + vb + vc;
  const float v = vb / sum, w = vc / sum;
  return {t.a + ab * v + ac * w, v, w};
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
