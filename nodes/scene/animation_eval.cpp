#include "scene/animation_eval.h"

#include <algorithm>
#include <cmath>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

glm::dquat slerp_shortest(const glm::dquat& a, glm::dquat const& b_in, double u) {
  glm::dquat b = b_in;
  double d = glm::dot(a, b);
  if (d < 0.0) {  // the shorter of the two arcs, as glTF's reference implementation does
    b = -b;
    d = -d;
  }
  if (d > 0.9995) return glm::normalize(a * (1.0 - u) + b * u);
  const double theta = std::acos(std::min(d, 1.0));
  const double s = std::sin(theta);
  return a * (std::sin((1.0 - u) * theta) / s) + b * (std::sin(u * theta) / s);
}

void evaluate_track(const Track& track, double t, bool rotation, double* out) {
  const size_t w = track.width;
  const size_t n = track.times.size();
  auto copy_value = [&](size_t k) { std::copy_n(track.key_value(k), w, out); };
  if (n == 0) return;
  if (n == 1 || t <= track.times.front()) return copy_value(0);
  if (t >= track.times.back()) return copy_value(n - 1);
  // times[k] <= t < times[k + 1]
  const size_t k =
      size_t(std::upper_bound(track.times.begin(), track.times.end(), t) - track.times.begin()) - 1;
  const double t0 = track.times[k], t1 = track.times[k + 1];
  const double td = t1 - t0;
  if (track.interpolation == Interpolation::Step || !(td > 0.0)) return copy_value(k);
  const double u = (t - t0) / td;
  const double* a = track.key_value(k);
  const double* b = track.key_value(k + 1);
  if (track.interpolation == Interpolation::Linear) {
    if (rotation) {
      glm::dquat qa(a[3], a[0], a[1], a[2]), qb(b[3], b[0], b[1], b[2]);
      glm::dquat q = slerp_shortest(qa, qb, u);
      out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
      return;
    }
    for (size_t c = 0; c < w; ++c) out[c] = a[c] + (b[c] - a[c]) * u;
    return;
  }
  // CUBICSPLINE (glTF 2.0, Appendix C): out-tangent of key k, in-tangent of key k + 1, scaled by td.
  const double* out_tangent = a + w;
  const double* in_tangent = b - w;
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  for (size_t c = 0; c < w; ++c)
    out[c] = h00 * a[c] + h10 * td * out_tangent[c] + h01 * b[c] + h11 * td * in_tangent[c];
  if (rotation) {
    const double len = std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2] + out[3] * out[3]);
    if (len > 0)
      for (size_t c = 0; c < 4; ++c) out[c] /= len;
  }
}

glm::dmat4 compose_trs(const glm::dvec3& t, const glm::dquat& r, const glm::dvec3& s) {
  glm::dmat4 m = glm::mat4_cast(r);
  m[0] *= s.x;
  m[1] *= s.y;
  m[2] *= s.z;
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

glm::dmat4 local_transform(const SceneNode& node, double t) {
  if (!node.animated()) return node.rest;
  glm::dvec3 tr = node.rest_translation, sc = node.rest_scale;
  glm::dquat rot = node.rest_rotation;
  double v[4];
  if (!node.translation.empty()) {
    evaluate_track(node.translation, t, false, v);
    tr = {v[0], v[1], v[2]};
  }
  if (!node.rotation.empty()) {
    evaluate_track(node.rotation, t, true, v);
    rot = glm::dquat(v[3], v[0], v[1], v[2]);
  }
  if (!node.scale.empty()) {
    evaluate_track(node.scale, t, false, v);
    sc = {v[0], v[1], v[2]};
  }
  return compose_trs(tr, rot, sc);
}

void world_transforms(const Scene& scene, double t, std::vector<glm::dmat4>& out) {
  out.resize(scene.nodes.size());
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    const SceneNode& n = scene.nodes[i];
    glm::dmat4 local = local_transform(n, t);
    out[i] = n.parent >= 0 ? out[size_t(n.parent)] * local : local;  // parents come first
  }
}

glm::dmat4 world_transform(const Scene& scene, uint32_t node, double t) {
  glm::dmat4 m = local_transform(scene.nodes[node], t);
  for (int32_t p = scene.nodes[node].parent; p >= 0; p = scene.nodes[size_t(p)].parent)
    m = local_transform(scene.nodes[size_t(p)], t) * m;
  return m;
}

void morph_weights(const Scene& scene, uint32_t node, uint32_t mesh, double t, std::vector<double>& out) {
  const SceneMesh& m = scene.meshes[mesh];
  const SceneNode& n = scene.nodes[node];
  out.resize(m.morph_deltas.size());
  if (!n.weights.empty() && n.weights.width == out.size()) {
    evaluate_track(n.weights, t, false, out.data());
    return;
  }
  for (size_t k = 0; k < out.size(); ++k) out[k] = m.morph_default_weights[k];
}

bool transform_animated(const Scene& scene, uint32_t node) {
  for (int32_t p = int32_t(node); p >= 0; p = scene.nodes[size_t(p)].parent)
    if (scene.nodes[size_t(p)].animated()) return true;
  return false;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
