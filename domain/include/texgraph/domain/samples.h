#pragma once
// The interface between sampling (animation.sample) and proximity (proximity.filter).
// A Samples value is lazy: it holds the scene and the sampling settings and produces the scratcher's
// points for one sampled time on demand, so 100k points x 10k frames never exist at once and the
// proximity stage can stream time chunks in parallel. All const methods are thread-safe.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "texgraph/domain/tri_mesh.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_NAMESPACE

class Samples : public Value {
 public:
  struct Pair {
    std::string scratcher, scratchee;  // node names as in the scene
  };
  std::string type_name() const override { return "samples"; }

  virtual size_t pair_count() const = 0;
  virtual Pair pair(size_t p) const = 0;
  // Metres per scene unit as the scene file declares it; 0 when it declares none.
  virtual double metres_per_unit() const { return 0; }
  // Sampled times in seconds, ascending (frames x substeps).
  virtual const std::vector<double>& times() const = 0;
  // Frame number of each sampled time (fractional with substeps).
  virtual const std::vector<double>& frames() const = 0;
  // Number of scratcher sample points for a pair (vertices, or surface points).
  virtual size_t point_count(size_t p) const = 0;
  // Scratcher sample points at time index t in world space, and their world velocities (units per second).
  virtual void scratcher_points(size_t p, size_t t, std::vector<glm::vec3>& positions,
                                std::vector<glm::vec3>& velocities) const = 0;

  // The scratchee. Its mesh in its own (local) space with UVs, triangles and normals.
  virtual const TriMesh& scratchee_mesh(size_t p) const = 0;
  // Index of the chosen UV set in scratchee_mesh(p).uv_sets.
  virtual int scratchee_uv_set(size_t p) const = 0;
  // Rigid scratchee: local-to-world = scratchee_transform(p, t), the mesh never changes shape.
  virtual bool scratchee_rigid(size_t p) const = 0;
  virtual glm::dmat4 scratchee_transform(size_t p, size_t t) const = 0;
  // Deforming scratchee (skinning, morphs, OBJ sequences): world-space vertex positions at time t,
  // same topology and UVs as scratchee_mesh(p).
  virtual void scratchee_world_positions(size_t p, size_t t, std::vector<glm::vec3>& positions) const = 0;

  // The scratcher as a surface, for texel-space proximity (proximity.texels), which tests texels against
  // the scratcher's triangles rather than its sample points. Optional: an implementation without one
  // (points from a point cloud, say) keeps these defaults.
  virtual bool has_scratcher_surface() const { return false; }
  // Triangles for pair p, indexing the positions of scratcher_surface_positions (empty by default).
  virtual const std::vector<glm::uvec3>& scratcher_triangles(size_t p) const {
    static const std::vector<glm::uvec3> none;
    return none;
  }
  // World-space vertex positions of the scratcher's surface at time index t, the same count every time.
  virtual void scratcher_surface_positions(size_t p, size_t t, std::vector<glm::vec3>& positions) const {
    positions.clear();
  }
};

TEXGRAPH_END_NAMESPACE  // namespace texgraph
