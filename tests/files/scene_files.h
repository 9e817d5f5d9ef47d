#pragma once
// Writes the small scene files the tests feed to scene.load: glTF 2.0 as JSON text with an embedded
// base64 buffer, binary glTF (.glb: a JSON chunk and a BIN chunk), and OBJ frames. Written from the glTF 2.0
// and Wavefront OBJ specifications, not with any texgraph code, so the importer is checked against
// files built the way an exporter builds them.
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace files {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Vec3 = std::array<float, 3>;
using Vec2 = std::array<float, 2>;

// A fresh folder under the system temp folder, removed with everything in it at scope end.
class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(fs::temp_directory_path() / ("texgraph-files-" + tag + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline void write_file(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

// RFC 4648 base64 with padding.
inline std::string base64(const std::string& bytes) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const uint32_t n =
        uint32_t(uint8_t(bytes[i])) << 16 | uint32_t(uint8_t(bytes[i + 1])) << 8 | uint8_t(bytes[i + 2]);
    for (int k = 3; k >= 0; --k) out.push_back(abc[(n >> (6 * k)) & 63]);
  }
  if (i + 1 == bytes.size()) {
    const uint32_t n = uint32_t(uint8_t(bytes[i])) << 16;
    out += {abc[n >> 18], abc[(n >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const uint32_t n = uint32_t(uint8_t(bytes[i])) << 16 | uint32_t(uint8_t(bytes[i + 1])) << 8;
    out += {abc[n >> 18], abc[(n >> 12) & 63], abc[(n >> 6) & 63], '='};
  }
  return out;
}

// A glTF document under construction: one buffer, one buffer view per accessor, float and uint16 data.
// glTF's numeric codes (accessor component types, buffer view targets), spelled out here so the test
// files do not depend on the writer's own table.
constexpr int kGltfUnsignedShort = 5123, kGltfFloat = 5126;
constexpr int kGltfArrayBuffer = 34962, kGltfElementArrayBuffer = 34963;

class GltfBuilder {
 public:
  json doc = {{"asset", {{"version", "2.0"}, {"generator", "texgraph tests/files"}}},
              {"scene", 0},
              {"scenes", json::array({json::object({{"nodes", json::array()}})})},
              {"nodes", json::array()},
              {"meshes", json::array()},
              {"accessors", json::array()},
              {"bufferViews", json::array()}};

  // Float accessor of `comps` components per element ("SCALAR", "VEC2", "VEC3"), with min/max (the
  // specification requires them for POSITION and animation inputs).
  int add_floats(const std::vector<float>& v, int comps) {
    static const char* types[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4", "", "", "",    "",
                                  "", "",       "",     "",     "",     "", "", "MAT4"};
    const size_t count = v.size() / size_t(comps);
    json mn = json::array(), mx = json::array();
    for (int c = 0; c < comps; ++c) {
      float lo = v[size_t(c)], hi = v[size_t(c)];
      for (size_t e = 0; e < count; ++e)
        lo = std::min(lo, v[e * size_t(comps) + size_t(c)]),
        hi = std::max(hi, v[e * size_t(comps) + size_t(c)]);
      mn.push_back(lo);
      mx.push_back(hi);
    }
    const int view = add_view(v.data(), v.size() * 4, 0);
    doc["accessors"].push_back({{"bufferView", view},
                                {"componentType", kGltfFloat},
                                {"count", count},
                                {"type", types[comps]},
                                {"min", mn},
                                {"max", mx}});
    return int(doc["accessors"].size()) - 1;
  }
  int add_indices(const std::vector<uint16_t>& idx) {
    const int view = add_view(idx.data(), idx.size() * 2, kGltfElementArrayBuffer);
    doc["accessors"].push_back({{"bufferView", view},
                                {"componentType", kGltfUnsignedShort},
                                {"count", idx.size()},
                                {"type", "SCALAR"}});
    return int(doc["accessors"].size()) - 1;
  }

  // Unsigned-short vertex attribute (JOINTS_0), `comps` per element.
  int add_u16_attribute(const std::vector<uint16_t>& v, int comps) {
    static const char* types[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    const int view = add_view(v.data(), v.size() * 2, kGltfArrayBuffer);
    doc["accessors"].push_back({{"bufferView", view},
                                {"componentType", kGltfUnsignedShort},
                                {"count", v.size() / size_t(comps)},
                                {"type", types[comps]}});
    return int(doc["accessors"].size()) - 1;
  }
  // MAT4 float accessor (inverse bind matrices), 16 column-major floats per element.
  int add_mat4s(const std::vector<float>& v) {
    const int view = add_view(v.data(), v.size() * 4, 0);
    doc["accessors"].push_back(
        {{"bufferView", view}, {"componentType", kGltfFloat}, {"count", v.size() / 16}, {"type", "MAT4"}});
    return int(doc["accessors"].size()) - 1;
  }
  // Unsigned short vertex attribute data (JOINTS_0: "VEC4").
  int add_u16(const std::vector<uint16_t>& v, const char* type) {
    const int view = add_view(v.data(), v.size() * 2, 0);
    const size_t comps = std::string(type) == "VEC4" ? 4 : 1;
    doc["accessors"].push_back({{"bufferView", view},
                                {"componentType", kGltfUnsignedShort},
                                {"count", v.size() / comps},
                                {"type", type}});
    return int(doc["accessors"].size()) - 1;
  }

  // One primitive of a skinned test mesh; every vertex is bound, with weight 1, to one joint.
  struct SkinnedPrimitive {
    std::vector<Vec3> pos;
    std::vector<Vec2> uv;  // glTF's convention (V runs down the image)
    std::vector<uint16_t> tris;
    std::vector<uint16_t> joints;  // per vertex, or one for every vertex
  };
  // Mesh `name` of these primitives, primitive k with material k, skinned through JOINTS_0/WEIGHTS_0 (the
  // skin itself and its joint nodes are the caller's). Returns the mesh's index.
  int add_skinned_mesh(const std::string& name, const std::vector<SkinnedPrimitive>& prims) {
    json list = json::array();
    for (size_t k = 0; k < prims.size(); ++k) {
      const SkinnedPrimitive& p = prims[k];
      std::vector<float> pos, uv, w;
      std::vector<uint16_t> j;
      for (auto& q : p.pos) pos.insert(pos.end(), q.begin(), q.end());
      for (auto& q : p.uv) uv.insert(uv.end(), q.begin(), q.end());
      for (size_t v = 0; v < p.pos.size(); ++v) {
        j.insert(j.end(), {p.joints[p.joints.size() == 1 ? 0 : v], 0, 0, 0});
        w.insert(w.end(), {1.f, 0.f, 0.f, 0.f});
      }
      list.push_back({{"attributes",
                       {{"POSITION", add_floats(pos, 3)},
                        {"TEXCOORD_0", add_floats(uv, 2)},
                        {"JOINTS_0", add_u16(j, "VEC4")},
                        {"WEIGHTS_0", add_floats(w, 4)}}},
                      {"indices", add_indices(p.tris)},
                      {"material", int(k)},
                      {"mode", 4}});
    }
    doc["meshes"].push_back({{"name", name}, {"primitives", list}});
    return int(doc["meshes"].size()) - 1;
  }

  // A triangle mesh; `uv` in glTF's convention (V runs down the image), empty for none.
  int add_mesh(const std::string& name, const std::vector<Vec3>& pos, const std::vector<Vec2>& uv,
               const std::vector<uint16_t>& tris) {
    return add_mesh(name, pos,
                    uv.empty() ? std::vector<std::vector<Vec2>>{} : std::vector<std::vector<Vec2>>{uv}, tris,
                    -1);
  }
  // Several UV sets (TEXCOORD_0, TEXCOORD_1, ...) and a material (-1: none).
  int add_mesh(const std::string& name, const std::vector<Vec3>& pos,
               const std::vector<std::vector<Vec2>>& uv_sets, const std::vector<uint16_t>& tris,
               int material) {
    std::vector<float> p;
    for (auto& q : pos) p.insert(p.end(), q.begin(), q.end());
    json attrs = {{"POSITION", add_floats(p, 3)}};
    for (size_t k = 0; k < uv_sets.size(); ++k) {
      std::vector<float> t;
      for (auto& q : uv_sets[k]) t.insert(t.end(), q.begin(), q.end());
      attrs["TEXCOORD_" + std::to_string(k)] = add_floats(t, 2);
    }
    json prim = {{"attributes", attrs}, {"indices", add_indices(tris)}, {"mode", 4}};
    if (material >= 0) prim["material"] = material;
    doc["meshes"].push_back({{"name", name}, {"primitives", json::array({prim})}});
    return int(doc["meshes"].size()) - 1;
  }

  // A material whose base colour is the image file `uri`, read through TEXCOORD_`tex_coord`.
  int add_textured_material(const std::string& name, const std::string& uri, int tex_coord) {
    if (!doc.contains("images")) doc["images"] = doc["textures"] = doc["materials"] = json::array();
    doc["images"].push_back({{"uri", uri}});
    doc["textures"].push_back({{"source", int(doc["images"].size()) - 1}});
    doc["materials"].push_back(
        {{"name", name},
         {"pbrMetallicRoughness",
          {{"baseColorTexture", {{"index", int(doc["textures"].size()) - 1}, {"texCoord", tex_coord}}}}}});
    return int(doc["materials"].size()) - 1;
  }

  // A node; `root` puts it in the default scene.
  int add_node(json node, bool root) {
    doc["nodes"].push_back(std::move(node));
    const int i = int(doc["nodes"].size()) - 1;
    if (root) doc["scenes"][0]["nodes"].push_back(i);
    return i;
  }

  // One LINEAR translation channel on `node`: keys (seconds) and values.
  void animate_translation(int node, const std::vector<float>& times, const std::vector<Vec3>& values) {
    std::vector<float> v;
    for (auto& q : values) v.insert(v.end(), q.begin(), q.end());
    const int in = add_floats(times, 1), out = add_floats(v, 3);
    if (!doc.contains("animations"))
      doc["animations"] =
          json::array({{{"name", "take"}, {"samplers", json::array()}, {"channels", json::array()}}});
    json& a = doc["animations"][0];
    a["samplers"].push_back({{"input", in}, {"output", out}, {"interpolation", "LINEAR"}});
    a["channels"].push_back(
        {{"sampler", int(a["samplers"].size()) - 1}, {"target", {{"node", node}, {"path", "translation"}}}});
  }

  // .gltf text with the buffer embedded as a data: URI.
  std::string gltf_text() const {
    json d = doc;
    d["buffers"] = json::array(
        {{{"byteLength", bin_.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin_)}}});
    return d.dump(1);
  }

  // .glb bytes: 12-byte header, JSON chunk (padded with spaces), BIN chunk (padded with zeros), all
  // little-endian (glTF 2.0 section 4.4).
  std::string glb_bytes() const {
    json d = doc;
    d["buffers"] = json::array({{{"byteLength", bin_.size()}}});
    std::string js = d.dump();
    while (js.size() % 4) js.push_back(' ');
    std::string bin = bin_;
    while (bin.size() % 4) bin.push_back('\0');
    std::string out;
    auto u32 = [&](uint32_t x) {
      for (int k = 0; k < 4; ++k) out.push_back(char((x >> (8 * k)) & 0xFF));
    };
    u32(0x46546C67);  // "glTF"
    u32(2);
    u32(uint32_t(12 + 8 + js.size() + 8 + bin.size()));
    u32(uint32_t(js.size()));
    u32(0x4E4F534A);  // "JSON"
    out += js;
    u32(uint32_t(bin.size()));
    u32(0x004E4942);  // "BIN\0"
    out += bin;
    return out;
  }

 private:
  std::string bin_;

  int add_view(const void* data, size_t bytes, int target) {
    while (bin_.size() % 4) bin_.push_back('\0');
    json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
    if (target) view["target"] = target;
    bin_.append(static_cast<const char*>(data), bytes);
    doc["bufferViews"].push_back(view);
    return int(doc["bufferViews"].size()) - 1;
  }
};

// OBJ text: "v" lines with enough digits that floats survive the round trip.
inline std::string obj_v(const Vec3& p) {
  char b[128];
  std::snprintf(b, sizeof b, "v %.9g %.9g %.9g\n", double(p[0]), double(p[1]), double(p[2]));
  return b;
}
inline std::string obj_vt(const Vec2& t) {
  char b[96];
  std::snprintf(b, sizeof b, "vt %.9g %.9g\n", double(t[0]), double(t[1]));
  return b;
}

}  // namespace files
TEXGRAPH_END_NAMESPACE  // namespace texgraph
