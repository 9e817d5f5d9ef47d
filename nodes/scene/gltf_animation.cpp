#include "scene/gltf_animation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "texgraph/domain/scene_error.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::vector<unsigned char> decode_base64(std::string_view s) {
  std::vector<unsigned char> out;
  out.reserve(s.size() * 3 / 4);
  uint32_t acc = 0;
  int bits = 0;
  bool padded = false;
  for (char ch : s) {
    int v;
    if (ch >= 'A' && ch <= 'Z')
      v = ch - 'A';
    else if (ch >= 'a' && ch <= 'z')
      v = ch - 'a' + 26;
    else if (ch >= '0' && ch <= '9')
      v = ch - '0' + 52;
    else if (ch == '+' || ch == '-')
      v = 62;
    else if (ch == '/' || ch == '_')
      v = 63;
    else if (ch == '=') {
      padded = true;
      continue;
    } else if (ch == ' ' || ch == '\n' || ch == '\r' || ch == '\t')
      continue;
    else
      throw std::runtime_error("invalid base64 character");
    if (padded) throw std::runtime_error("base64 data after padding");
    acc = (acc << 6) | uint32_t(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((acc >> bits) & 0xFF));
    }
  }
  return out;
}

namespace {

// glTF accessor componentType codes (the OpenGL enums glTF 2.0 reuses).
constexpr int kByte = 5120, kUnsignedByte = 5121, kShort = 5122, kUnsignedShort = 5123, kUnsignedInt = 5125,
              kFloat = 5126;

[[noreturn]] void fail(const fs::path& file, const std::string& msg) {
  throw SceneError(SceneInput::Source, file.filename().string() + ": " + msg);
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw SceneError(SceneInput::Source, "cannot read '" + p.string() + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string percent_decode(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out.push_back(char(std::stoi(s.substr(i + 1, 2), nullptr, 16)));
      i += 2;
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

struct Document {
  json gltf;
  std::string glb_bin;  // GLB BIN chunk
  bool is_glb = false;
};

Document parse_container(const fs::path& file) {
  Document d;
  std::string bytes = read_file(file);
  if (bytes.size() >= 12 && std::memcmp(bytes.data(), "glTF", 4) == 0) {
    d.is_glb = true;
    uint32_t version, length;
    std::memcpy(&version, bytes.data() + 4, 4);
    std::memcpy(&length, bytes.data() + 8, 4);
    if (version != 2) fail(file, "GLB version " + std::to_string(version) + " (only 2 is supported)");
    if (length > bytes.size()) fail(file, "GLB file is truncated");
    size_t off = 12;
    bool have_json = false;
    while (off + 8 <= length) {
      uint32_t clen, ctype;
      std::memcpy(&clen, bytes.data() + off, 4);
      std::memcpy(&ctype, bytes.data() + off + 4, 4);
      if (off + 8 + size_t(clen) > length) fail(file, "GLB chunk runs past the end of the file");
      const char* cdata = bytes.data() + off + 8;
      if (ctype == 0x4E4F534Au) {
        d.gltf = json::parse(cdata, cdata + clen, nullptr, false);
        have_json = true;
      } else if (ctype == 0x004E4942u && d.glb_bin.empty()) {
        d.glb_bin.assign(cdata, clen);
      }
      off += 8 + ((size_t(clen) + 3) & ~size_t(3));
    }
    if (!have_json) fail(file, "GLB has no JSON chunk");
  } else {
    d.gltf = json::parse(bytes, nullptr, false);
  }
  if (d.gltf.is_discarded() || !d.gltf.is_object()) fail(file, "not valid glTF JSON");
  return d;
}

class AccessorReader {
 public:
  AccessorReader(const fs::path& file, const Document& doc) : file_(file), doc_(doc) {}

  // All components of accessor `index` as doubles (normalized integers mapped as glTF specifies).
  std::vector<double> read(int index, int& components) {
    const json& accessors = doc_.gltf.value("accessors", json::array());
    if (index < 0 || size_t(index) >= accessors.size())
      fail(file_, "accessor " + std::to_string(index) + " missing");
    const json& a = accessors[size_t(index)];
    components = type_components(a.value("type", std::string()));
    const int ctype = a.value("componentType", 0);
    const bool normalized = a.value("normalized", false);
    const size_t count = a.value("count", size_t(0));
    if (count > (size_t(1) << 31)) fail(file_, "accessor too large");
    std::vector<double> out(count * size_t(components), 0.0);
    if (a.contains("bufferView")) {
      const json& bv = view(a["bufferView"].get<int>());
      const std::string& buf = buffer(bv.value("buffer", 0));
      const size_t csize = component_size(ctype);
      const size_t elem = csize * size_t(components);
      const size_t stride = bv.value("byteStride", size_t(0)) ? bv.value("byteStride", size_t(0)) : elem;
      const size_t base = bv.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0));
      const size_t view_end = bv.value("byteOffset", size_t(0)) + bv.value("byteLength", size_t(0));
      if (count && (base + (count - 1) * stride + elem > view_end || view_end > buf.size()))
        fail(file_, "accessor " + std::to_string(index) + " runs past its buffer view");
      for (size_t i = 0; i < count; ++i)
        for (int c = 0; c < components; ++c)
          out[i * size_t(components) + size_t(c)] =
              decode(buf.data() + base + i * stride + size_t(c) * csize, ctype, normalized);
    }
    if (a.contains("sparse")) apply_sparse(a["sparse"], ctype, normalized, components, out);
    return out;
  }

  // Every buffer view and accessor inside its data, as the glTF 2.0 specification requires (3.6.2.4
  // "Data Alignment", 3.6.2.2 "Accessor Data Types"): Assimp 5.2 trusts these and reads past its buffers
  // when they lie (found by fuzz_scene: a MAT4 accessor one byte past its 128-byte view). Throws naming
  // the offending view or accessor.
  void check_layout() {
    constexpr uint64_t kLimit = uint64_t(1) << 40;  // no real glTF buffer is a terabyte: no overflow below
    auto number = [&](const json& o, const char* key, const std::string& what) -> uint64_t {
      if (!o.contains(key)) return 0;
      const json& v = o[key];
      if (!v.is_number_unsigned() || v.get<uint64_t>() >= kLimit)
        fail(file_, what + ": " + key + " must be a non-negative integer");
      return v.get<uint64_t>();
    };
    const json& views = doc_.gltf.value("bufferViews", json::array());
    for (size_t i = 0; i < views.size(); ++i) {
      const std::string what = "bufferView " + std::to_string(i);
      const json& v = views[i];
      if (!v.is_object()) fail(file_, what + " is not an object");
      const uint64_t b = number(v, "buffer", what), off = number(v, "byteOffset", what),
                     len = number(v, "byteLength", what), stride = number(v, "byteStride", what);
      if (b >= uint64_t(std::numeric_limits<int>::max())) fail(file_, what + ": buffer index out of range");
      const std::string& data = buffer(int(b));
      if (off + len > data.size()) fail(file_, what + " runs past the end of buffer " + std::to_string(b));
      if (v.contains("byteStride") && (stride < 4 || stride > 252 || stride % 4 != 0))
        fail(file_, what + ": byteStride must be a multiple of 4 in [4, 252]");
    }
    const json& accessors = doc_.gltf.value("accessors", json::array());
    for (size_t i = 0; i < accessors.size(); ++i) {
      const std::string what = "accessor " + std::to_string(i);
      const json& a = accessors[i];
      if (!a.is_object()) fail(file_, what + " is not an object");
      const int components = type_components(a.value("type", std::string()));
      if (components == 0) fail(file_, what + ": unknown type");
      const uint64_t csize = component_size(a.value("componentType", 0));
      const uint64_t count = number(a, "count", what), off = number(a, "byteOffset", what);
      if (count > (uint64_t(1) << 31)) fail(file_, what + ": count too large");
      if (a.contains("bufferView")) {
        const uint64_t vi = number(a, "bufferView", what);
        if (vi >= views.size()) fail(file_, what + ": bufferView " + std::to_string(vi) + " missing");
        const json& v = views[vi];
        const uint64_t elem = csize * uint64_t(components);
        const uint64_t stride = v.contains("byteStride") ? number(v, "byteStride", what) : elem;
        const uint64_t view_len = number(v, "byteLength", what), view_off = number(v, "byteOffset", what);
        if (off % csize != 0 || (view_off + off) % csize != 0)
          fail(file_, what + ": byteOffset is not a multiple of its component size");
        if (count > 0 && off + stride * (count - 1) + elem > view_len)
          fail(file_, what + " runs past the end of bufferView " + std::to_string(vi));
      }
      if (a.contains("sparse")) {
        const json& sp = a["sparse"];
        const uint64_t n = number(sp, "count", what + " sparse");
        if (n > count) fail(file_, what + ": more sparse entries than elements");
        for (const char* part : {"indices", "values"}) {
          if (!sp.contains(part) || !sp[part].is_object())
            fail(file_, what + ": sparse " + part + " missing");
          const json& p = sp[part];
          const uint64_t vi = number(p, "bufferView", what + " sparse");
          if (vi >= views.size())
            fail(file_, what + ": sparse bufferView " + std::to_string(vi) + " missing");
          const uint64_t size = std::string(part) == "indices"
                                    ? component_size(p.value("componentType", kUnsignedInt))
                                    : csize * uint64_t(components);
          if (number(p, "byteOffset", what) + n * size > number(views[vi], "byteLength", what))
            fail(file_, what + ": sparse " + part + " run past the end of bufferView " + std::to_string(vi));
        }
      }
    }
  }

 private:
  const fs::path& file_;
  const Document& doc_;
  std::map<int, std::string> buffers_;

  static int type_components(const std::string& t) {
    if (t == "SCALAR") return 1;
    if (t == "VEC2") return 2;
    if (t == "VEC3") return 3;
    if (t == "VEC4") return 4;
    if (t == "MAT4") return 16;
    return 0;
  }
  size_t component_size(int ctype) const {
    switch (ctype) {
      case kByte:
      case kUnsignedByte:
        return 1;
      case kShort:
      case kUnsignedShort:
        return 2;
      case kUnsignedInt:
      case kFloat:
        return 4;
    }
    fail(file_, "unknown accessor componentType " + std::to_string(ctype));
  }
  // A component of type T at p (an accessor's bytes need not be aligned).
  template <class T>
  static T load(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  static double decode(const char* p, int ctype, bool normalized) {
    switch (ctype) {
      case kFloat:
        return load<float>(p);
      case kByte:
        return normalized ? std::max(load<int8_t>(p) / 127.0, -1.0) : load<int8_t>(p);
      case kUnsignedByte:
        return normalized ? load<uint8_t>(p) / 255.0 : load<uint8_t>(p);
      case kShort:
        return normalized ? std::max(load<int16_t>(p) / 32767.0, -1.0) : load<int16_t>(p);
      case kUnsignedShort:
        return normalized ? load<uint16_t>(p) / 65535.0 : load<uint16_t>(p);
      default:
        return load<uint32_t>(p);
    }
  }
  const json& view(int i) {
    // A reference into the document itself (value() would return a temporary copy).
    if (!doc_.gltf.contains("bufferViews") || i < 0 || size_t(i) >= doc_.gltf["bufferViews"].size())
      fail(file_, "bufferView " + std::to_string(i) + " missing");
    return doc_.gltf["bufferViews"][size_t(i)];
  }
  const std::string& buffer(int i) {
    auto it = buffers_.find(i);
    if (it != buffers_.end()) return it->second;
    const json& bufs = doc_.gltf.value("buffers", json::array());
    if (i < 0 || size_t(i) >= bufs.size()) fail(file_, "buffer " + std::to_string(i) + " missing");
    const json& b = bufs[size_t(i)];
    std::string data;
    if (!b.contains("uri")) {
      if (!doc_.is_glb || i != 0) fail(file_, "buffer " + std::to_string(i) + " has no uri");
      data = doc_.glb_bin;
    } else {
      const std::string uri = b["uri"].get<std::string>();
      if (uri.rfind("data:", 0) == 0) {
        const size_t comma = uri.find(',');
        if (comma == std::string::npos || uri.substr(0, comma).find(";base64") == std::string::npos)
          fail(file_, "buffer " + std::to_string(i) + ": unsupported data URI");
        try {
          auto bytes = decode_base64(std::string_view(uri).substr(comma + 1));
          data.assign(bytes.begin(), bytes.end());
        } catch (const std::exception& e) {
          fail(file_, "buffer " + std::to_string(i) + ": " + e.what());
        }
      } else {
        data = read_file(file_.parent_path() / percent_decode(uri));
      }
    }
    if (data.size() < b.value("byteLength", size_t(0)))
      fail(file_, "buffer " + std::to_string(i) + " is truncated");
    return buffers_.emplace(i, std::move(data)).first->second;
  }
  void apply_sparse(const json& s, int ctype, bool normalized, int components, std::vector<double>& out) {
    const size_t n = s.value("count", size_t(0));
    const json& ind = s.at("indices");
    const json& val = s.at("values");
    const json& ibv = view(ind.at("bufferView").get<int>());
    const json& vbv = view(val.at("bufferView").get<int>());
    const std::string& ib = buffer(ibv.value("buffer", 0));
    const std::string& vb = buffer(vbv.value("buffer", 0));
    const int itype = ind.value("componentType", kUnsignedInt);
    const size_t isz = component_size(itype), vsz = component_size(ctype);
    const size_t ioff = ibv.value("byteOffset", size_t(0)) + ind.value("byteOffset", size_t(0));
    const size_t voff = vbv.value("byteOffset", size_t(0)) + val.value("byteOffset", size_t(0));
    if (ioff + n * isz > ib.size() || voff + n * vsz * size_t(components) > vb.size())
      fail(file_, "sparse accessor runs past its buffer");
    for (size_t k = 0; k < n; ++k) {
      const size_t target = size_t(decode(ib.data() + ioff + k * isz, itype, false));
      if ((target + 1) * size_t(components) > out.size()) fail(file_, "sparse index out of range");
      for (int c = 0; c < components; ++c)
        out[target * size_t(components) + size_t(c)] =
            decode(vb.data() + voff + (k * size_t(components) + size_t(c)) * vsz, ctype, normalized);
    }
  }
};

}  // namespace

std::vector<fs::path> gltf_external_files(const fs::path& file) {
  std::vector<fs::path> out;
  Document d;
  try {
    d = parse_container(file);
  } catch (const SceneError&) {
    return out;  // the load itself will report it
  }
  for (const auto& b : d.gltf.value("buffers", json::array()))
    if (b.contains("uri") && b["uri"].is_string()) {
      const std::string uri = b["uri"].get<std::string>();
      if (uri.rfind("data:", 0) != 0) out.push_back(file.parent_path() / percent_decode(uri));
    }
  return out;
}

void check_gltf_layout(const fs::path& file) {
  Document d = parse_container(file);
  try {
    AccessorReader(file, d).check_layout();
  } catch (const json::exception& e) {
    fail(file, std::string("malformed glTF: ") + e.what());
  }
}

GltfDocument read_gltf_document(const fs::path& file) {
  Document d = parse_container(file);
  GltfDocument out;
  try {
    const json& nodes = d.gltf.value("nodes", json::array());
    out.node_names.resize(nodes.size());
    out.node_children.resize(nodes.size());
    out.node_mesh.assign(nodes.size(), -1);
    std::vector<bool> has_parent(nodes.size(), false);
    for (size_t i = 0; i < nodes.size(); ++i) {
      const std::string name = nodes[i].value("name", std::string());
      out.node_names[i] = name.empty() ? "nodes[" + std::to_string(i) + "]" : name;
      if (nodes[i].contains("mesh")) out.node_mesh[i] = nodes[i]["mesh"].get<int>();
      for (const auto& c : nodes[i].value("children", json::array())) {
        const int ci = c.get<int>();
        if (ci < 0 || size_t(ci) >= nodes.size()) fail(file, "node child index out of range");
        out.node_children[i].push_back(ci);
        has_parent[size_t(ci)] = true;
      }
    }
    const json& scenes = d.gltf.value("scenes", json::array());
    const size_t scene_index = d.gltf.value("scene", size_t(0));
    if (scene_index < scenes.size()) {
      for (const auto& r : scenes[scene_index].value("nodes", json::array()))
        out.scene_roots.push_back(r.get<int>());
    } else {
      for (size_t i = 0; i < nodes.size(); ++i)
        if (!has_parent[i]) out.scene_roots.push_back(int(i));
    }
    for (const auto& b : d.gltf.value("buffers", json::array()))
      if (b.contains("uri") && b["uri"].get<std::string>().rfind("data:", 0) != 0)
        out.external_files.push_back(
            (file.parent_path() / percent_decode(b["uri"].get<std::string>())).string());

    const json& materials = d.gltf.value("materials", json::array());
    auto material_name = [&](const json& prim) -> std::string {
      if (!prim.contains("material")) return "";
      const size_t mi = prim["material"].get<size_t>();
      if (mi >= materials.size()) fail(file, "primitive material index out of range");
      const std::string name = materials[mi].value("name", std::string());
      return name.empty() ? "materials[" + std::to_string(mi) + "]" : name;
    };
    const json& meshes = d.gltf.value("meshes", json::array());
    for (size_t mi = 0; mi < meshes.size(); ++mi) {
      const std::string name = meshes[mi].value("name", std::string());
      out.mesh_names.push_back(name.empty() ? "meshes[" + std::to_string(mi) + "]" : name);
      out.primitive_materials.emplace_back();
      for (const auto& prim : meshes[mi].value("primitives", json::array()))
        out.primitive_materials.back().push_back(material_name(prim));
    }

    AccessorReader reader(file, d);
    const json& anims = d.gltf.value("animations", json::array());
    for (size_t ai = 0; ai < anims.size(); ++ai) {
      const json& anim = anims[ai];
      const std::string aname = anim.value("name", "animation " + std::to_string(ai));
      const json& samplers = anim.value("samplers", json::array());
      for (const auto& ch : anim.value("channels", json::array())) {
        const json& target = ch.at("target");
        if (!target.contains("node")) continue;  // no node: extension-defined target, nothing to animate here
        GltfChannel c;
        c.animation = aname;
        c.node = target["node"].get<int>();
        if (c.node < 0 || size_t(c.node) >= nodes.size())
          fail(file, "animation '" + aname + "' targets a missing node");
        const std::string path = target.value("path", std::string());
        if (path == "translation")
          c.path = GltfPath::Translation;
        else if (path == "rotation")
          c.path = GltfPath::Rotation;
        else if (path == "scale")
          c.path = GltfPath::Scale;
        else if (path == "weights")
          c.path = GltfPath::Weights;
        else
          continue;  // "pointer" and other extension paths
        const int si = ch.at("sampler").get<int>();
        if (si < 0 || size_t(si) >= samplers.size()) fail(file, "animation '" + aname + "': sampler missing");
        const json& sampler = samplers[size_t(si)];
        const std::string interp = sampler.value("interpolation", std::string("LINEAR"));
        Track& t = c.track;
        if (interp == "STEP")
          t.interpolation = Interpolation::Step;
        else if (interp == "LINEAR")
          t.interpolation = Interpolation::Linear;
        else if (interp == "CUBICSPLINE")
          t.interpolation = Interpolation::CubicSpline;
        else
          fail(file, "animation '" + aname + "': unknown interpolation '" + interp + "'");
        int in_components = 0, out_components = 0;
        t.times = reader.read(sampler.at("input").get<int>(), in_components);
        t.values = reader.read(sampler.at("output").get<int>(), out_components);
        if (in_components != 1) fail(file, "animation '" + aname + "': sampler input is not SCALAR");
        const size_t keys = t.times.size();
        const size_t per_key = t.elements_per_key();
        if (keys == 0) continue;
        if (c.path == GltfPath::Weights) {
          if (out_components != 1 || t.values.size() % (keys * per_key) != 0)
            fail(file, "animation '" + aname + "': weights output does not fit its keys");
          t.width = uint32_t(t.values.size() / (keys * per_key));
        } else {
          t.width = c.path == GltfPath::Rotation ? 4 : 3;
          if (uint32_t(out_components) != t.width || t.values.size() != keys * per_key * t.width)
            fail(file, "animation '" + aname + "': " + path + " output does not fit its keys");
        }
        out.channels.push_back(std::move(c));
      }
    }
  } catch (const json::exception& e) {
    fail(file, std::string("malformed glTF: ") + e.what());
  }
  return out;
}

std::vector<int> match_gltf_nodes(const GltfDocument& doc, const Scene& scene) {
  // glTF node -> scene node. Assimp mirrors the glTF tree: a single scene root becomes its root
  // node, several roots hang under a synthetic root; children keep their order.
  std::vector<int> map(doc.node_names.size(), -1);
  const auto kids = scene.children();
  std::vector<std::pair<int, int>> stack;  // (gltf, scene)
  if (!scene.nodes.empty()) {
    if (doc.scene_roots.size() == 1) {
      stack.emplace_back(doc.scene_roots[0], 0);
    } else if (kids[0].size() == doc.scene_roots.size()) {
      for (size_t i = 0; i < doc.scene_roots.size(); ++i)
        stack.emplace_back(doc.scene_roots[i], int(kids[0][i]));
    }
  }
  while (!stack.empty()) {
    auto [g, s] = stack.back();
    stack.pop_back();
    if (g < 0 || size_t(g) >= map.size() || map[size_t(g)] >= 0) continue;
    if (scene.nodes[size_t(s)].name != doc.node_names[size_t(g)]) continue;  // tree shapes differ here
    map[size_t(g)] = s;
    const auto& gk = doc.node_children[size_t(g)];
    const auto& sk = kids[size_t(s)];
    if (gk.size() == sk.size())
      for (size_t i = 0; i < gk.size(); ++i) stack.emplace_back(gk[i], int(sk[i]));
  }
  // Anything the walk missed: by name, when the name is unique on both sides.
  std::map<std::string, int> scene_count, doc_count;
  for (const auto& n : scene.nodes) ++scene_count[n.name];
  for (const auto& n : doc.node_names) ++doc_count[n];
  for (size_t g = 0; g < map.size(); ++g)
    if (map[g] < 0 && doc_count[doc.node_names[g]] == 1 && scene_count[doc.node_names[g]] == 1)
      map[g] = scene.find_node(doc.node_names[g]);
  return map;
}

void apply_gltf_animations(const GltfDocument& doc, Scene& scene) {
  const std::vector<int> map = match_gltf_nodes(doc, scene);
  for (auto& n : scene.nodes) n.translation = n.rotation = n.scale = n.weights = Track{};
  double t0 = 0, t1 = 0;
  bool any = false;
  for (const auto& c : doc.channels) {
    if (map[size_t(c.node)] < 0)
      throw SceneError(SceneInput::Source, "glTF node '" + doc.node_names[size_t(c.node)] +
                                               "' (animated by '" + c.animation +
                                               "') has no counterpart among the imported nodes");
    SceneNode& n = scene.nodes[size_t(map[size_t(c.node)])];
    Track* dst = c.path == GltfPath::Translation ? &n.translation
                 : c.path == GltfPath::Rotation  ? &n.rotation
                 : c.path == GltfPath::Scale     ? &n.scale
                                                 : &n.weights;
    if (!dst->empty()) continue;  // an earlier animation already drives it
    *dst = c.track;
    t0 = any ? std::min(t0, c.track.times.front()) : c.track.times.front();
    t1 = any ? std::max(t1, c.track.times.back()) : c.track.times.back();
    any = true;
  }
  scene.time_begin = any ? t0 : 0;
  scene.time_end = any ? t1 : 0;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
