#pragma once
// Per-contact arithmetic shared by proximity.filter and proximity.texels: which side of the surface
// a contact is on, its weights, and its sliding direction in UV space. Pure, header-only.
//
// Weights of a kept contact (threshold t, signed distance d: d < 0 means the scratcher is behind
// the surface, i.e. penetrating; with side "both" d is the unsigned distance):
//   count = 1 (the thesis: every kept contact counts once, implicit in Contacts)
//   depth = t - d                      >= 0; larger the closer (and the deeper) the contact
//   wear  = depth * |v_tan| * dt       Archard-style: wear ~ pressure x sliding distance, with depth as
//                                      the pressure proxy; v_tan is the scratcher's velocity relative
//                                      to the surface, projected into the tangent plane, and dt the
//                                      interval since the previous sampled time (for the first time,
//                                      the interval to the next one)
// direction = v_tan mapped into UV space by the triangle's UV Jacobian, normalized; (0,0) when the
//             relative motion has no tangential part (or the triangle's UVs are degenerate).
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "texgraph/choice.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

enum class Side { Outer, Both };
enum class NormalSource { Geometric, Shading };
inline constexpr Choice<Side> kSides[] = {{"outer", Side::Outer}, {"both", Side::Both}};
inline constexpr Choice<NormalSource> kNormalSources[] = {{"geometric", NormalSource::Geometric},
                                                          {"shading", NormalSource::Shading}};

// Signed distance: the unsigned distance d, negative when `offset` (query minus surface point) points
// against the surface normal n.
inline float signed_distance(float d, const glm::vec3& offset, const glm::vec3& n) {
  return glm::dot(offset, n) < 0.f ? -d : d;
}

// Inclusive bounds: a contact exactly at the threshold (or exactly at -penetration) is kept.
inline bool within(float d_signed, Side side, float threshold, float penetration) {
  if (side == Side::Both) return std::abs(d_signed) <= threshold;
  return d_signed <= threshold && d_signed >= -penetration;
}

inline glm::vec3 tangential(const glm::vec3& v, const glm::vec3& unit_normal) {
  return v - glm::dot(v, unit_normal) * unit_normal;
}

// UV displacement of a 3D displacement `v` in the plane of triangle (a, b, c) with corner UVs
// (ua, ub, uc): v = x (b - a) + y (c - a) solved in least squares (normal equations of the edge
// Gram matrix), mapped to x (ub - ua) + y (uc - ua). Zero for a degenerate triangle.
inline glm::vec2 uv_displacement(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                                 const glm::vec2& ua, const glm::vec2& ub, const glm::vec2& uc,
                                 const glm::vec3& v) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2);
  const double det = g11 * g22 - g12 * g12;
  if (!(det > 1e-12 * g11 * g22)) return glm::vec2(0.f);
  const double r1 = glm::dot(e1, v), r2 = glm::dot(e2, v);
  const double x = (g22 * r1 - g12 * r2) / det, y = (g11 * r2 - g12 * r1) / det;
  return glm::vec2(float(x) * (ub - ua) + float(y) * (uc - ua));
}

// The same map as uv_displacement as a 2x3 matrix, for many displacements on one triangle.
struct UvJacobian {
  glm::vec3 du{0.f}, dv{0.f};  // rows: duv = (dot(du, v), dot(dv, v)); zero for a degenerate triangle
  glm::vec2 operator()(const glm::vec3& v) const { return {glm::dot(du, v), glm::dot(dv, v)}; }
};

inline UvJacobian uv_jacobian(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec2& ua,
                              const glm::vec2& ub, const glm::vec2& uc) {
  const glm::dvec3 e1 = glm::dvec3(b - a), e2 = glm::dvec3(c - a);
  const double g11 = glm::dot(e1, e1), g12 = glm::dot(e1, e2), g22 = glm::dot(e2, e2);
  const double det = g11 * g22 - g12 * g12;
  if (!(det > 1e-12 * g11 * g22)) return {};
  // (x, y) = Ginv (e1.v, e2.v); duv = x d1 + y d2, so row k of J is sum over i, j of d_i[k] Ginv_ij e_j.
  const double i11 = g22 / det, i12 = -g12 / det, i22 = g11 / det;
  const glm::dvec3 r1 = i11 * e1 + i12 * e2, r2 = i12 * e1 + i22 * e2;  // x = r1.v, y = r2.v
  const glm::dvec2 d1 = glm::dvec2(ub - ua), d2 = glm::dvec2(uc - ua);
  return {glm::vec3(d1.x * r1 + d2.x * r2), glm::vec3(d1.y * r1 + d2.y * r2)};
}

// Unit UV direction of the tangential relative velocity through a precomputed Jacobian.
inline glm::vec2 uv_direction(const UvJacobian& j, const glm::vec3& v_rel, const glm::vec3& v_tan) {
  const float lt = glm::length(v_tan), lr = glm::length(v_rel);
  if (!(lt > 1e-6f * lr) || !(lt > 0.f)) return glm::vec2(0.f);
  const glm::vec2 d = j(v_tan);
  const float len = glm::length(d);
  if (!(len > 0.f) || !std::isfinite(len)) return glm::vec2(0.f);
  return d / len;
}

// Unit UV direction of the tangential relative velocity, or (0,0) if it is negligible against the
// whole relative velocity (pressing straight in, or no motion at all).
inline glm::vec2 uv_direction(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec2& ua,
                              const glm::vec2& ub, const glm::vec2& uc, const glm::vec3& v_rel,
                              const glm::vec3& v_tan) {
  const float lt = glm::length(v_tan), lr = glm::length(v_rel);
  if (!(lt > 1e-6f * lr) || !(lt > 0.f)) return glm::vec2(0.f);
  const glm::vec2 d = uv_displacement(a, b, c, ua, ub, uc, v_tan);
  const float len = glm::length(d);
  if (!(len > 0.f) || !std::isfinite(len)) return glm::vec2(0.f);
  return d / len;
}

// Interval since the previous sampled time; for the first, the interval to the next (0 if alone).
inline double sample_interval(const std::vector<double>& times, size_t t) {
  if (t > 0) return times[t] - times[t - 1];
  return times.size() > 1 ? times[1] - times[0] : 0.0;
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
