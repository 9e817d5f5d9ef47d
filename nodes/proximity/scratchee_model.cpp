#include "proximity/scratchee_model.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <string>

#include "proximity/proximity_error.h"
#include "proximity/uv_islands.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {
namespace {

glm::vec3 transform_point(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.f)); }

// |L^T L - s^2 I| small relative to s^2: L = s * orthogonal.
bool similarity_scale(const glm::dmat3& l, double& scale) {
  const glm::dmat3 g = glm::transpose(l) * l;
  const double s2 = (g[0][0] + g[1][1] + g[2][2]) / 3.0;
  if (!(s2 > 0.0) || !std::isfinite(s2)) return false;
  double err = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) err = std::max(err, std::abs(g[i][j] - (i == j ? s2 : 0.0)));
  if (err > 1e-6 * s2) return false;
  scale = std::sqrt(s2);
  return true;
}

bool finite_matrix(const glm::dmat4& m) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!std::isfinite(m[i][j])) return false;
  return true;
}

std::vector<glm::vec3> transformed_normals(const std::vector<glm::vec3>& normals, const glm::dmat4& m) {
  const glm::mat3 nm = glm::mat3(glm::transpose(glm::inverse(glm::dmat3(m))));
  std::vector<glm::vec3> out(normals.size());
  for (size_t i = 0; i < normals.size(); ++i) {
    const glm::vec3 n = nm * normals[i];
    const float len = glm::length(n);
    out[i] = len > 0.f ? n / len : glm::vec3(0.f);
  }
  return out;
}

}  // namespace

std::vector<glm::vec3> area_weighted_normals(const std::vector<glm::vec3>& positions,
                                             const std::vector<glm::uvec3>& triangles) {
  std::vector<glm::vec3> n(positions.size(), glm::vec3(0.f));
  for (const glm::uvec3& t : triangles) {
    const glm::vec3 c = glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
    n[t.x] += c, n[t.y] += c, n[t.z] += c;
  }
  for (glm::vec3& v : n) {
    const float len = glm::length(v);
    v = len > 0.f ? v / len : glm::vec3(0.f);
  }
  return n;
}

void check_scratchee_mesh(const Samples& samples, size_t pair) {
  const TriMesh& m = samples.scratchee_mesh(pair);
  const std::string name = samples.pair(pair).scratchee;
  const size_t nv = m.positions.size();
  for (const glm::uvec3& t : m.triangles)
    if (t.x >= nv || t.y >= nv || t.z >= nv)
      throw ProximityError(ProximityInput::Samples,
                           "scratchee '" + name + "' has a triangle index out of range");
  const int set = samples.scratchee_uv_set(pair);
  if (set < 0 || size_t(set) >= m.uv_sets.size())
    throw ProximityError(ProximityInput::Samples, "scratchee '" + name + "' has no UV set " +
                                                      std::to_string(set) + " (it has " +
                                                      std::to_string(m.uv_sets.size()) + ")");
  const size_t nuv = m.uv_sets[size_t(set)].size();
  if (nuv != nv)
    throw ProximityError(ProximityInput::Samples, "scratchee '" + name + "': UV set has " +
                                                      std::to_string(nuv) + " entries for " +
                                                      std::to_string(nv) + " vertices");
}

ScratcheeModel::ScratcheeModel(const Samples& samples, size_t pair)
    : samples_(&samples),
      pair_(pair),
      mesh_(&samples.scratchee_mesh(pair)),
      rigid_(samples.scratchee_rigid(pair)) {
  check_scratchee_mesh(samples, pair);
  const TriMesh& m = *mesh_;
  const std::string name = samples.pair(pair).scratchee;
  const size_t nv = m.positions.size();
  uv_ = &m.uv_sets[size_t(samples.scratchee_uv_set(pair))];
  if (!rigid_ || samples.times().empty()) return;

  const glm::dmat4 m0 = samples.scratchee_transform(pair, 0);
  const double det = glm::determinant(glm::dmat3(m0));
  if (!finite_matrix(m0) || !(std::abs(det) > 1e-300))
    throw ProximityError(ProximityInput::Samples,
                         "scratchee '" + name + "' has a singular transform at the first sampled time");
  ref_inv_ = glm::inverse(m0);
  ref_mirrored_ = det < 0.0;
  ref_positions_.resize(nv);
  for (size_t i = 0; i < nv; ++i)
    ref_positions_[i] = glm::vec3(m0 * glm::dvec4(glm::dvec3(m.positions[i]), 1.0));
  if (m.normals.size() == nv) {
    ref_normals_ = transformed_normals(m.normals, m0);
  } else {
    ref_normals_ = area_weighted_normals(ref_positions_, m.triangles);
    if (ref_mirrored_)
      for (glm::vec3& n : ref_normals_) n = -n;
  }
  ref_frames_.resize(m.triangles.size());
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    const glm::uvec3 i = m.triangles[t];
    const glm::vec3 a = ref_positions_[i.x], b = ref_positions_[i.y], c = ref_positions_[i.z];
    glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    n = len > 0.f ? n / len : glm::vec3(0.f);
    ref_frames_[t] = {ref_mirrored_ ? -n : n,
                      uv_jacobian(a, b, c, (*uv_)[i.x], (*uv_)[i.y], (*uv_)[i.z]),
                      {(*uv_)[i.x], (*uv_)[i.y], (*uv_)[i.z]}};
  }
  ref_bvh_.build(ref_positions_, m.triangles, TriangleBvh::Usage::Static);
  ref_bvh_.set_prefetch(ref_frames_.data(), sizeof(TriangleFrame));
}

ScratcheeSetup make_scratchee_setup(const Samples& samples) {
  // The layout reads the mesh without checking it: check first, then build both at once (on one
  // thread they run one after the other; on more, the UV islands overlap the BVH build).
  check_scratchee_mesh(samples, 0);
  ScratcheeSetup setup;
  tbb::parallel_invoke(
      [&] { setup.scratchees = make_pair_scratchees(samples); },
      [&] { setup.layout = make_uv_layout(samples.scratchee_mesh(0), samples.scratchee_uv_set(0)); });
  return setup;
}

PairScratchees make_pair_scratchees(const Samples& samples) {
  PairScratchees out;
  const size_t pairs = samples.pair_count();
  for (size_t p = 0; p < pairs; ++p) {
    const std::string name = samples.pair(p).scratchee;
    if (p > 0 && name != samples.pair(0).scratchee)
      throw ProximityError(ProximityInput::Samples,
                           "pairs have different scratchees ('" + samples.pair(0).scratchee + "' and '" +
                               name +
                               "'): contacts would mix two UV layouts; use one proximity node per scratchee");
    size_t found = out.models.size();
    for (size_t m = 0; m < out.models.size(); ++m)
      if (&out.models[m]->mesh() == &samples.scratchee_mesh(p) &&
          out.models[m]->rigid() == samples.scratchee_rigid(p))
        found = m;
    if (found == out.models.size()) out.models.push_back(std::make_unique<ScratcheeModel>(samples, p));
    out.model_of_pair.push_back(found);
  }
  return out;
}

ScratcheeCursor::ScratcheeCursor(const ScratcheeModel& model, bool need_shading_normals)
    : model_(&model), shading_(need_shading_normals) {}

void ScratcheeCursor::fetch(size_t t, std::vector<glm::vec3>& out) const {
  const ScratcheeModel& m = *model_;
  m.samples().scratchee_world_positions(m.pair(), t, out);
  if (out.size() != m.mesh().positions.size())
    throw ProximityError(ProximityInput::Samples,
                         "scratchee '" + m.samples().pair(m.pair()).scratchee + "' has " +
                             std::to_string(out.size()) + " vertices at time index " + std::to_string(t) +
                             ", its mesh has " + std::to_string(m.mesh().positions.size()));
}

void ScratcheeCursor::place_world(const std::vector<glm::vec3>& positions) {
  if (!world_built_) {
    world_bvh_.build(positions, model_->mesh().triangles, TriangleBvh::Usage::Dynamic);
    world_built_ = true;
  } else {
    world_bvh_.update(positions);
  }
}

void ScratcheeCursor::seek(size_t t) {
  if (t == t_) return;
  const ScratcheeModel& m = *model_;
  const Samples& s = m.samples();
  const auto& times = s.times();
  const size_t last = times.size() - 1;
  const size_t tp = t > 0 ? t - 1 : t, tn = t < last ? t + 1 : t;
  dt_span_ = float(times[tn] - times[tp]);

  if (m.rigid()) {
    const glm::dmat4 mt = s.scratchee_transform(m.pair(), t);
    if (!finite_matrix(mt))
      throw ProximityError(ProximityInput::Samples,
                           "scratchee transform is not finite at time index " + std::to_string(t));
    mirror_ = glm::determinant(glm::dmat3(mt)) < 0.0;
    const glm::dmat4 a = mt * m.reference_inverse();
    double scale = 1.0;
    if (similarity_scale(glm::dmat3(a), scale)) {
      use_ref_ = true;
      identity_ = a == glm::dmat4(1.0);
      scale_ = float(scale);
      from_space_ = glm::mat4(a);
      to_space_ = glm::mat4(glm::inverse(a));
      normal_map_ = glm::mat3(glm::dmat3(a) / scale);
    } else {
      use_ref_ = identity_ = false;
      scale_ = 1.f;
      from_space_ = to_space_ = glm::mat4(1.f);
      const TriMesh& mesh = m.mesh();
      world_.resize(mesh.positions.size());
      for (size_t i = 0; i < world_.size(); ++i)
        world_[i] = glm::vec3(mt * glm::dvec4(glm::dvec3(mesh.positions[i]), 1.0));
      place_world(world_);
      if (shading_) {
        if (mesh.normals.size() == mesh.positions.size()) {
          world_normals_ = transformed_normals(mesh.normals, mt);
        } else {
          world_normals_ = area_weighted_normals(world_, mesh.triangles);
          if (mirror_)
            for (glm::vec3& n : world_normals_) n = -n;
        }
      }
    }
    // Surface velocity of a world point x: (M_{t+1} M_t^-1 x - M_{t-1} M_t^-1 x) / (time_{t+1} - time_{t-1}).
    if (dt_span_ > 0.f) {
      const glm::dmat4 inv_t = glm::inverse(mt);
      const glm::dmat4 d =
          (s.scratchee_transform(m.pair(), tn) - s.scratchee_transform(m.pair(), tp)) * inv_t;
      velocity_map_ = glm::mat4(d / double(times[tn] - times[tp]));
      if (!finite_matrix(glm::dmat4(velocity_map_))) velocity_map_ = glm::mat4(0.f);  // singular placement
    } else {
      velocity_map_ = glm::mat4(0.f);
    }
  } else {
    use_ref_ = identity_ = mirror_ = false;
    scale_ = 1.f;
    from_space_ = to_space_ = glm::mat4(1.f);
    if (t_ != SIZE_MAX && t == t_ + 1 && next_t_ == t) {  // slide the window
      std::swap(prev_, world_);
      std::swap(world_, next_);
      prev_t_ = t_;
    } else {
      fetch(t, world_);
      prev_t_ = SIZE_MAX;
    }
    if (tp != t && prev_t_ != tp) fetch(tp, prev_);
    if (tp == t) prev_ = world_;
    prev_t_ = tp;
    if (tn != t)
      fetch(tn, next_);
    else
      next_ = world_;
    next_t_ = tn;
    place_world(world_);
    if (shading_) world_normals_ = area_weighted_normals(world_, m.mesh().triangles);
  }
  t_ = t;
}

const glm::vec3* ScratcheeCursor::space_vertices() const {
  return use_ref_ ? model_->reference_positions().data() : world_.data();
}

bool ScratcheeCursor::closest(const glm::vec3& p, float radius, SurfaceHit& hit) const {
  ClosestHit h;
  if (use_ref_) {
    if (identity_) {
      if (!model_->reference_bvh().closest(p, radius, h)) return false;
      hit = {h.triangle, h.b1, h.b2, h.point, std::sqrt(h.distance2)};
      return true;
    }
    if (!model_->reference_bvh().closest(transform_point(to_space_, p), radius / scale_, h)) return false;
    hit = {h.triangle, h.b1, h.b2, transform_point(from_space_, h.point), std::sqrt(h.distance2) * scale_};
    return true;
  }
  if (!world_bvh_.closest(p, radius, h)) return false;
  hit = {h.triangle, h.b1, h.b2, h.point, std::sqrt(h.distance2)};
  return true;
}

void ScratcheeCursor::triangle(uint32_t tri, glm::vec3& a, glm::vec3& b, glm::vec3& c) const {
  const glm::uvec3 t = model_->mesh().triangles[tri];
  const glm::vec3* v = space_vertices();
  if (use_ref_ && !identity_) {
    a = transform_point(from_space_, v[t.x]), b = transform_point(from_space_, v[t.y]),
    c = transform_point(from_space_, v[t.z]);
  } else {
    a = v[t.x], b = v[t.y], c = v[t.z];
  }
}

glm::vec3 ScratcheeCursor::geometric_normal(uint32_t tri) const {
  glm::vec3 a, b, c;
  triangle(tri, a, b, c);
  return normal_of(a, b, c);
}

glm::vec3 ScratcheeCursor::normal_of(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) const {
  glm::vec3 n = glm::cross(b - a, c - a);
  const float len = glm::length(n);
  if (!(len > 0.f)) return glm::vec3(0.f);
  n /= len;
  return mirror_ ? -n : n;
}

TriangleFrame ScratcheeCursor::frame(uint32_t tri) const {
  if (use_ref_) {
    // World normal = Q n_ref, and a world tangent v maps to UV as J_ref (A^-1 v) = J_ref Q^T v / s,
    // so the world Jacobian's rows are Q row / s (A = s Q from reference space to world).
    const TriangleFrame& f = model_->reference_frames()[tri];
    if (identity_) return f;
    const float inv = 1.f / scale_;
    return {normal_map_ * f.normal,
            {normal_map_ * f.jacobian.du * inv, normal_map_ * f.jacobian.dv * inv},
            {f.uv[0], f.uv[1], f.uv[2]}};
  }
  glm::vec3 a, b, c;
  triangle(tri, a, b, c);
  const glm::uvec3 i = model_->mesh().triangles[tri];
  const auto& uv = model_->uv();
  return {normal_of(a, b, c), uv_jacobian(a, b, c, uv[i.x], uv[i.y], uv[i.z]), {uv[i.x], uv[i.y], uv[i.z]}};
}

glm::vec3 ScratcheeCursor::shading_normal(uint32_t tri, float b1, float b2) const {
  const glm::uvec3 t = model_->mesh().triangles[tri];
  const std::vector<glm::vec3>& ns = use_ref_ ? model_->reference_normals() : world_normals_;
  if (ns.size() != model_->mesh().positions.size()) return geometric_normal(tri);
  glm::vec3 n = (1.f - b1 - b2) * ns[t.x] + b1 * ns[t.y] + b2 * ns[t.z];
  if (use_ref_) n = normal_map_ * n;
  const float len = glm::length(n);
  return len > 0.f ? n / len : geometric_normal(tri);
}

glm::vec3 ScratcheeCursor::velocity(uint32_t tri, float b1, float b2, const glm::vec3& world_point) const {
  if (model_->rigid()) return glm::vec3(velocity_map_ * glm::vec4(world_point, 1.f));
  if (!(dt_span_ > 0.f)) return glm::vec3(0.f);
  const glm::uvec3 t = model_->mesh().triangles[tri];
  const glm::vec3 d = (1.f - b1 - b2) * (next_[t.x] - prev_[t.x]) + b1 * (next_[t.y] - prev_[t.y]) +
                      b2 * (next_[t.z] - prev_[t.z]);
  return d / dt_span_;
}

bool ScratcheeCursor::segment_blocked(const glm::vec3& a, const glm::vec3& b, float trim) const {
  if (use_ref_) {
    if (identity_) return model_->reference_bvh().segment_blocked(a, b, trim);
    return model_->reference_bvh().segment_blocked(transform_point(to_space_, a),
                                                   transform_point(to_space_, b), trim);
  }
  return world_bvh_.segment_blocked(a, b, trim);
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
