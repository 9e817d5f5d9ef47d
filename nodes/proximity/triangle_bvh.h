#pragma once
// A triangle mesh in an Embree BVH, for closest-point queries bounded by a radius (rtcPointQuery:
// traversal skips every node farther than the radius, which shrinks as closer triangles are found)
// and for segment occlusion. Embree types stay inside triangle_bvh.cpp.
//
// Static meshes are built once (rigid scratchee in its own space); dynamic meshes are refitted
// (RTC_BUILD_QUALITY_REFIT) when their vertices move, which keeps the topology of the tree.
// Queries on a committed BVH are thread-safe; build() and refit() are not.
#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

struct PreparedTriangle;

struct ClosestHit {
  uint32_t triangle = std::numeric_limits<uint32_t>::max();
  float b1 = 0.f, b2 = 0.f;  // barycentric weights of the triangle's 2nd and 3rd vertex
  glm::vec3 point{0.f};
  float distance2 = std::numeric_limits<float>::infinity();
  bool found() const { return triangle != std::numeric_limits<uint32_t>::max(); }
};

class TriangleBvh {
 public:
  enum class Usage { Static, Dynamic };

  TriangleBvh();
  ~TriangleBvh();
  TriangleBvh(TriangleBvh&&) noexcept;
  TriangleBvh& operator=(TriangleBvh&&) noexcept;
  TriangleBvh(const TriangleBvh&) = delete;
  TriangleBvh& operator=(const TriangleBvh&) = delete;

  // Indices must be < positions.size() (checked: std::invalid_argument). Triangles with non-finite
  // vertices are left out by Embree and never found.
  void build(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles, Usage usage);
  // New vertex positions, same count and topology: refit for Dynamic, full rebuild for Static.
  void update(std::span<const glm::vec3> positions);

  // Closest point on the mesh among triangles within `radius` of q (radius may be +inf). Ties in
  // distance go to the lowest triangle index, so the answer does not depend on the tree's shape.
  // Triangles up to radius * (1 + 1e-5) may be reported: callers apply their exact bound.
  bool closest(const glm::vec3& q, float radius, ClosestHit& hit) const;
  // Every triangle within `radius` of q (inclusive, radius padded as above) as (distance, triangle),
  // appended to `out` in no particular order.
  void collect(const glm::vec3& q, float radius, std::vector<std::pair<float, uint32_t>>& out) const;
  // closest(q, radius, hit) and, when it finds a triangle at distance d, collect(q, min(d + margin, cap) +
  // margin, out) (margin >= 0), in one traversal: the same hit and the same entries.
  bool closest_and_collect(const glm::vec3& q, float radius, float margin, float cap, ClosestHit& hit,
                           std::vector<std::pair<float, uint32_t>>& out) const;
  // True if the segment (a, b) crosses a triangle, ignoring the fraction `trim` of its length at
  // each end (so a segment starting on the surface does not hit its own triangle).
  bool segment_blocked(const glm::vec3& a, const glm::vec3& b, float trim = 1e-4f) const;

  // Per-triangle records the caller reads right after closest() (record i at base + i * stride):
  // each improving candidate's record is prefetched during traversal, so its cache miss overlaps the
  // rest of the search instead of following it. A hint only: results never depend on it.
  void set_prefetch(const void* base, size_t stride);

  size_t vertex_count() const;
  size_t triangle_count() const;
  const glm::vec3* vertices() const;  // the vertex positions the tree was built or refitted on
  const glm::uvec3* triangles() const;
  // The triangles as the queries test them (closest_point.h), one per triangle index.
  const PreparedTriangle* prepared() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
