#pragma once
// A test-only Samples: explicit scratcher points per time, a rigid scratchee with a transform per
// time or a deforming one with vertex positions per time, and (for proximity.texels) the scratcher
// as a triangle mesh whose vertices are the sample points.
#include <functional>
#include <string>
#include <vector>

#include "texgraph/domain/samples.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace test {

class TestSamples final : public Samples {
 public:
  TriMesh scratchee;
  int uv_set = 0;
  bool rigid = true;
  std::function<glm::dmat4(size_t)> transform;             // rigid; default identity
  std::function<std::vector<glm::vec3>(size_t)> deformed;  // deforming: world positions per time
  std::vector<double> time_list, frame_list;
  std::vector<std::vector<glm::vec3>> points;      // [time][point], world space
  std::vector<std::vector<glm::vec3>> velocities;  // [time][point]; empty: zero velocities
  std::vector<glm::uvec3> scratcher_tris;          // scratcher surface over points[t]
  size_t pairs = 1;
  std::vector<std::string> scratchee_names;  // per pair; empty: all "plate"

  // n times at `fps`, frames 1..n.
  void set_times(size_t n, double fps = 24.0) {
    time_list.resize(n), frame_list.resize(n);
    for (size_t i = 0; i < n; ++i) frame_list[i] = double(i + 1), time_list[i] = double(i + 1) / fps;
  }

  size_t byte_size() const override { return 0; }
  bool serialize(std::ostream&) const override { return false; }
  size_t pair_count() const override { return pairs; }
  Pair pair(size_t p) const override {
    return {"arm", p < scratchee_names.size() ? scratchee_names[p] : std::string("plate")};
  }
  const std::vector<double>& times() const override { return time_list; }
  const std::vector<double>& frames() const override { return frame_list; }
  size_t point_count(size_t) const override { return points.empty() ? 0 : points[0].size(); }
  void scratcher_points(size_t, size_t t, std::vector<glm::vec3>& pos,
                        std::vector<glm::vec3>& vel) const override {
    pos = points.at(t);
    if (velocities.empty())
      vel.assign(pos.size(), glm::vec3(0.f));
    else
      vel = velocities.at(t);
  }
  const TriMesh& scratchee_mesh(size_t) const override { return scratchee; }
  int scratchee_uv_set(size_t) const override { return uv_set; }
  bool scratchee_rigid(size_t) const override { return rigid; }
  glm::dmat4 scratchee_transform(size_t, size_t t) const override {
    return transform ? transform(t) : glm::dmat4(1.0);
  }
  void scratchee_world_positions(size_t, size_t t, std::vector<glm::vec3>& out) const override {
    if (deformed) {
      out = deformed(t);
      return;
    }
    const glm::dmat4 m = scratchee_transform(0, t);
    out.resize(scratchee.positions.size());
    for (size_t i = 0; i < out.size(); ++i)
      out[i] = glm::vec3(m * glm::dvec4(glm::dvec3(scratchee.positions[i]), 1.0));
  }
  bool has_scratcher_surface() const override { return true; }
  const std::vector<glm::uvec3>& scratcher_triangles(size_t) const override { return scratcher_tris; }
  void scratcher_surface_positions(size_t, size_t t, std::vector<glm::vec3>& out) const override {
    out = points.at(t);
  }
};

}  // namespace test
TEXGRAPH_END_NAMESPACE  // namespace texgraph
