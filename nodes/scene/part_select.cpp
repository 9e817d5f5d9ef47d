#include "scene/part_select.h"

#include <algorithm>
#include <map>

#include "scene/name_match.h"
#include "texgraph/domain/scene_error.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace {

struct KindInfo {
  SelectorKind kind;
  const char* prefix;    // as written in a selector
  const char* singular;  // for messages
  const char* plural;
};
constexpr KindInfo kKinds[] = {
    {SelectorKind::Material, "material:", "material", "materials"},
    {SelectorKind::Mesh, "mesh:", "mesh", "meshes"},
    {SelectorKind::Primitive, "primitive:", "primitive", "primitives (MESH/INDEX)"},
    {SelectorKind::Joint, "joint:", "joint", "joints"},
    {SelectorKind::Node, "", "object", "objects"}};

const KindInfo& info(SelectorKind k) {
  for (const auto& i : kKinds)
    if (i.kind == k) return i;
  return kKinds[4];
}

void add_unique(std::vector<std::string>& v, const std::string& s) {
  if (!s.empty() && std::find(v.begin(), v.end(), s) == v.end()) v.push_back(s);
}

// Which of `names` the pattern picks: the names equal to it when there are any (a literal name is
// never read as a glob), else those it matches as a glob, namespaces ignored.
std::vector<size_t> pick(const std::vector<std::string>& names, const std::string& pattern) {
  std::vector<size_t> out;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == pattern) out.push_back(i);
  if (!out.empty()) return out;
  for (size_t i = 0; i < names.size(); ++i)
    if (name_matches(pattern, names[i])) out.push_back(i);
  return out;
}

std::string listing(const std::vector<std::string>& names) {
  if (names.empty()) return "(none)";
  std::string s;
  const size_t shown = std::min<size_t>(names.size(), 40);
  for (size_t k = 0; k < shown; ++k) s += (k ? ", " : "") + names[k];
  if (names.size() > shown) s += ", ... (" + std::to_string(names.size()) + " in all)";
  return s;
}

std::string primitive_name(const SceneMesh& m) { return m.source_mesh + "/" + std::to_string(m.primitive); }

// Every (node, mesh) placement, in scene order.
template <class F>
void for_each_instance(const Scene& scene, F&& f) {
  for (uint32_t n = 0; n < scene.nodes.size(); ++n)
    for (uint32_t m : scene.nodes[n].meshes) f(n, m);
}

}  // namespace

size_t ScenePart::triangle_count(const Scene& scene) const {
  size_t n = 0;
  for (const auto& p : pieces) n += p.all ? scene.meshes[p.mesh].triangles.size() : p.triangles.size();
  return n;
}

SelectorKind selector_kind(const std::string& s) {
  for (const auto& k : kKinds)
    if (k.prefix[0] && s.rfind(k.prefix, 0) == 0) return k.kind;
  return SelectorKind::Node;
}

std::string part_short_name(const std::string& part_name) {
  if (selector_kind(part_name) == SelectorKind::Node) return part_name;
  return part_name.substr(part_name.find(':') + 1);
}

std::vector<std::string> material_names(const Scene& scene) {
  std::vector<std::string> out;
  for_each_instance(scene, [&](uint32_t, uint32_t m) { add_unique(out, scene.meshes[m].material); });
  return out;
}

std::vector<std::string> mesh_names(const Scene& scene) {
  std::vector<std::string> out;
  for_each_instance(scene, [&](uint32_t, uint32_t m) { add_unique(out, scene.meshes[m].source_mesh); });
  return out;
}

std::vector<std::string> primitive_names(const Scene& scene) {
  std::vector<std::string> out;
  for_each_instance(scene, [&](uint32_t, uint32_t m) { add_unique(out, primitive_name(scene.meshes[m])); });
  return out;
}

std::vector<std::string> joint_names(const Scene& scene) {
  std::vector<std::string> out;
  for_each_instance(scene, [&](uint32_t, uint32_t m) {
    for (const auto& b : scene.meshes[m].bones) add_unique(out, scene.nodes[b.node].name);
  });
  return out;
}

std::vector<int32_t> dominant_joints(const Scene& scene, uint32_t mesh) {
  const SceneMesh& m = scene.meshes[mesh];
  std::vector<int32_t> out(m.triangles.size(), -1);
  if (!m.skinned()) return out;
  std::vector<double> sum(m.bones.size(), 0.0);
  std::vector<uint32_t> touched;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    touched.clear();
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = m.triangles[t][c];
      for (uint32_t i = m.influence_offsets[v]; i < m.influence_offsets[v + 1]; ++i) {
        const uint32_t b = m.influence_bones[i];
        if (sum[b] == 0) touched.push_back(b);
        sum[b] += m.influence_weights[i];
      }
    }
    // Ties go to the lowest bone index, so the answer does not depend on weight order.
    std::sort(touched.begin(), touched.end());
    double best = 0;
    for (uint32_t b : touched) {
      if (sum[b] > best) best = sum[b], out[t] = int32_t(m.bones[b].node);
      sum[b] = 0;
    }
  }
  return out;
}

std::vector<ScenePart> select_parts(const Scene& scene, const std::string& selector, SceneInput input) {
  if (selector.empty()) throw SceneError(input, "empty part selector");
  const SelectorKind kind = selector_kind(selector);
  const KindInfo& ki = info(kind);
  const std::string pattern = selector.substr(std::string(ki.prefix).size());
  if (pattern.empty()) throw SceneError(input, "'" + selector + "' names nothing after '" + ki.prefix + "'");
  std::vector<ScenePart> out;
  std::vector<std::string> have;

  if (kind == SelectorKind::Node) {
    std::vector<std::string> names;
    std::vector<uint32_t> index;
    for (uint32_t n = 0; n < scene.nodes.size(); ++n)
      if (!scene.nodes[n].meshes.empty()) names.push_back(scene.nodes[n].name), index.push_back(n);
    for (size_t i : pick(names, pattern)) {
      ScenePart part{names[i], {}};
      for (uint32_t m : scene.nodes[index[i]].meshes) part.pieces.push_back({index[i], m, true, {}});
      out.push_back(std::move(part));
    }
    if (!out.empty()) return out;
    std::string msg = "no object matches '" + pattern + "' (namespaces ignored)";
    for (const auto& n : scene.nodes)
      if (n.meshes.empty() && name_matches(pattern, n.name)) {
        msg += "; node '" + n.name + "' has no geometry";
        break;
      }
    // The name may be a part inside a merged mesh: say which selector would find it.
    for (const auto& [k, list] : {std::pair{"material:", material_names(scene)},
                                  {"mesh:", mesh_names(scene)},
                                  {"joint:", joint_names(scene)}})
      if (!pick(list, pattern).empty()) {
        msg += std::string("; there is a ") + std::string(k).substr(0, std::string(k).size() - 1) + " '" +
               list[pick(list, pattern)[0]] + "': select it with '" + k + pattern + "'";
        break;
      }
    msg += "; the scene's objects are: " + listing(names);
    throw SceneError(input, msg);
  }

  if (kind == SelectorKind::Material || kind == SelectorKind::Mesh || kind == SelectorKind::Primitive) {
    auto key = [&](const SceneMesh& m) {
      return kind == SelectorKind::Material ? m.material
             : kind == SelectorKind::Mesh   ? m.source_mesh
                                            : primitive_name(m);
    };
    have = kind == SelectorKind::Material ? material_names(scene)
           : kind == SelectorKind::Mesh   ? mesh_names(scene)
                                          : primitive_names(scene);
    for (size_t i : pick(have, pattern)) {
      ScenePart part{ki.prefix + have[i], {}};
      for_each_instance(scene, [&](uint32_t n, uint32_t m) {
        if (key(scene.meshes[m]) == have[i]) part.pieces.push_back({n, m, true, {}});
      });
      out.push_back(std::move(part));
    }
  } else {  // joint
    have = joint_names(scene);
    const auto picked = pick(have, pattern);
    if (!picked.empty()) {
      std::map<std::pair<uint32_t, uint32_t>, std::vector<int32_t>> dominant;
      for_each_instance(scene, [&](uint32_t n, uint32_t m) {
        if (scene.meshes[m].skinned()) dominant[{n, m}] = dominant_joints(scene, m);
      });
      for (size_t i : picked) {
        const int joint = scene.find_node(have[i]);
        ScenePart part{ki.prefix + have[i], {}};
        for_each_instance(scene, [&](uint32_t n, uint32_t m) {
          if (int(n) == joint && !scene.meshes[m].skinned()) {
            part.pieces.push_back({n, m, true, {}});
            return;
          }
          auto it = dominant.find({n, m});
          if (it == dominant.end()) return;
          PartPiece piece{n, m, false, {}};
          for (uint32_t t = 0; t < it->second.size(); ++t)
            if (it->second[t] == joint) piece.triangles.push_back(t);
          if (!piece.triangles.empty()) part.pieces.push_back(std::move(piece));
        });
        // A glob passes over joints that hold no triangles (bones between parts); a name does not.
        if (part.pieces.empty() && picked.size() == 1)
          throw SceneError(input, "no triangles are skinned mostly to joint '" + have[i] + "'");
        if (!part.pieces.empty()) out.push_back(std::move(part));
      }
    }
  }
  if (out.empty())
    throw SceneError(input, std::string("no ") + ki.singular + " matches '" + pattern + "'; the scene's " +
                                ki.plural + " are: " + listing(have));
  return out;
}

std::vector<ScenePart> select_parts(const Scene& scene, const std::vector<std::string>& selectors,
                                    SceneInput input) {
  if (selectors.empty()) throw SceneError(input, "no parts given");
  std::vector<ScenePart> out;
  for (const auto& s : selectors)
    for (auto& part : select_parts(scene, s, input))
      if (std::none_of(out.begin(), out.end(), [&](const ScenePart& p) { return p.name == part.name; }))
        out.push_back(std::move(part));
  return out;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
