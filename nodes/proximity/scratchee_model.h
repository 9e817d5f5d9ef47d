#pragma once
// The scratchee of one pair as the proximity queries see it over the sampled times.
//
// A rigid scratchee's BVH is built once, on its vertices placed at time index 0 ("reference
// space"). At time t its motion relative to that placement is A_t = M_t * inverse(M_0). When A_t is
// a similarity (rotation, translation, uniform scale: true for every rigid motion, and for a
// constant non-uniform scale too, because it cancels in A_t), query points are moved into
// reference space with inverse(A_t) and distances scale by the similarity factor, so closest
// points are exact in world space. If A_t is not a similarity (scale that changes non-uniformly
// over time, shear) the vertices are placed in world space for that time and a dynamic BVH is
// refitted instead: distances are always measured in world space.
// A deforming scratchee is refitted on its world vertex positions at every time.
#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <limits>
#include <memory>
#include <vector>

#include "proximity/contact_math.h"
#include "proximity/triangle_bvh.h"
#include "texgraph/domain/samples.h"
#include "texgraph/domain/uv_layout.h"
#include "texgraph/huge_page_allocator.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

struct SurfaceHit {
  uint32_t triangle = 0;
  float b1 = 0.f, b2 = 0.f;  // barycentric weights of the 2nd and 3rd vertex
  glm::vec3 point{0.f};      // closest point, world space
  float distance = 0.f;      // world space, unsigned
};

// What a contact needs of its triangle, in one cache line: the unit geometric normal, the UV Jacobian
// and the three corner UVs (in reference space for a rigid scratchee's precomputed frames, in world
// space from ScratcheeCursor::frame). Contacts land on random triangles, and gathering these from
// separate arrays cost a miss each.
struct alignas(64) TriangleFrame {
  glm::vec3 normal{0.f};
  UvJacobian jacobian;
  glm::vec2 uv[3] = {glm::vec2(0.f), glm::vec2(0.f), glm::vec2(0.f)};  // corner UVs
  glm::vec2 uv_at(float b1, float b2) const { return (1.f - b1 - b2) * uv[0] + b1 * uv[1] + b2 * uv[2]; }
};

// Area-weighted vertex normals (unnormalized sums are normalized; isolated vertices get (0,0,0)).
std::vector<glm::vec3> area_weighted_normals(const std::vector<glm::vec3>& positions,
                                             const std::vector<glm::uvec3>& triangles);

// Shared, read-only after construction.
class ScratcheeModel {
 public:
  // Validates the mesh (indices, UV set) and, for a rigid scratchee, builds the reference BVH.
  // Throws ProximityError (Samples) for a malformed scratchee.
  ScratcheeModel(const Samples& samples, size_t pair);

  const Samples& samples() const { return *samples_; }
  size_t pair() const { return pair_; }
  const TriMesh& mesh() const { return *mesh_; }
  const std::vector<glm::vec2>& uv() const { return *uv_; }
  bool rigid() const { return rigid_; }
  const TriangleBvh& reference_bvh() const { return ref_bvh_; }
  const std::vector<glm::vec3>& reference_positions() const { return ref_positions_; }
  // Shading normals in reference space (mesh normals, or area-weighted ones if it has none).
  const std::vector<glm::vec3>& reference_normals() const { return ref_normals_; }
  const glm::dmat4& reference_inverse() const { return ref_inv_; }
  // Per triangle, in reference space (rigid only): geometric normal (outward, mirroring undone) and UV
  // Jacobian.
  const HugePageVector<TriangleFrame>& reference_frames() const { return ref_frames_; }

 private:
  const Samples* samples_;
  size_t pair_;
  const TriMesh* mesh_;
  const std::vector<glm::vec2>* uv_;
  bool rigid_;
  glm::dmat4 ref_inv_{1.0};
  bool ref_mirrored_ = false;
  std::vector<glm::vec3> ref_positions_;
  std::vector<glm::vec3> ref_normals_;
  HugePageVector<TriangleFrame> ref_frames_;
  TriangleBvh ref_bvh_;
};

// Per worker: steps through times (seek) and answers queries in world space. Not thread-safe.
class ScratcheeCursor {
 public:
  ScratcheeCursor(const ScratcheeModel& model, bool need_shading_normals);

  void seek(size_t t);
  size_t time() const { return t_; }

  bool closest(const glm::vec3& world_point, float radius, SurfaceHit& hit) const;
  // World-space triangle corners at the current time.
  void triangle(uint32_t tri, glm::vec3& a, glm::vec3& b, glm::vec3& c) const;
  // Unit geometric normal in world space: by winding, flipped when the transform mirrors.
  glm::vec3 geometric_normal(uint32_t tri) const;
  // The same for world corners already at hand (from triangle()).
  glm::vec3 normal_of(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) const;
  // The triangle's frame at the current time, in world space (from the precomputed reference frame
  // for rigid motion).
  TriangleFrame frame(uint32_t tri) const;
  // Unit interpolated shading normal in world space (area-weighted from the current vertices
  // when the mesh has none, and always for deforming scratchees).
  glm::vec3 shading_normal(uint32_t tri, float b1, float b2) const;
  // World velocity of the surface point (tri, b1, b2): transforms (rigid) or vertex positions
  // (deforming) at the neighbouring times, central differences, one-sided at the ends.
  glm::vec3 velocity(uint32_t tri, float b1, float b2, const glm::vec3& world_point) const;
  bool segment_blocked(const glm::vec3& world_a, const glm::vec3& world_b, float trim = 1e-4f) const;

  // The space the BVH lives in at the current time: reference space (rigid, similarity motion) or
  // world space. to_space maps world points into it; distances there are world distances / scale.
  const glm::vec3* space_vertices() const;
  const glm::mat4& to_space() const { return to_space_; }
  const glm::mat4& from_space() const { return from_space_; }
  float space_scale() const { return scale_; }
  bool in_reference_space() const { return use_ref_; }
  const ScratcheeModel& model() const { return *model_; }

 private:
  const ScratcheeModel* model_;
  bool shading_;
  size_t t_ = SIZE_MAX;
  // rigid state
  bool use_ref_ = false, identity_ = false, mirror_ = false;
  glm::mat4 to_space_{1.f}, from_space_{1.f};
  glm::mat3 normal_map_{1.f};  // reference shading normals to world
  float scale_ = 1.f;
  glm::mat4 velocity_map_{0.f};
  // world-space state (deforming, or rigid with a non-similar motion)
  TriangleBvh world_bvh_;
  bool world_built_ = false;
  std::vector<glm::vec3> world_;        // positions at t
  std::vector<glm::vec3> prev_, next_;  // deforming: positions at t-1 and t+1 (or t at the ends)
  size_t prev_t_ = SIZE_MAX, next_t_ = SIZE_MAX;
  float dt_span_ = 0.f;
  std::vector<glm::vec3> world_normals_;

  void place_world(const std::vector<glm::vec3>& positions);
  void fetch(size_t t, std::vector<glm::vec3>& out) const;
};

// The scratchee model of every pair; pairs sharing a scratchee mesh object share one model (one BVH).
// All pairs must name the same scratchee: ProximityError (Samples) otherwise.
struct PairScratchees {
  std::vector<std::unique_ptr<ScratcheeModel>> models;
  std::vector<size_t> model_of_pair;
};
PairScratchees make_pair_scratchees(const Samples& samples);

// Checks a pair's scratchee mesh (indices in range, the UV set present with one UV per vertex):
// ProximityError (Samples) otherwise.
void check_scratchee_mesh(const Samples& samples, size_t pair);

// What both proximity nodes set up before their queries: the pairs' scratchee models and the UV
// layout of pair 0's scratchee (for all pairs: make_pair_scratchees requires one scratchee), built
// concurrently. Samples must have at least one pair.
struct ScratcheeSetup {
  PairScratchees scratchees;
  std::shared_ptr<UvLayout> layout;
};
ScratcheeSetup make_scratchee_setup(const Samples& samples);

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
