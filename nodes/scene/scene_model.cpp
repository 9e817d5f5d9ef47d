#include "scene/scene_model.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "texgraph/domain/scene_error.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

int Scene::find_node(const std::string& name) const {
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].name == name) return int(i);
  return -1;
}

std::vector<std::string> Scene::object_names() const {
  std::vector<std::string> out;
  for (const auto& n : nodes)
    if (!n.meshes.empty()) out.push_back(n.name);
  return out;
}

std::pair<int64_t, int64_t> Scene::frame_range() const {
  if (range_last >= range_first) return {range_first, range_last};
  // Keys stored as float32 land a little off their frame (1/24 s is 0.0416666 s: frame 0.99999):
  // within 1e-3 of a frame they are on it.
  auto on_frame = [](double f, double (*outwards)(double)) {
    return std::abs(f - std::round(f)) < 1e-3 ? std::round(f) : outwards(f);
  };
  const double a = on_frame(time_begin * fps, std::floor), b = on_frame(time_end * fps, std::ceil);
  return {int64_t(a), int64_t(std::max(a, b))};
}

double Scene::key_frame_rate() const {
  std::vector<double> keys;
  for (const auto& n : nodes)
    for (const Track* t : {&n.translation, &n.rotation, &n.scale, &n.weights})
      keys.insert(keys.end(), t->times.begin(), t->times.end());
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  if (keys.size() < 2) return 0;
  auto fits = [&](double rate) {
    for (double t : keys)
      if (std::abs(t * rate - std::round(t * rate)) > 1e-3) return false;
    return true;
  };
  const double rates[] = {24.0, 30.0, 25.0, 60.0, 50.0, 48.0, 120.0, 100.0, 15.0, 12.0};
  // Keys on whole seconds fit every rate and say nothing about it.
  if (std::all_of(std::begin(rates), std::end(rates), fits)) return 0;
  for (double rate : rates)
    if (fits(rate)) return rate;
  return 0;
}

std::vector<std::vector<uint32_t>> Scene::children() const {
  std::vector<std::vector<uint32_t>> out(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].parent >= 0) out[size_t(nodes[i].parent)].push_back(uint32_t(i));
  return out;
}

size_t Scene::vertex_count() const {
  size_t n = 0;
  for (const auto& m : meshes) n += m.positions.size();
  return n;
}

size_t Scene::byte_size() const {
  size_t n = sizeof(Scene) + nodes.size() * sizeof(SceneNode);
  for (const auto& node : nodes)
    for (const Track* t : {&node.translation, &node.rotation, &node.scale, &node.weights})
      n += (t->times.size() + t->values.size()) * sizeof(double);
  for (const auto& m : meshes) {
    n += m.positions.size() * sizeof(glm::vec3) * (2 + m.morph_deltas.size() + m.sequence_positions.size());
    for (const auto& uv : m.uv_sets) n += uv.size() * sizeof(glm::vec2);
    n += m.triangles.size() * sizeof(glm::uvec3);
    n += (m.influence_bones.size() + m.influence_weights.size() + m.influence_offsets.size()) * 4;
    n += m.point_ids.size() * 4;
  }
  return n;
}

std::string Scene::summary() const {
  std::ostringstream s;
  s << object_names().size() << " objects, " << vertex_count() << " vertices, " << nodes.size() << " nodes";
  if (time_end > time_begin) s << ", " << (time_end - time_begin) << " s at " << fps << " fps";
  return s.str();
}

// ---- serialization ----------------------------------------------------------------------------
// Versioned binary layout; vectors are length-prefixed and written as raw little-endian arrays.

namespace {

constexpr uint64_t kMagic = 0x33454e4353475854ull;  // "TXGSCNE3" (3: part names, unit)

template <class T>
void write_vec(std::ostream& o, const std::vector<T>& v) {
  io::write_u64(o, v.size());
  if (!v.empty()) io::write_bytes(o, v.data(), v.size() * sizeof(T));
}

template <class T>
std::vector<T> read_vec(std::istream& i, uint64_t max = uint64_t(1) << 34) {
  uint64_t n = io::read_u64(i);
  if (n > max / sizeof(T)) throw std::runtime_error("scene: corrupt array length");
  std::vector<T> v(n);
  if (n) io::read_bytes(i, v.data(), n * sizeof(T));
  return v;
}

void write_strings(std::ostream& o, const std::vector<std::string>& v) {
  io::write_u64(o, v.size());
  for (const auto& s : v) io::write_string(o, s);
}

std::vector<std::string> read_strings(std::istream& i) {
  uint64_t n = io::read_u64(i);
  if (n > (uint64_t(1) << 24)) throw std::runtime_error("scene: corrupt string list");
  std::vector<std::string> v(n);
  for (auto& s : v) s = io::read_string(i);
  return v;
}

void write_track(std::ostream& o, const Track& t) {
  io::write_u64(o, uint64_t(t.interpolation));
  io::write_u64(o, t.width);
  write_vec(o, t.times);
  write_vec(o, t.values);
}

Track read_track(std::istream& i) {
  Track t;
  uint64_t interp = io::read_u64(i);
  if (interp > 2) throw std::runtime_error("scene: corrupt interpolation");
  t.interpolation = Interpolation(interp);
  t.width = uint32_t(io::read_u64(i));
  t.times = read_vec<double>(i);
  t.values = read_vec<double>(i);
  if (t.values.size() != t.times.size() * t.width * t.elements_per_key())
    throw std::runtime_error("scene: corrupt track");
  return t;
}

}  // namespace

bool Scene::serialize(std::ostream& o) const {
  io::write_u64(o, kMagic);
  io::write_string(o, source);
  io::write_f64(o, fps);
  io::write_u64(o, fps_from_file ? 1 : 0);
  io::write_f64(o, time_begin);
  io::write_f64(o, time_end);
  io::write_f64(o, metres_per_unit);
  io::write_u64(o, uint64_t(range_first));
  io::write_u64(o, uint64_t(range_last));
  io::write_string(o, unit_source);
  write_vec(o, sequence_frames);
  io::write_u64(o, nodes.size());
  for (const auto& n : nodes) {
    io::write_string(o, n.name);
    io::write_u64(o, uint64_t(int64_t(n.parent)));
    io::write_bytes(o, &n.rest, sizeof(n.rest));
    io::write_bytes(o, &n.rest_translation, sizeof(n.rest_translation));
    io::write_bytes(o, &n.rest_rotation, sizeof(n.rest_rotation));
    io::write_bytes(o, &n.rest_scale, sizeof(n.rest_scale));
    for (const Track* t : {&n.translation, &n.rotation, &n.scale, &n.weights}) write_track(o, *t);
    write_vec(o, n.meshes);
  }
  io::write_u64(o, meshes.size());
  for (const auto& m : meshes) {
    io::write_string(o, m.name);
    io::write_string(o, m.source_mesh);
    io::write_u64(o, m.primitive);
    io::write_string(o, m.material);
    write_vec(o, m.positions);
    write_vec(o, m.normals);
    io::write_u64(o, m.uv_sets.size());
    for (const auto& uv : m.uv_sets) write_vec(o, uv);
    write_strings(o, m.uv_set_names);
    io::write_u64(o, uint64_t(int64_t(m.texture_uv_set) + 1));
    write_vec(o, m.triangles);
    io::write_u64(o, m.bones.size());
    for (const auto& b : m.bones) {
      io::write_u64(o, b.node);
      io::write_bytes(o, &b.offset, sizeof(b.offset));
    }
    write_vec(o, m.influence_offsets);
    write_vec(o, m.influence_bones);
    write_vec(o, m.influence_weights);
    io::write_u64(o, m.morph_deltas.size());
    for (const auto& d : m.morph_deltas) write_vec(o, d);
    write_strings(o, m.morph_names);
    write_vec(o, m.morph_default_weights);
    io::write_u64(o, m.sequence_positions.size());
    for (const auto& p : m.sequence_positions) write_vec(o, p);
    write_vec(o, m.point_ids);
  }
  return bool(o);
}

ValuePtr Scene::read(std::istream& i) {
  if (io::read_u64(i) != kMagic) throw std::runtime_error("scene: bad magic or version");
  auto s = std::make_shared<Scene>();
  s->source = io::read_string(i);
  s->fps = io::read_f64(i);
  s->fps_from_file = io::read_u64(i) != 0;
  s->time_begin = io::read_f64(i);
  s->time_end = io::read_f64(i);
  s->metres_per_unit = io::read_f64(i);
  s->range_first = int64_t(io::read_u64(i));
  s->range_last = int64_t(io::read_u64(i));
  s->unit_source = io::read_string(i);
  s->sequence_frames = read_vec<double>(i);
  uint64_t nn = io::read_u64(i);
  if (nn > (uint64_t(1) << 24)) throw std::runtime_error("scene: corrupt node count");
  s->nodes.resize(nn);
  for (auto& n : s->nodes) {
    n.name = io::read_string(i);
    n.parent = int32_t(int64_t(io::read_u64(i)));
    io::read_bytes(i, &n.rest, sizeof(n.rest));
    io::read_bytes(i, &n.rest_translation, sizeof(n.rest_translation));
    io::read_bytes(i, &n.rest_rotation, sizeof(n.rest_rotation));
    io::read_bytes(i, &n.rest_scale, sizeof(n.rest_scale));
    for (Track* t : {&n.translation, &n.rotation, &n.scale, &n.weights}) *t = read_track(i);
    n.meshes = read_vec<uint32_t>(i);
  }
  uint64_t nm = io::read_u64(i);
  if (nm > (uint64_t(1) << 24)) throw std::runtime_error("scene: corrupt mesh count");
  s->meshes.resize(nm);
  for (auto& m : s->meshes) {
    m.name = io::read_string(i);
    m.source_mesh = io::read_string(i);
    m.primitive = uint32_t(io::read_u64(i));
    m.material = io::read_string(i);
    m.positions = read_vec<glm::vec3>(i);
    m.normals = read_vec<glm::vec3>(i);
    uint64_t nuv = io::read_u64(i);
    if (nuv > 64) throw std::runtime_error("scene: corrupt uv set count");
    m.uv_sets.resize(nuv);
    for (auto& uv : m.uv_sets) uv = read_vec<glm::vec2>(i);
    m.uv_set_names = read_strings(i);
    const uint64_t texture_uv = io::read_u64(i);
    if (texture_uv > nuv) throw std::runtime_error("scene: corrupt texture uv set");
    m.texture_uv_set = int(texture_uv) - 1;
    m.triangles = read_vec<glm::uvec3>(i);
    uint64_t nb = io::read_u64(i);
    if (nb > (uint64_t(1) << 20)) throw std::runtime_error("scene: corrupt bone count");
    m.bones.resize(nb);
    for (auto& b : m.bones) {
      b.node = uint32_t(io::read_u64(i));
      io::read_bytes(i, &b.offset, sizeof(b.offset));
    }
    m.influence_offsets = read_vec<uint32_t>(i);
    m.influence_bones = read_vec<uint32_t>(i);
    m.influence_weights = read_vec<float>(i);
    uint64_t nt = io::read_u64(i);
    if (nt > (uint64_t(1) << 16)) throw std::runtime_error("scene: corrupt morph count");
    m.morph_deltas.resize(nt);
    for (auto& d : m.morph_deltas) d = read_vec<glm::vec3>(i);
    m.morph_names = read_strings(i);
    m.morph_default_weights = read_vec<float>(i);
    uint64_t nf = io::read_u64(i);
    if (nf > (uint64_t(1) << 24)) throw std::runtime_error("scene: corrupt sequence length");
    m.sequence_positions.resize(nf);
    for (auto& p : m.sequence_positions) p = read_vec<glm::vec3>(i);
    m.point_ids = read_vec<uint32_t>(i);
  }
  // A cache file is trusted only as far as the structure goes: a damaged one must not index out of range.
  try {
    validate_scene(*s);
  } catch (const SceneError& e) {
    throw std::runtime_error(std::string("scene: ") + e.what());
  }
  return s;
}

// ---- validation -------------------------------------------------------------------------------

namespace {

bool finite(const double* p, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(p[i])) return false;
  return true;
}

void check_track(const Track& t, const std::string& node, const char* what, uint32_t width) {
  if (t.empty()) return;
  if ((width && t.width != width) || t.values.size() != t.times.size() * t.width * t.elements_per_key())
    throw SceneError(SceneInput::Source, "node '" + node + "': malformed " + what + " channel");
  if (!finite(t.times.data(), t.times.size()))
    throw SceneError(SceneInput::Source,
                     "node '" + node + "': " + what + " channel has a non-finite key time");
  for (size_t k = 1; k < t.times.size(); ++k)
    if (t.times[k] < t.times[k - 1])
      throw SceneError(SceneInput::Source,
                       "node '" + node + "': " + what + " channel key times are not ascending");
  for (size_t k = 0; k < t.values.size(); ++k)
    if (!std::isfinite(t.values[k])) {
      size_t key = k / (t.width * t.elements_per_key());
      throw SceneError(SceneInput::Source, "node '" + node + "': " + what +
                                               " channel has a non-finite (NaN or infinite) value at t=" +
                                               std::to_string(t.times[key]) + " s");
    }
  if (width == 4) {
    for (size_t k = 0; k < t.times.size(); ++k) {
      const double* q = t.key_value(k);
      if (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] < 1e-24)
        throw SceneError(SceneInput::Source, "node '" + node + "': rotation key at t=" +
                                                 std::to_string(t.times[k]) + " s is a zero quaternion");
    }
  }
}

template <class V>
bool finite_vecs(const std::vector<V>& v) {
  for (const auto& p : v)
    for (int c = 0; c < V::length(); ++c)
      if (!std::isfinite(p[c])) return false;
  return true;
}

}  // namespace

void validate_scene(const Scene& s) {
  if (!(s.fps > 0) || !std::isfinite(s.fps))
    throw SceneError(SceneInput::Source, "scene frame rate must be positive");
  if (!(s.metres_per_unit >= 0) || !std::isfinite(s.metres_per_unit))
    throw SceneError(SceneInput::Source, "scene unit must be a positive length");
  for (size_t i = 0; i < s.nodes.size(); ++i) {
    const SceneNode& n = s.nodes[i];
    if (n.parent >= int32_t(i))
      throw SceneError(SceneInput::Source, "node '" + n.name + "': parent listed after child");
    if (!finite(&n.rest[0][0], 16) || !finite(&n.rest_translation[0], 3) || !finite(&n.rest_rotation[0], 4) ||
        !finite(&n.rest_scale[0], 3))
      throw SceneError(SceneInput::Source,
                       "node '" + n.name + "' has a non-finite (NaN or infinite) transform");
    check_track(n.translation, n.name, "translation", 3);
    check_track(n.rotation, n.name, "rotation", 4);
    check_track(n.scale, n.name, "scale", 3);
    check_track(n.weights, n.name, "morph weight", 0);
    for (uint32_t m : n.meshes) {
      if (m >= s.meshes.size())
        throw SceneError(SceneInput::Source, "node '" + n.name + "' refers to a missing mesh");
      if (!n.weights.empty() && n.weights.width != s.meshes[m].morph_deltas.size())
        throw SceneError(SceneInput::Source,
                         "node '" + n.name + "': morph weight channel does not match the mesh's targets");
    }
  }
  for (const auto& m : s.meshes) {
    const size_t nv = m.positions.size();
    const std::string what = "mesh '" + m.name + "'";
    if (!finite_vecs(m.positions))
      throw SceneError(SceneInput::Source, what + " has non-finite vertex positions");
    if (!m.normals.empty() && m.normals.size() != nv)
      throw SceneError(SceneInput::Source, what + ": normal count mismatch");
    if (m.uv_set_names.size() != m.uv_sets.size())
      throw SceneError(SceneInput::Source, what + ": uv set names mismatch");
    for (const auto& uv : m.uv_sets) {
      if (uv.size() != nv) throw SceneError(SceneInput::Source, what + ": uv count mismatch");
      if (!finite_vecs(uv)) throw SceneError(SceneInput::Source, what + " has non-finite UVs");
    }
    for (const auto& t : m.triangles)
      if (t.x >= nv || t.y >= nv || t.z >= nv)
        throw SceneError(SceneInput::Source, what + ": triangle index out of range");
    if (m.skinned()) {
      if (m.influence_offsets.size() != nv + 1 || m.influence_offsets.back() != m.influence_bones.size() ||
          m.influence_bones.size() != m.influence_weights.size())
        throw SceneError(SceneInput::Source, what + ": malformed skin weights");
      for (size_t v = 0; v < nv; ++v)
        if (m.influence_offsets[v] > m.influence_offsets[v + 1])
          throw SceneError(SceneInput::Source, what + ": malformed skin");
      for (uint32_t b : m.influence_bones)
        if (b >= m.bones.size())
          throw SceneError(SceneInput::Source, what + ": skin weight names a missing bone");
      for (const auto& b : m.bones) {
        if (b.node >= s.nodes.size())
          throw SceneError(SceneInput::Source, what + ": bone refers to a missing node");
        if (!finite(&b.offset[0][0], 16))
          throw SceneError(SceneInput::Source, what + ": bone has a non-finite offset matrix");
      }
      for (float w : m.influence_weights)
        if (!std::isfinite(w)) throw SceneError(SceneInput::Source, what + " has non-finite skin weights");
    } else if (!m.influence_offsets.empty() || !m.influence_bones.empty()) {
      throw SceneError(SceneInput::Source, what + ": skin weights without bones");
    }
    if (m.morph_names.size() != m.morph_deltas.size() ||
        m.morph_default_weights.size() != m.morph_deltas.size())
      throw SceneError(SceneInput::Source, what + ": malformed morph targets");
    for (const auto& d : m.morph_deltas)
      if (d.size() != nv || !finite_vecs(d))
        throw SceneError(SceneInput::Source, what + ": malformed morph target");
    if (m.sequenced() && m.sequence_positions.size() != s.sequence_frames.size())
      throw SceneError(SceneInput::Source, what + ": sequence frame count mismatch");
    for (const auto& p : m.sequence_positions)
      if (p.size() != nv || !finite_vecs(p))
        throw SceneError(SceneInput::Source, what + ": malformed sequence frame");
    if (!m.point_ids.empty() && m.point_ids.size() != nv)
      throw SceneError(SceneInput::Source, what + ": point id count mismatch");
  }
  for (size_t k = 1; k < s.sequence_frames.size(); ++k)
    if (!(s.sequence_frames[k] > s.sequence_frames[k - 1]))
      throw SceneError(SceneInput::Source, "sequence frames are not ascending");
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph

    TEXGRAPH_REGISTER_VALUE("scene", texgraph::scene::Scene::read);
