#include "scene/host_scene.h"

#include <cmath>
#include <map>
#include <mutex>
#include <ostream>
#include <streambuf>

#include "scene/primitives.h"
#include "texgraph/builtin_source.h"
#include "texgraph/domain/scene_error.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace {

// Feeds what a Scene serializes into a Hasher, so the content hash needs no second copy of the scene.
class HashingBuf final : public std::streambuf {
 public:
  Hasher hasher;

 protected:
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    hasher.bytes(s, size_t(n));
    return n;
  }
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) {
      const char ch = char(c);
      hasher.bytes(&ch, 1);
    }
    return traits_type::not_eof(c);
  }
};

Hash128 content_hash(const Scene& s) {
  HashingBuf buf;
  std::ostream out(&buf);
  s.serialize(out);
  return buf.hasher.finish();
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

SceneMesh mesh_of(HostObject& o, size_t frame_count) {
  const std::string what = "object '" + o.name + "'";
  if (o.positions.empty()) throw SceneError(SceneInput::Source, what + " has no positions");
  if (o.positions.size() != 1 && o.positions.size() != frame_count)
    throw SceneError(SceneInput::Source, what + " has positions for " + std::to_string(o.positions.size()) +
                                             " frames; the scene has " + std::to_string(frame_count));
  const size_t points = o.positions[0].size();
  for (const auto& f : o.positions) {
    if (f.size() != points)
      throw SceneError(SceneInput::Source, what + ": the point count changes between frames");
    for (const auto& p : f)
      if (!finite(p)) throw SceneError(SceneInput::Source, what + " has non-finite positions");
  }
  const size_t corners = o.corner_points.empty() ? points : o.corner_points.size();
  for (uint32_t p : o.corner_points)
    if (p >= points)
      throw SceneError(SceneInput::Source, what + ": a corner refers to point " + std::to_string(p) + " of " +
                                               std::to_string(points));
  for (const auto& t : o.triangles)
    if (t.x >= corners || t.y >= corners || t.z >= corners)
      throw SceneError(SceneInput::Source,
                       what + ": a triangle refers to a corner past " + std::to_string(corners));
  if (o.uv_set_names.size() != o.uv_sets.size())
    throw SceneError(SceneInput::Source, what + ": UV set names and UV sets differ in number");
  for (const auto& uv : o.uv_sets)
    if (uv.size() != corners)
      throw SceneError(SceneInput::Source, what + ": a UV set does not have one UV per corner");
  if (!o.normals.empty() && o.normals.size() != corners)
    throw SceneError(SceneInput::Source, what + ": normals must be one per corner");
  if (o.texture_uv_set >= int(o.uv_sets.size()))
    throw SceneError(SceneInput::Source, what + ": the texture's UV set is not among its UV sets");

  auto expand = [&](const std::vector<glm::vec3>& frame) {
    if (o.corner_points.empty()) return frame;
    std::vector<glm::vec3> out(corners);
    for (size_t c = 0; c < corners; ++c) out[c] = frame[o.corner_points[c]];
    return out;
  };
  SceneMesh m;
  m.name = o.name;
  m.positions = expand(o.positions[0]);
  m.triangles = std::move(o.triangles);
  m.uv_sets = std::move(o.uv_sets);
  m.uv_set_names = std::move(o.uv_set_names);
  m.texture_uv_set = o.texture_uv_set;
  if (!o.corner_points.empty()) m.point_ids = o.corner_points;
  bool moves = false;
  for (size_t f = 1; !moves && f < o.positions.size(); ++f) moves = o.positions[f] != o.positions[0];
  if (moves)
    for (const auto& f : o.positions) m.sequence_positions.push_back(expand(f));
  m.normals = std::move(o.normals);
  if (m.normals.empty()) compute_normals(m);
  return m;
}

struct Registry {
  std::mutex mutex;
  std::map<std::string, HostScene> scenes;
};
Registry& registry() {
  static auto* r = new Registry();  // never destroyed: hosts may call in while their process exits
  return *r;
}

}  // namespace

std::shared_ptr<Scene> build_host_scene(const std::string& name, double fps,
                                        const std::vector<double>& frames, std::vector<HostObject> objects) {
  if (!(fps > 0) || !std::isfinite(fps))
    throw SceneError(SceneInput::Source, "host scene fps must be positive");
  if (frames.empty()) throw SceneError(SceneInput::Source, "a host scene needs at least one frame");
  for (size_t k = 0; k < frames.size(); ++k)
    if (!std::isfinite(frames[k]) || (k > 0 && !(frames[k] > frames[k - 1])))
      throw SceneError(SceneInput::Source, "host scene frame numbers must be finite and ascending");
  auto s = std::make_shared<Scene>();
  s->source = host_source(name);
  s->fps = fps;
  s->fps_from_file = true;
  s->sequence_frames = frames;
  s->time_begin = frames.front() / fps;
  s->time_end = frames.back() / fps;
  for (auto& o : objects) {
    if (s->find_node(o.name) >= 0)
      throw SceneError(SceneInput::Source, "two objects are named '" + o.name + "'");
    SceneNode node;
    node.name = o.name;
    node.meshes = {uint32_t(s->meshes.size())};
    s->meshes.push_back(mesh_of(o, frames.size()));
    s->nodes.push_back(std::move(node));
  }
  validate_scene(*s);
  return s;
}

void register_host_scene(const std::string& name, std::shared_ptr<const Scene> scene) {
  HostScene h{scene, content_hash(*scene)};
  std::lock_guard lock(registry().mutex);
  registry().scenes[name] = std::move(h);
}

bool unregister_host_scene(const std::string& name) {
  std::lock_guard lock(registry().mutex);
  return registry().scenes.erase(name) > 0;
}

std::vector<std::string> host_scene_names() {
  std::lock_guard lock(registry().mutex);
  std::vector<std::string> names;
  for (auto& [n, _] : registry().scenes) names.push_back(n);
  return names;
}

HostScene find_host_scene(const std::string& source) {
  const std::string name(host_name(source));
  std::lock_guard lock(registry().mutex);
  auto it = registry().scenes.find(name);
  if (it == registry().scenes.end()) {
    std::string list;
    for (auto& [n, _] : registry().scenes) list += (list.empty() ? "" : ", ") + host_source(n);
    throw SceneError(SceneInput::Source,
                     "no host scene '" + source + "' is registered" +
                         (list.empty() ? std::string(" (the host registers one before evaluating)")
                                       : " (registered: " + list + ")"));
  }
  return it->second;
}

std::string host_scene_fingerprint(const std::string& source) {
  try {
    return "host content " + find_host_scene(source).content.hex();
  } catch (const SceneError&) {
    return "host scene missing";
  }
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
