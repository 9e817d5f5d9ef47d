#pragma once
// Closest point on a triangle to a point (Ericson, Real-Time Collision Detection, 5.1.5): the
// Voronoi region of the query decides vertex, edge or face, so no square root and no clamping of
// barycentrics after the fact. Float on purpose: it is the inner loop of every proximity query.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace texgraph::proximity {

struct TrianglePoint {
  glm::vec3 point;  // closest point
  float b1, b2;     // barycentric weights of vertices b and c (a has 1 - b1 - b2)
};

// Closest point on segment a-b, as weight t of b.
inline float closest_on_segment(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  if (!(len2 > 0.f)) return 0.f;
  const float t = glm::dot(p - a, ab) / len2;
  return t < 0.f ? 0.f : (t > 1.f ? 1.f : t);
}

// Degenerate (zero-area) triangles: the closest of the three edges, so slivers still count.
inline TrianglePoint closest_on_degenerate(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                           const glm::vec3& c) {
  const float tab = closest_on_segment(p, a, b), tac = closest_on_segment(p, a, c),
              tbc = closest_on_segment(p, b, c);
  const glm::vec3 qab = a + tab * (b - a), qac = a + tac * (c - a), qbc = b + tbc * (c - b);
  const float dab = glm::dot(p - qab, p - qab), dac = glm::dot(p - qac, p - qac),
              dbc = glm::dot(p - qbc, p - qbc);
  if (dab <= dac && dab <= dbc) return {qab, tab, 0.f};
  if (dac <= dbc) return {qac, 0.f, tac};
  return {qbc, 1.f - tbc, tbc};
}

inline TrianglePoint closest_on_triangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                                         const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.f && d2 <= 0.f) return {a, 0.f, 0.f};
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.f && d4 <= d3) return {b, 1.f, 0.f};
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.f && d1 >= 0.f && d3 <= 0.f) {
    if (!(d1 - d3 > 0.f)) return closest_on_degenerate(p, a, b, c);  // a == b
    const float v = d1 / (d1 - d3);
    return {a + v * ab, v, 0.f};
  }
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.f && d5 <= d6) return {c, 0.f, 1.f};
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.f && d2 >= 0.f && d6 <= 0.f) {
    if (!(d2 - d6 > 0.f)) return closest_on_degenerate(p, a, b, c);  // a == c
    const float w = d2 / (d2 - d6);
    return {a + w * ac, 0.f, w};
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.f && (d4 - d3) >= 0.f && (d5 - d6) >= 0.f) {
    const float len2 = (d4 - d3) + (d5 - d6);
    if (!(len2 > 0.f)) return closest_on_degenerate(p, a, b, c);  // b == c
    const float w = (d4 - d3) / len2;
    return {b + w * (c - b), 1.f - w, w};
  }
  const float sum = va + vb + vc;
  if (!(sum > 0.f)) return closest_on_degenerate(p, a, b, c);
  const float v = vb / sum, w = vc / sum;
  return {a + ab * v + ac * w, v, w};
}

// A triangle prepared for many queries, in one cache line: a BVH callback reads one line per candidate
// instead of an index triple and three scattered vertices, and the edge Gram matrix is stored, so the
// six dot products of closest_on_triangle come from two (ab.bp = ab.ap - ab.ab, and so on). The same
// Voronoi-region tests in the same order, so degenerate and sliver triangles are handled as there.
struct alignas(64) PreparedTriangle {
  glm::vec3 a{0.f}, b{0.f}, c{0.f};
  float d00 = 0.f, d01 = 0.f, d11 = 0.f;  // ab.ab, ab.ac, ac.ac
};
static_assert(sizeof(PreparedTriangle) == 64);

inline PreparedTriangle prepare_triangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a;
  return {a, b, c, glm::dot(ab, ab), glm::dot(ab, ac), glm::dot(ac, ac)};
}

inline TrianglePoint closest_on_prepared(const glm::vec3& p, const PreparedTriangle& t) {
  const glm::vec3 ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.f && d2 <= 0.f) return {t.a, 0.f, 0.f};
  const float d3 = d1 - t.d00, d4 = d2 - t.d01;  // ab.bp, ac.bp
  if (d3 >= 0.f && d4 <= d3) return {t.b, 1.f, 0.f};
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.f && d1 >= 0.f && d3 <= 0.f) {
    if (!(d1 - d3 > 0.f)) return closest_on_degenerate(p, t.a, t.b, t.c);  // a == b
    const float v = d1 / (d1 - d3);
    return {t.a + v * ab, v, 0.f};
  }
  const float d5 = d1 - t.d01, d6 = d2 - t.d11;  // ab.cp, ac.cp
  if (d6 >= 0.f && d5 <= d6) return {t.c, 0.f, 1.f};
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.f && d2 >= 0.f && d6 <= 0.f) {
    if (!(d2 - d6 > 0.f)) return closest_on_degenerate(p, t.a, t.b, t.c);  // a == c
    const float w = d2 / (d2 - d6);
    return {t.a + w * ac, 0.f, w};
  }
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.f && (d4 - d3) >= 0.f && (d5 - d6) >= 0.f) {
    const float len2 = (d4 - d3) + (d5 - d6);
    if (!(len2 > 0.f)) return closest_on_degenerate(p, t.a, t.b, t.c);  // b == c
    const float w = (d4 - d3) / len2;
    return {t.b + w * (t.c - t.b), 1.f - w, w};
  }
  const float sum = va + vb + vc;
  if (!(sum > 0.f)) return closest_on_degenerate(p, t.a, t.b, t.c);
  const float v = vb / sum, w = vc / sum;
  return {t.a + ab * v + ac * w, v, w};
}

}  // namespace texgraph::proximity
