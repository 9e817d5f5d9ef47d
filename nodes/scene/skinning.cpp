#include "scene/skinning.h"

#include <algorithm>
#include <cmath>

#include "scene/animation_eval.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

void velocity_window(const Scene& scene, double t, double& before, double& after) {
  before = t - kVelocityStep, after = t + kVelocityStep;
  if (scene.time_end > scene.time_begin && t >= scene.time_begin && t <= scene.time_end) {
    before = std::max(before, scene.time_begin);
    after = std::min(after, scene.time_end);
  }
}

void evaluate_pose(const Scene& scene, double t, double fps, PoseRate& out) {
  out.time = t;
  out.fps = fps;
  world_transforms(scene, t, out.world);
  double t0, t1;
  velocity_window(scene, t, t0, t1);
  std::vector<glm::dmat4> before, after;
  world_transforms(scene, t0, before);
  world_transforms(scene, t1, after);
  out.world_rate.resize(out.world.size());
  for (size_t i = 0; i < out.world.size(); ++i) out.world_rate[i] = (after[i] - before[i]) / (t1 - t0);
}

void sequence_bracket(const std::vector<double>& frames, double f, size_t& k0, size_t& k1, double& u) {
  const size_t n = frames.size();
  if (n <= 1 || f <= frames.front()) {
    k0 = k1 = 0;
    u = 0;
    return;
  }
  if (f >= frames.back()) {
    k0 = k1 = n - 1;
    u = 0;
    return;
  }
  k0 = size_t(std::upper_bound(frames.begin(), frames.end(), f) - frames.begin()) - 1;
  k1 = k0 + 1;
  u = (f - frames[k0]) / (frames[k1] - frames[k0]);
}

MeshInstance::MeshInstance(const Scene& scene, uint32_t node, uint32_t mesh)
    : scene_(&scene), node_(node), mesh_(mesh) {
  const SceneMesh& m = scene.meshes[mesh];
  const SceneNode& n = scene.nodes[node];
  morph_animated_ = m.has_morphs() && !n.weights.empty() && n.weights.times.size() > 1;
  rigid_ = !m.skinned() && !m.sequenced() && !morph_animated_;
  // Static morph weights (the node's only key or the mesh defaults) are folded into the rest shape.
  std::vector<double> w;
  if (m.has_morphs() && !morph_animated_) morph_weights(scene, node, mesh, scene.time_begin, w);
  rest_.resize(m.positions.size());
  for (size_t v = 0; v < rest_.size(); ++v) {
    glm::dvec3 p = glm::dvec3(m.positions[v]);
    for (size_t k = 0; k < w.size(); ++k) p += w[k] * glm::dvec3(m.morph_deltas[k][v]);
    rest_[v] = p;
  }
  if (m.skinned()) {
    weights_.assign(m.influence_weights.begin(), m.influence_weights.end());
    for (size_t v = 0; v + 1 < m.influence_offsets.size(); ++v) {
      double sum = 0;
      for (uint32_t i = m.influence_offsets[v]; i < m.influence_offsets[v + 1]; ++i) sum += weights_[i];
      if (sum > 0)
        for (uint32_t i = m.influence_offsets[v]; i < m.influence_offsets[v + 1]; ++i)
          weights_[i] = float(weights_[i] / sum);
    }
  }
}

size_t MeshInstance::vertex_count() const { return scene_->meshes[mesh_].positions.size(); }

void MeshInstance::base_at(double t, double fps, const std::vector<double>& morph_w, uint32_t v,
                           glm::dvec3& out) const {
  const SceneMesh& m = scene_->meshes[mesh_];
  if (m.sequenced()) {
    size_t k0, k1;
    double u;
    sequence_bracket(scene_->sequence_frames, t * fps, k0, k1, u);
    const glm::dvec3 a(m.sequence_positions[k0][v]), b(m.sequence_positions[k1][v]);
    out = a + (b - a) * u;
  } else {
    out = rest_[v];
  }
  for (size_t k = 0; k < morph_w.size(); ++k) out += morph_w[k] * glm::dvec3(m.morph_deltas[k][v]);
}

void MeshInstance::evaluate(const PoseRate& pose, const uint32_t* vertices, size_t n, glm::dvec3* pos,
                            glm::dvec3* vel) const {
  const SceneMesh& m = scene_->meshes[mesh_];
  if (!vertices) n = m.positions.size();
  const double t = pose.time, h = kVelocityStep;
  // Morph weights now and their rate (only when they are animated; static ones are in rest_).
  std::vector<double> w, w_rate;
  if (morph_animated_) {
    std::vector<double> wb, wa;
    morph_weights(*scene_, node_, mesh_, t, w);
    morph_weights(*scene_, node_, mesh_, t - h, wb);
    morph_weights(*scene_, node_, mesh_, t + h, wa);
    w_rate.resize(w.size());
    for (size_t k = 0; k < w.size(); ++k) w_rate[k] = (wa[k] - wb[k]) / (2 * h);
  }
  // Skin matrices S_j = W(joint) * offset and their rates.
  std::vector<glm::dmat4> S, S_rate;
  if (m.skinned()) {
    S.resize(m.bones.size());
    S_rate.resize(m.bones.size());
    for (size_t j = 0; j < m.bones.size(); ++j) {
      S[j] = pose.world[m.bones[j].node] * m.bones[j].offset;
      S_rate[j] = pose.world_rate[m.bones[j].node] * m.bones[j].offset;
    }
  }
  const glm::dmat4& M = pose.world[node_];
  const glm::dmat4& M_rate = pose.world_rate[node_];
  const bool moving_base = m.sequenced() || morph_animated_;
  for (size_t i = 0; i < n; ++i) {
    const uint32_t v = vertices ? vertices[i] : uint32_t(i);
    glm::dvec3 b, b_rate(0.0);
    if (moving_base)
      base_at(t, pose.fps, w, v, b);
    else
      b = rest_[v];
    if (moving_base && vel) {
      if (m.sequenced()) {
        glm::dvec3 bb, ba;
        const std::vector<double> none;
        base_at(t - h, pose.fps, none, v, bb);
        base_at(t + h, pose.fps, none, v, ba);
        b_rate = (ba - bb) / (2 * h);
      }
      for (size_t k = 0; k < w_rate.size(); ++k) b_rate += w_rate[k] * glm::dvec3(m.morph_deltas[k][v]);
    }
    const glm::dvec4 b4(b, 1.0), br4(b_rate, 0.0);
    const uint32_t i0 = m.skinned() ? m.influence_offsets[v] : 0,
                   i1 = m.skinned() ? m.influence_offsets[v + 1] : 0;
    if (i1 > i0) {
      glm::dvec3 p(0.0), dp(0.0);
      for (uint32_t k = i0; k < i1; ++k) {
        const double wk = weights_[k];
        const uint32_t j = m.influence_bones[k];
        p += wk * glm::dvec3(S[j] * b4);
        if (vel) dp += wk * glm::dvec3(moving_base ? S_rate[j] * b4 + S[j] * br4 : S_rate[j] * b4);
      }
      pos[i] = p;
      if (vel) vel[i] = dp;
    } else {
      // Unskinned mesh, or a vertex of a skinned mesh that no bone influences: it follows its node.
      pos[i] = glm::dvec3(M * b4);
      if (vel) vel[i] = glm::dvec3(M_rate * b4 + M * br4);
    }
  }
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
