#include "scene/scene_info.h"

#include <algorithm>
#include <limits>
#include <map>
#include <sstream>

#include "scene/animation_eval.h"
#include "scene/part_select.h"
#include "scene/skinning.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace {

struct Box {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
  void add(const glm::dvec3& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
  bool empty() const { return !(lo.x <= hi.x); }
  json to_json(double metres) const {
    if (empty()) return nullptr;
    json j = {{"min", {lo.x, lo.y, lo.z}},
              {"max", {hi.x, hi.y, hi.z}},
              {"size", {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}}};
    if (metres > 0)
      j["size_metres"] = {(hi.x - lo.x) * metres, (hi.y - lo.y) * metres, (hi.z - lo.z) * metres};
    return j;
  }
};

std::string num(double v) {
  std::ostringstream s;
  s.precision(5);
  s << v;
  return s.str();
}

std::string vec(const json& v) {
  return num(v[0].get<double>()) + " x " + num(v[1].get<double>()) + " x " + num(v[2].get<double>());
}

}  // namespace

json scene_info(const Scene& s) {
  json out;
  out["source"] = s.source;
  out["unit"] = s.metres_per_unit > 0 ? json{{"metres_per_unit", s.metres_per_unit}, {"from", s.unit_source}}
                                      : json{{"metres_per_unit", nullptr}, {"from", "not declared"}};
  const auto [f0, f1] = s.frame_range();
  out["animation"] = {{"animated", s.time_end > s.time_begin},
                      {"time_begin", s.time_begin},
                      {"time_end", s.time_end},
                      {"fps", s.fps},
                      {"fps_from_file", s.fps_from_file},
                      {"frames", {f0, f1}}};
  // World boxes at the first frame of the animation.
  PoseRate pose;
  evaluate_pose(s, s.time_begin, s.fps, pose);
  json objects = json::array();
  Box all;
  for (uint32_t n = 0; n < s.nodes.size(); ++n) {
    if (s.nodes[n].meshes.empty()) continue;
    Box box;
    json meshes = json::array();
    for (uint32_t m : s.nodes[n].meshes) {
      const MeshInstance inst(s, n, m);
      std::vector<glm::dvec3> world(inst.vertex_count());
      inst.evaluate(pose, nullptr, 0, world.data(), nullptr);
      for (const auto& p : world) box.add(p), all.add(p);
      const SceneMesh& sm = s.meshes[m];
      json uv = json::array();
      for (size_t k = 0; k < sm.uv_sets.size(); ++k)
        uv.push_back({{"index", k}, {"name", sm.uv_set_names[k]}, {"texture", int(k) == sm.texture_uv_set}});
      meshes.push_back({{"primitive", sm.source_mesh + "/" + std::to_string(sm.primitive)},
                        {"material", sm.material},
                        {"vertices", sm.positions.size()},
                        {"triangles", sm.triangles.size()},
                        {"uv_sets", uv},
                        {"skinned", sm.skinned()},
                        {"morph_targets", sm.morph_deltas.size()}});
    }
    objects.push_back({{"name", s.nodes[n].name},
                       {"animated", transform_animated(s, n)},
                       {"primitives", meshes},
                       {"bounds", box.to_json(s.metres_per_unit)}});
  }
  out["objects"] = objects;
  out["bounds"] = all.to_json(s.metres_per_unit);
  out["meshes"] = mesh_names(s);
  out["materials"] = material_names(s);
  out["primitives"] = primitive_names(s);
  json joints = json::array();
  std::map<int, size_t> dominated;
  for (uint32_t n = 0; n < s.nodes.size(); ++n)
    for (uint32_t m : s.nodes[n].meshes)
      for (int32_t j : dominant_joints(s, m))
        if (j >= 0) ++dominated[j];
  for (const auto& j : joint_names(s))
    joints.push_back({{"name", j}, {"triangles", dominated[s.find_node(j)]}});
  out["joints"] = joints;
  return out;
}

std::string scene_info_text(const json& info) {
  std::ostringstream o;
  o << "scene " << info["source"].get<std::string>() << "\n";
  const json& u = info["unit"];
  o << "  unit: "
    << (u["metres_per_unit"].is_null()
            ? std::string("not declared (give lengths in scene units, or set scene.load's unit)")
            : num(u["metres_per_unit"].get<double>()) + " m per unit (" + u["from"].get<std::string>() + ")")
    << "\n";
  const json& a = info["animation"];
  if (a["animated"].get<bool>())
    o << "  animation: " << num(a["time_begin"].get<double>()) << " s to " << num(a["time_end"].get<double>())
      << " s, frames " << a["frames"][0].get<int64_t>() << ".." << a["frames"][1].get<int64_t>() << " at "
      << num(a["fps"].get<double>()) << " fps"
      << (a["fps_from_file"].get<bool>() ? " (from the file)" : " (assumed: the file states none)") << "\n";
  else
    o << "  animation: none (a still scene)\n";
  if (!info["bounds"].is_null()) {
    o << "  bounds: " << vec(info["bounds"]["size"]) << " scene units";
    if (info["bounds"].contains("size_metres")) o << " = " << vec(info["bounds"]["size_metres"]) << " m";
    o << "\n";
  }
  o << "  objects (select by name):\n";
  for (const auto& obj : info["objects"]) {
    o << "    " << obj["name"].get<std::string>() << (obj["animated"].get<bool>() ? "  [animated]" : "");
    if (!obj["bounds"].is_null()) o << "  size " << vec(obj["bounds"]["size"]);
    o << "\n";
    for (const auto& p : obj["primitives"]) {
      o << "      primitive:" << p["primitive"].get<std::string>() << "  material:"
        << (p["material"].get<std::string>().empty() ? "(none)" : p["material"].get<std::string>()) << "  "
        << p["vertices"] << " vertices, " << p["triangles"] << " triangles";
      if (p["skinned"].get<bool>()) o << ", skinned";
      if (p["morph_targets"].get<size_t>()) o << ", " << p["morph_targets"] << " morph targets";
      o << ", UV sets:";
      if (p["uv_sets"].empty()) o << " none";
      for (const auto& uv : p["uv_sets"])
        o << " " << uv["index"]
          << (uv["name"].get<std::string>().empty() ? "" : " '" + uv["name"].get<std::string>() + "'")
          << (uv["texture"].get<bool>() ? " (texture)" : "");
      o << "\n";
    }
  }
  auto list = [&](const char* title, const json& names) {
    o << "  " << title << ":";
    if (names.empty()) o << " none";
    for (const auto& n : names) o << " " << n.get<std::string>();
    o << "\n";
  };
  list("meshes (mesh:NAME)", info["meshes"]);
  list("materials (material:NAME)", info["materials"]);
  o << "  joints (joint:NAME, triangles skinned mostly to each):";
  if (info["joints"].empty()) o << " none";
  for (const auto& j : info["joints"])
    o << " " << j["name"].get<std::string>() << " (" << j["triangles"] << ")";
  o << "\n";
  return o.str();
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
