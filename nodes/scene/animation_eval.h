#pragma once
// Evaluating a scene's animation at a time: channels with their file's interpolation (glTF STEP,
// LINEAR with quaternion slerp, CUBICSPLINE Hermite with tangents), node local and world transforms,
// and morph weights. Outside a channel's key range the first or last key holds (glTF clamps; a short
// channel does not loop while a longer one is still playing).
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <vector>

#include "scene/scene_model.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

// Writes track.width numbers for time t. Rotation tracks (rotation = true, width 4, x y z w) slerp
// for Linear and are normalized after Hermite interpolation for CubicSpline, as glTF specifies.
void evaluate_track(const Track& track, double t, bool rotation, double* out);

glm::dquat slerp_shortest(const glm::dquat& a, const glm::dquat& b, double u);

// Local transform of a node at time t.
glm::dmat4 local_transform(const SceneNode& node, double t);

// World (scene root) transforms of every node at time t.
void world_transforms(const Scene& scene, double t, std::vector<glm::dmat4>& out);

// World transform of one node at time t (walks its parent chain only).
glm::dmat4 world_transform(const Scene& scene, uint32_t node, double t);

// Morph weights of mesh m instanced at node n at time t: the node's weights channel if it has one,
// else the mesh's defaults.
void morph_weights(const Scene& scene, uint32_t node, uint32_t mesh, double t, std::vector<double>& out);

// The node's transforms depend on time (it or an ancestor is animated).
bool transform_animated(const Scene& scene, uint32_t node);

glm::dmat4 compose_trs(const glm::dvec3& t, const glm::dquat& r, const glm::dvec3& s);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
