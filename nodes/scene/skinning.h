#pragma once
// Where a mesh's vertices are in the world at a time, and how fast they move: morph targets (or an
// OBJ sequence's per-frame positions), then linear blend skinning from bones and weights, or the
// node's world transform for an unskinned mesh.
//
// Velocities: every time-varying factor (node world matrices, morph weights, sequence positions) is
// differentiated by a central difference over +-kVelocityStep seconds, and the rates are carried
// through the deformation analytically (the chain is linear in each factor):
//   p = sum_j w_j S_j(t) b(t)   =>   dp/dt = sum_j w_j (S_j'(t) b(t) + S_j(t) b'(t)).
// For smooth channels this matches the analytic derivative to O(h^2); at a STEP key or an OBJ
// sequence frame it is the central difference across the discontinuity/kink.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "scene/scene_model.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

constexpr double kVelocityStep = 1e-3;  // seconds

// The times a rate at t is differenced over: t -+ kVelocityStep, kept inside the animation's span when t
// is in it (beyond its ends the pose is held, and a window across an end would halve the speed there:
// parts moving together would seem to slide at the first and last frame).
void velocity_window(const Scene& scene, double t, double& before, double& after);

// Node world matrices at t and their time derivatives.
struct PoseRate {
  double time = 0.0;
  double fps = kDefaultFps;  // frames per second used to map time to OBJ sequence frame numbers
  std::vector<glm::dmat4> world, world_rate;
};
void evaluate_pose(const Scene& scene, double t, double fps, PoseRate& out);

// One mesh placed by one node.
class MeshInstance {
 public:
  MeshInstance(const Scene& scene, uint32_t node, uint32_t mesh);
  uint32_t node() const { return node_; }
  uint32_t mesh() const { return mesh_; }
  size_t vertex_count() const;
  // The vertices move only with the node's world transform: world = M(t) * rest position.
  bool rigid() const { return rigid_; }
  // Mesh-space positions with static morph weights applied (the rigid shape; bind pose if skinned).
  const std::vector<glm::dvec3>& rest_positions() const { return rest_; }
  // World positions and velocities of `vertices` (all vertices when vertices == nullptr, n ignored).
  // vel may be nullptr. Thread-safe.
  void evaluate(const PoseRate& pose, const uint32_t* vertices, size_t n, glm::dvec3* pos,
                glm::dvec3* vel) const;

 private:
  const Scene* scene_;
  uint32_t node_, mesh_;
  bool rigid_ = true;
  bool morph_animated_ = false;
  std::vector<glm::dvec3> rest_;
  std::vector<float> weights_;  // skin weights normalized to sum 1 per vertex

  void base_at(double t, double fps, const std::vector<double>& morph_w, uint32_t v, glm::dvec3& out) const;
};

// Sequence interpolation: the bracketing stored frames of frame number f and the blend factor.
void sequence_bracket(const std::vector<double>& frames, double f, size_t& k0, size_t& k1, double& u);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
