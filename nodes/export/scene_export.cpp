#include "export/scene_export.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "export/tangents.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {
namespace {

using scene::Interpolation;
using scene::SceneMesh;
using scene::SceneNode;
using scene::Track;

// Which UV each corner of one mesh's triangles reads: a mesh's slice of a part's CornerUvs.
struct CornerSlice {
  const CornerUvs* uvs = nullptr;
  size_t first_triangle = 0;
  bool tangents = false;
  const std::vector<int>* variant_materials = nullptr;
};

std::vector<float> flat(const std::vector<glm::vec3>& v) {
  std::vector<float> out;
  out.reserve(v.size() * 3);
  for (const auto& p : v) out.insert(out.end(), {p.x, p.y, p.z});
  return out;
}

// Unit normals, or empty when one cannot be normalized (viewers then shade with face normals).
std::vector<glm::vec3> unit_normals(const std::vector<glm::vec3>& normals) {
  std::vector<glm::vec3> out;
  out.reserve(normals.size());
  for (const glm::vec3& n : normals) {
    const double len = std::sqrt(double(n.x) * n.x + double(n.y) * n.y + double(n.z) * n.z);
    if (!(len > 1e-20) || !std::isfinite(len)) return {};
    out.emplace_back(float(n.x / len), float(n.y / len), float(n.z / len));
  }
  return out;
}

// Up to four influences per vertex (the largest, renormalized to sum 1), as glTF's JOINTS_0 / WEIGHTS_0.
void top_four_influences(const SceneMesh& m, const std::vector<uint32_t>& vertices,
                         std::vector<uint16_t>& joints, std::vector<float>& weights) {
  joints.assign(vertices.size() * 4, 0);
  weights.assign(vertices.size() * 4, 0.f);
  std::vector<std::pair<float, uint32_t>> inf;
  for (size_t i = 0; i < vertices.size(); ++i) {
    const uint32_t v = vertices[i];
    inf.clear();
    for (uint32_t k = m.influence_offsets[v]; k < m.influence_offsets[v + 1]; ++k)
      if (m.influence_weights[k] > 0.f) inf.emplace_back(m.influence_weights[k], m.influence_bones[k]);
    std::sort(inf.begin(), inf.end(),
              [](auto& a, auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
    if (inf.size() > 4) inf.resize(4);
    double sum = 0;
    for (auto& [w, b] : inf) sum += w;
    if (inf.empty() || !(sum > 0)) {
      weights[i * 4] = 1.f;  // an unweighted vertex follows the first joint
      continue;
    }
    for (size_t k = 0; k < inf.size(); ++k) {
      joints[i * 4 + k] = uint16_t(inf[k].second);
      weights[i * 4 + k] = float(inf[k].first / sum);
    }
  }
}

// One glTF primitive: some triangles of a scene mesh.
struct PrimitiveSpec {
  uint32_t mesh = 0;  // index in Scene::meshes
  // With corners, vertices are split where the corner UVs differ and TEXCOORD_0 is those UVs; otherwise
  // the mesh's own UV sets become TEXCOORD_0..n.
  const CornerSlice* corners = nullptr;
  int material = -1;
  const std::vector<uint32_t>* triangles = nullptr;  // indices into the mesh's triangles; null: all
};

json primitive(Builder& b, const SceneMesh& m, const PrimitiveSpec& spec,
               const std::vector<std::vector<glm::vec3>>* targets) {
  const CornerSlice* corners = spec.corners;
  const size_t n_triangles = spec.triangles ? spec.triangles->size() : m.triangles.size();
  auto triangle = [&](size_t k) -> const glm::uvec3& {
    return m.triangles[spec.triangles ? (*spec.triangles)[k] : k];
  };
  std::vector<uint32_t> vertex_of;  // glTF vertex -> mesh vertex
  std::vector<uint32_t> indices;
  std::vector<glm::vec2> corner_uv;  // glTF vertex -> UV (with corners)
  indices.reserve(n_triangles * 3);
  if (corners) {
    std::unordered_map<uint64_t, uint32_t> seen;
    for (size_t t = 0; t < n_triangles; ++t) {
      const glm::uvec3& uvt = corners->uvs->triangles[corners->first_triangle + t];
      for (int c = 0; c < 3; ++c) {
        const uint32_t v = triangle(t)[c], u = uvt[c];
        if (u >= corners->uvs->uv.size()) throw std::invalid_argument("a UV index is outside the UV list");
        const auto [it, fresh] = seen.emplace((uint64_t(v) << 32) | u, uint32_t(vertex_of.size()));
        if (fresh) {
          vertex_of.push_back(v);
          corner_uv.push_back(gltf_uv(corners->uvs->uv[u]));
        }
        indices.push_back(it->second);
      }
    }
  } else if (spec.triangles) {
    // Only the vertices these triangles use, so no attribute holds vertices nothing draws.
    std::unordered_map<uint32_t, uint32_t> seen;
    for (size_t t = 0; t < n_triangles; ++t)
      for (int c = 0; c < 3; ++c) {
        const auto [it, fresh] = seen.emplace(triangle(t)[c], uint32_t(vertex_of.size()));
        if (fresh) vertex_of.push_back(triangle(t)[c]);
        indices.push_back(it->second);
      }
  } else {
    vertex_of.resize(m.positions.size());
    for (uint32_t v = 0; v < vertex_of.size(); ++v) vertex_of[v] = v;
    for (const auto& t : m.triangles) indices.insert(indices.end(), {t.x, t.y, t.z});
  }
  auto gather = [&](const std::vector<glm::vec3>& src) {
    std::vector<glm::vec3> out(vertex_of.size());
    for (size_t i = 0; i < out.size(); ++i) out[i] = src[vertex_of[i]];
    return out;
  };
  const size_t n = vertex_of.size();
  json attributes;
  attributes["POSITION"] = b.add_floats(flat(gather(m.positions)).data(), n, 3);
  std::vector<glm::vec3> normals;
  if (m.normals.size() == m.positions.size()) normals = unit_normals(gather(m.normals));
  // A normal map needs a tangent frame, and glTF ignores tangents without normals.
  if (corners && corners->tangents && normals.empty()) normals = vertex_normals(gather(m.positions), indices);
  if (!normals.empty()) attributes["NORMAL"] = b.add_floats(flat(normals).data(), n, 3);
  if (corners) {
    attributes["TEXCOORD_0"] = b.add_floats(&corner_uv[0].x, n, 2);
    if (corners->tangents) {
      std::vector<glm::vec2> uv_up(n);
      for (size_t i = 0; i < n; ++i) uv_up[i] = gltf_uv(corner_uv[i]);  // back to V up
      const auto tangents = vertex_tangents(gather(m.positions), normals, uv_up, indices);
      attributes["TANGENT"] = b.add_floats(&tangents[0].x, n, 4);
    }
  } else {
    for (size_t s = 0; s < m.uv_sets.size(); ++s) {
      std::vector<glm::vec2> uv(n);
      for (size_t i = 0; i < n; ++i) uv[i] = gltf_uv(m.uv_sets[s][vertex_of[i]]);
      attributes["TEXCOORD_" + std::to_string(s)] = b.add_floats(&uv[0].x, n, 2);
    }
  }
  if (m.skinned()) {
    std::vector<uint16_t> joints;
    std::vector<float> weights;
    top_four_influences(m, vertex_of, joints, weights);
    attributes["JOINTS_0"] = b.add_uints(joints.data(), n, 4, Component::UnsignedShort, Target::ArrayBuffer);
    attributes["WEIGHTS_0"] = b.add_floats(weights.data(), n, 4);
  }
  json p = {{"attributes", attributes},
            {"indices", b.add_indices(indices)},
            {"mode", int(PrimitiveMode::Triangles)}};
  if (spec.material >= 0) p["material"] = spec.material;
  if (corners && corners->variant_materials && !corners->variant_materials->empty()) {
    json mappings = json::array();
    for (size_t v = 0; v < corners->variant_materials->size(); ++v)
      mappings.push_back({{"material", (*corners->variant_materials)[v]}, {"variants", {v}}});
    p["extensions"]["KHR_materials_variants"]["mappings"] = std::move(mappings);
  }
  if (targets) {
    json list = json::array();
    for (const auto& d : *targets) list.push_back({{"POSITION", b.add_floats(flat(gather(d)).data(), n, 3)}});
    p["targets"] = std::move(list);
  }
  return p;
}

// An OBJ sequence's frames as morph targets (offsets from the mesh's positions), so a weights animation
// with one key per stored frame, weight 1 on that frame's target, replays it with the same linear blend
// between frames. Empty when the targets would exceed kMaxSequenceFloats.
constexpr size_t kMaxSequenceFloats = size_t(1) << 25;
std::vector<std::vector<glm::vec3>> sequence_targets(const SceneMesh& m) {
  if (m.sequence_positions.size() * m.positions.size() * 3 > kMaxSequenceFloats) return {};
  std::vector<std::vector<glm::vec3>> out(m.sequence_positions.size());
  for (size_t k = 0; k < out.size(); ++k) {
    out[k].resize(m.positions.size());
    for (size_t v = 0; v < m.positions.size(); ++v) out[k][v] = m.sequence_positions[k][v] - m.positions[v];
  }
  return out;
}

// A glTF mesh of primitives of some of a node's scene meshes; -1 if none has triangles. Morph targets are
// written when every mesh has the same number of them (glTF requires it of a mesh's primitives);
// `targets` says how many and `sequence` whether they are an OBJ sequence's frames.
int add_mesh(Builder& b, const scene::Scene& scene, const std::string& name,
             const std::vector<PrimitiveSpec>& specs, size_t& targets, bool& sequence) {
  std::vector<std::vector<std::vector<glm::vec3>>> deltas(specs.size());
  sequence = !specs.empty();
  for (const PrimitiveSpec& sp : specs)
    sequence = sequence && scene.meshes[sp.mesh].sequenced() && !scene.meshes[sp.mesh].has_morphs();
  for (size_t k = 0; k < specs.size(); ++k)
    deltas[k] =
        sequence ? sequence_targets(scene.meshes[specs[k].mesh]) : scene.meshes[specs[k].mesh].morph_deltas;
  targets = deltas.empty() ? 0 : deltas[0].size();
  for (const auto& d : deltas)
    if (d.size() != targets) targets = 0;
  if (targets == 0) sequence = false;
  json prims = json::array();
  uint32_t first_mesh = 0;
  for (size_t k = 0; k < specs.size(); ++k) {
    const SceneMesh& m = scene.meshes[specs[k].mesh];
    if (m.triangles.empty() || m.positions.empty() || (specs[k].triangles && specs[k].triangles->empty()))
      continue;
    if (prims.empty()) first_mesh = specs[k].mesh;
    prims.push_back(primitive(b, m, specs[k], targets > 0 ? &deltas[k] : nullptr));
  }
  if (prims.empty()) {
    targets = 0;
    return -1;
  }
  json mesh = {{"name", name}, {"primitives", std::move(prims)}};
  if (targets > 0) {
    const SceneMesh& m0 = scene.meshes[first_mesh];
    std::vector<float> w(targets, 0.f);
    for (size_t t = 0; t < targets && t < m0.morph_default_weights.size(); ++t)
      w[t] = m0.morph_default_weights[t];
    if (sequence) w[0] = 1.f;  // at rest: the first stored frame
    mesh["weights"] = w;
    if (m0.morph_names.size() == targets) mesh["extras"] = {{"targetNames", m0.morph_names}};
  }
  return b.add("meshes", std::move(mesh));
}

int add_skin(Builder& b, const SceneMesh& m) {
  std::vector<float> ibm;
  json joints = json::array();
  for (const auto& bone : m.bones) {
    joints.push_back(bone.node);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) ibm.push_back(float(bone.offset[c][r]));  // column-major, as glTF
  }
  const int acc = b.add_floats(ibm.data(), m.bones.size(), 16, Target::None);
  return b.add("skins", {{"joints", joints}, {"inverseBindMatrices", acc}, {"name", m.name}});
}

bool is_identity(const glm::dmat4& m) { return m == glm::dmat4(1.0); }

// The weights track that replays an OBJ sequence stored as morph targets: at stored frame k all weight on
// target k, linear in between (as the sequence's own evaluation blends the bracketing frames).
Track sequence_weights(const scene::Scene& scene) {
  Track t;
  t.interpolation = Interpolation::Linear;
  t.width = uint32_t(scene.sequence_frames.size());
  for (size_t k = 0; k < scene.sequence_frames.size(); ++k) {
    t.times.push_back(scene.sequence_frames[k] / scene.fps);
    for (size_t j = 0; j < t.width; ++j) t.values.push_back(j == k ? 1.0 : 0.0);
  }
  return t;
}

void set_trs(json& node, const SceneNode& n) {
  const glm::dvec3 t = n.rest_translation, s = n.rest_scale;
  glm::dquat q = glm::normalize(n.rest_rotation);
  if (t != glm::dvec3(0.0)) node["translation"] = {t.x, t.y, t.z};
  if (q != glm::dquat(1.0, 0.0, 0.0, 0.0)) node["rotation"] = {q.x, q.y, q.z, q.w};
  if (s != glm::dvec3(1.0)) node["scale"] = {s.x, s.y, s.z};
}

// Keys kept in a glTF sampler: times must be >= 0 and strictly increasing as floats.
std::vector<size_t> usable_keys(const Track& t) {
  std::vector<size_t> keep;
  float last = -1.f;
  for (size_t k = 0; k < t.times.size(); ++k) {
    const float time = float(t.times[k]);
    if (!(time >= 0.f) || (!keep.empty() && !(time > last))) continue;
    keep.push_back(k);
    last = time;
  }
  return keep;
}

class AnimationWriter {
 public:
  explicit AnimationWriter(Builder& b) : b_(b) {}

  void channel(const Track& track, int node, const char* path) {
    if (track.empty() || track.width == 0) return;
    const std::vector<size_t> keys = usable_keys(track);
    if (keys.empty()) return;
    std::vector<float> times;
    for (size_t k : keys) times.push_back(float(track.times[k]));
    const size_t per_key = track.elements_per_key() * track.width;
    std::vector<float> values;
    values.reserve(keys.size() * per_key);
    const bool rotation = std::string(path) == "rotation";
    for (size_t k : keys) {
      const double* v = track.values.data() + k * per_key;
      for (size_t e = 0; e < track.elements_per_key(); ++e) {
        const double* el = v + e * track.width;
        const bool is_value = track.elements_per_key() == 1 || e == 1;
        double norm = 1.0;
        if (rotation && is_value) {
          norm = std::sqrt(el[0] * el[0] + el[1] * el[1] + el[2] * el[2] + el[3] * el[3]);
          if (!(norm > 0)) norm = 1.0;
        }
        for (uint32_t c = 0; c < track.width; ++c) values.push_back(float(el[c] / norm));
      }
    }
    auto [it, fresh] = inputs_.emplace(times, -1);
    if (fresh) it->second = b_.add_floats(times.data(), times.size(), 1, Target::None);
    const bool weights = std::string(path) == "weights";
    const int output = b_.add_floats(values.data(), weights ? values.size() : values.size() / track.width,
                                     weights ? 1 : int(track.width), Target::None);
    const char* interp = track.interpolation == Interpolation::Step     ? "STEP"
                         : track.interpolation == Interpolation::Linear ? "LINEAR"
                                                                        : "CUBICSPLINE";
    samplers_.push_back({{"input", it->second}, {"output", output}, {"interpolation", interp}});
    channels_.push_back({{"sampler", samplers_.size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  }

  void finish(const std::string& name) {
    if (channels_.empty()) return;
    b_.add("animations", {{"name", name}, {"samplers", samplers_}, {"channels", channels_}});
  }

 private:
  Builder& b_;
  std::map<std::vector<float>, int> inputs_;  // one input accessor per distinct key times
  json samplers_ = json::array(), channels_ = json::array();
};

}  // namespace

void add_scene(Builder& b, const scene::Scene& scene, const std::vector<TexturedPart>& parts,
               const SceneExportOptions& options) {
  // What each (node, mesh) draws: the part's triangles with the part's material and corner UVs, and
  // the mesh's other triangles (a selector part may take only some) as they are.
  struct MeshCut {
    CornerSlice slice;
    int material = -1;
    const std::vector<uint32_t>* part_triangles = nullptr;  // null: the whole mesh is the part's
    std::vector<uint32_t> rest;                             // the mesh's triangles not in the part
  };
  std::map<std::pair<uint32_t, uint32_t>, MeshCut> cuts;
  for (const TexturedPart& part : parts) {
    std::vector<scene::PartPiece> node_pieces;
    const std::vector<scene::PartPiece>* pieces = &part.pieces;
    if (part.pieces.empty()) {
      const int node = scene.find_node(part.node);
      if (node < 0) throw std::invalid_argument("part '" + part.node + "' is not a node of the scene");
      for (uint32_t mi : scene.nodes[size_t(node)].meshes)
        node_pieces.push_back({.node = uint32_t(node), .mesh = mi, .triangles = {}});
      pieces = &node_pieces;
    }
    if (!part.variant_materials.empty() && part.variant_materials.size() != options.variants.size())
      throw std::invalid_argument("part '" + part.node + "' has " +
                                  std::to_string(part.variant_materials.size()) + " variant materials for " +
                                  std::to_string(options.variants.size()) + " variants");
    size_t first = 0;
    for (const scene::PartPiece& piece : *pieces) {
      if (piece.node >= scene.nodes.size() || piece.mesh >= scene.meshes.size())
        throw std::invalid_argument("part '" + part.node + "' names a node or mesh outside the scene");
      const auto& node_meshes = scene.nodes[piece.node].meshes;
      if (std::find(node_meshes.begin(), node_meshes.end(), piece.mesh) == node_meshes.end())
        throw std::invalid_argument("part '" + part.node + "' takes a mesh its node does not place");
      const size_t n_mesh = scene.meshes[piece.mesh].triangles.size();
      const auto [it, fresh] = cuts.try_emplace({piece.node, piece.mesh});
      if (!fresh) throw std::invalid_argument("part '" + part.node + "' overlaps another part");
      MeshCut& cut = it->second;
      cut.slice = {&part.uvs, first, part.tangents, &part.variant_materials};
      cut.material = part.material;
      if (!piece.all) {
        cut.part_triangles = &piece.triangles;
        std::vector<bool> in_part(n_mesh, false);
        for (uint32_t t : piece.triangles) {
          if (t >= n_mesh)
            throw std::invalid_argument("part '" + part.node + "' has a triangle out of range");
          in_part[t] = true;
        }
        for (uint32_t t = 0; t < n_mesh; ++t)
          if (!in_part[t]) cut.rest.push_back(t);
      }
      first += piece.all ? n_mesh : piece.triangles.size();
    }
    if (first != part.uvs.triangles.size())
      throw std::invalid_argument("part '" + part.node + "' has " + std::to_string(first) +
                                  " triangles, its UVs cover " + std::to_string(part.uvs.triangles.size()));
  }

  const auto children = scene.children();
  const size_t n_nodes = scene.nodes.size();
  json nodes = json::array();
  json extra_roots = json::array();
  struct MorphCarrier {
    int node;  // glTF node
    size_t targets;
    bool sequence;
  };
  std::vector<std::vector<MorphCarrier>> mesh_nodes(n_nodes);  // glTF nodes carrying a node's morphs
  struct Pending {
    json node;
    size_t scene_node;
    size_t targets;
    bool sequence;
  };
  std::vector<Pending> skinned_roots;
  for (size_t i = 0; i < n_nodes; ++i) {
    const SceneNode& sn = scene.nodes[i];
    json node = {{"name", sn.name}};
    set_trs(node, sn);
    if (!children[i].empty()) node["children"] = children[i];
    std::vector<uint32_t> rigid, skinned;
    for (uint32_t mi : sn.meshes) (scene.meshes[mi].skinned() ? skinned : rigid).push_back(mi);
    // The primitives of mesh mi on this node: the part's triangles and the rest, or the whole mesh.
    auto specs_of = [&](uint32_t mi, std::vector<PrimitiveSpec>& out) {
      const auto it = cuts.find({uint32_t(i), mi});
      if (it == cuts.end()) {
        out.push_back({mi, nullptr, options.default_material, nullptr});
        return;
      }
      const MeshCut& cut = it->second;
      out.push_back({mi, &cut.slice, cut.material, cut.part_triangles});
      if (cut.part_triangles) out.push_back({mi, nullptr, options.default_material, &cut.rest});
    };
    if (!rigid.empty()) {
      std::vector<PrimitiveSpec> specs;
      for (uint32_t mi : rigid) specs_of(mi, specs);
      size_t targets = 0;
      bool sequence = false;
      const int mesh = add_mesh(b, scene, sn.name, specs, targets, sequence);
      if (mesh >= 0) {
        node["mesh"] = mesh;
        if (targets) mesh_nodes[i].push_back({int(i), targets, sequence});
      }
    }
    // glTF ignores a skinned mesh node's transform and warns unless it is an untransformed root, so a
    // skinned mesh goes on such a node: this one when it can, else a new root of the same name.
    const bool can_carry =
        sn.parent < 0 && is_identity(sn.rest) && !sn.animated() && rigid.empty() && skinned.size() == 1;
    for (uint32_t mi : skinned) {
      size_t targets = 0;
      bool sequence = false;
      std::vector<PrimitiveSpec> specs;
      specs_of(mi, specs);
      const int mesh = add_mesh(b, scene, scene.meshes[mi].name.empty() ? sn.name : scene.meshes[mi].name,
                                specs, targets, sequence);
      if (mesh < 0) continue;
      const int skin = add_skin(b, scene.meshes[mi]);
      if (can_carry) {
        node["mesh"] = mesh;
        node["skin"] = skin;
        if (targets) mesh_nodes[i].push_back({int(i), targets, sequence});
      } else {
        skinned_roots.push_back({{{"name", sn.name}, {"mesh", mesh}, {"skin", skin}}, i, targets, sequence});
      }
    }
    nodes.push_back(std::move(node));
  }
  json roots = json::array();
  for (size_t i = 0; i < n_nodes; ++i)
    if (scene.nodes[i].parent < 0) roots.push_back(i);
  for (auto& r : skinned_roots) {
    const int index = int(nodes.size());
    nodes.push_back(std::move(r.node));
    roots.push_back(index);
    if (r.targets) mesh_nodes[r.scene_node].push_back({index, r.targets, r.sequence});
  }
  b.doc()["nodes"] = std::move(nodes);
  b.doc()["scenes"] = json::array({{{"name", scene.source}, {"nodes", roots}}});
  if (!options.variants.empty()) {
    json variants = json::array();
    for (const auto& name : options.variants) variants.push_back({{"name", name}});
    b.doc()["extensions"]["KHR_materials_variants"]["variants"] = std::move(variants);
    b.doc()["extensionsUsed"].push_back("KHR_materials_variants");
  }
  b.doc()["scene"] = 0;

  if (!options.animation) return;
  AnimationWriter anim(b);
  const Track sequence = sequence_weights(scene);
  for (size_t i = 0; i < n_nodes; ++i) {
    const SceneNode& sn = scene.nodes[i];
    anim.channel(sn.translation, int(i), "translation");
    anim.channel(sn.rotation, int(i), "rotation");
    anim.channel(sn.scale, int(i), "scale");
    for (const MorphCarrier& c : mesh_nodes[i]) {
      if (c.sequence && sequence.width == c.targets)
        anim.channel(sequence, c.node, "weights");
      else if (!c.sequence && sn.weights.width == c.targets)
        anim.channel(sn.weights, c.node, "weights");
    }
  }
  anim.finish(options.animation_name);
}

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
