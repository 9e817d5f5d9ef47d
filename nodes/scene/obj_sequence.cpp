#include "scene/obj_sequence.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "scene/primitives.h"
#include "texgraph/domain/scene_error.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace fs = std::filesystem;

bool is_sequence_pattern(const std::string& source) {
  return fs::path(source).filename().string().find('#') != std::string::npos;
}

std::vector<SequenceFile> find_sequence_files(const fs::path& pattern) {
  const std::string name = pattern.filename().string();
  const size_t first = name.find('#');
  size_t run_end = name.find_first_not_of('#', first);
  if (run_end == std::string::npos) run_end = name.size();
  if (name.find('#', run_end) != std::string::npos)
    throw SceneError(SceneInput::Source, "sequence pattern '" + name + "' has more than one run of '#'");
  const std::string prefix = name.substr(0, first), suffix = name.substr(run_end);
  const size_t digits = run_end - first;
  fs::path dir = pattern.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw SceneError(SceneInput::Source, "folder not found: '" + dir.string() + "'");
  std::vector<SequenceFile> out;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string f = entry.path().filename().string();
    if (f.size() < prefix.size() + suffix.size() + digits || f.compare(0, prefix.size(), prefix) != 0 ||
        f.compare(f.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string num = f.substr(prefix.size(), f.size() - prefix.size() - suffix.size());
    if (num.size() < digits ||
        !std::all_of(num.begin(), num.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    if (num.size() > digits && num[0] == '0') continue;  // longer than the run only when it must be
    if (num.size() > 15) continue;
    out.push_back({std::stoll(num), entry.path()});
  }
  std::sort(out.begin(), out.end(),
            [](const SequenceFile& a, const SequenceFile& b) { return a.frame < b.frame; });
  for (size_t i = 1; i < out.size(); ++i)
    if (out[i].frame == out[i - 1].frame)
      throw SceneError(SceneInput::Source, "two files for frame " + std::to_string(out[i].frame) + ": '" +
                                               out[i - 1].path.filename().string() + "' and '" +
                                               out[i].path.filename().string() + "'");
  if (out.empty())
    throw SceneError(SceneInput::Source,
                     "no files match the sequence pattern '" + pattern.string() + "' ('#' = one digit)");
  return out;
}

namespace {

[[noreturn]] void fail(const fs::path& file, size_t line, const std::string& msg) {
  throw SceneError(SceneInput::Source, file.filename().string() + ":" + std::to_string(line) + ": " + msg);
}

const char* skip_ws(const char* p, const char* e) {
  while (p < e && (*p == ' ' || *p == '\t')) ++p;
  return p;
}

bool read_double(const char*& p, const char* e, double& out) {
  p = skip_ws(p, e);
  auto r = std::from_chars(p, e, out);
  if (r.ec != std::errc()) return false;
  p = r.ptr;
  return true;
}

// OBJ indices are 1-based; negative ones count back from the end of the list so far.
bool resolve(long long idx, size_t count, uint32_t& out) {
  if (idx > 0 && size_t(idx) <= count)
    out = uint32_t(idx - 1);
  else if (idx < 0 && size_t(-idx) <= count)
    out = uint32_t(static_cast<long long>(count) + idx);
  else
    return false;
  return true;
}

}  // namespace

ObjFile parse_obj(const fs::path& file, const std::string& default_name) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SceneError(SceneInput::Source, "cannot read '" + file.string() + "'");
  ObjFile obj;
  struct Face {
    std::string o, g;
    std::vector<glm::uvec3> corners;
  };
  std::vector<Face> faces;
  std::string cur_o, cur_g;
  bool any_o = false;
  std::string line;
  size_t lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const char* p = skip_ws(line.data(), line.data() + line.size());
    const char* e = line.data() + line.size();
    if (p == e || *p == '#') continue;
    const char* kw_end = p;
    while (kw_end < e && *kw_end != ' ' && *kw_end != '\t') ++kw_end;
    const std::string_view kw(p, size_t(kw_end - p));
    p = kw_end;
    if (kw == "v" || kw == "vn") {
      double x, y, z;
      if (!read_double(p, e, x) || !read_double(p, e, y) || !read_double(p, e, z))
        fail(file, lineno, "expected three numbers");
      (kw == "v" ? obj.v : obj.vn).emplace_back(float(x), float(y), float(z));
    } else if (kw == "vt") {
      double u, v = 0;
      if (!read_double(p, e, u)) fail(file, lineno, "expected a texture coordinate");
      read_double(p, e, v);
      obj.vt.emplace_back(float(u), float(v));
    } else if (kw == "f") {
      Face f{cur_o, cur_g, {}};
      while (true) {
        p = skip_ws(p, e);
        if (p >= e) break;
        long long idx[3] = {0, 0, 0};
        for (int k = 0; k < 3; ++k) {
          if (k > 0) {
            if (p < e && *p == '/')
              ++p;
            else
              break;
          }
          if (p < e && *p == '/') continue;  // v//vn
          auto r = std::from_chars(p, e, idx[k]);
          if (r.ec != std::errc()) fail(file, lineno, "bad face index");
          p = r.ptr;
        }
        glm::uvec3 c(~0u);
        if (!resolve(idx[0], obj.v.size(), c.x)) fail(file, lineno, "face refers to a missing vertex");
        if (idx[1] && !resolve(idx[1], obj.vt.size(), c.y)) fail(file, lineno, "face refers to a missing vt");
        if (idx[2] && !resolve(idx[2], obj.vn.size(), c.z)) fail(file, lineno, "face refers to a missing vn");
        f.corners.push_back(c);
        while (p < e && *p != ' ' && *p != '\t') ++p;
      }
      if (f.corners.size() < 3) fail(file, lineno, "face with fewer than three corners");
      faces.push_back(std::move(f));
    } else if (kw == "o") {
      cur_o = std::string(skip_ws(p, e), e);
      any_o = true;
    } else if (kw == "g") {
      cur_g = std::string(skip_ws(p, e), e);
    }
    // mtllib, usemtl, s, l, p and the rest do not affect positions or UVs.
  }
  std::map<std::string, size_t> by_name;
  struct CornerHash {
    size_t operator()(const glm::uvec3& c) const {
      return size_t(mix(uint64_t(c.x) * 0x9E3779B97F4A7C15ull ^ (uint64_t(c.y) << 32 | c.z)));
    }
    static uint64_t mix(uint64_t x) { return (x ^ (x >> 31)) * 0xBF58476D1CE4E5B9ull; }
  };
  std::vector<std::unordered_map<glm::uvec3, uint32_t, CornerHash>> corner_maps;
  for (const Face& f : faces) {
    std::string name = any_o ? f.o : f.g;
    if (name.empty()) name = default_name;
    auto [it, fresh] = by_name.emplace(name, obj.objects.size());
    if (fresh) {
      obj.objects.push_back({name, {}, {}});
      corner_maps.emplace_back();
    }
    ObjObject& o = obj.objects[it->second];
    auto& cmap = corner_maps[it->second];
    std::vector<uint32_t> ids;
    for (const auto& c : f.corners) {
      // One vertex per distinct (v, vt, vn): vertices split only where UVs or normals do.
      auto [ci, inserted] = cmap.emplace(c, uint32_t(o.corners.size()));
      if (inserted) o.corners.push_back(c);
      ids.push_back(ci->second);
    }
    for (size_t k = 1; k + 1 < ids.size(); ++k)
      o.triangles.insert(o.triangles.end(), {ids[0], ids[k], ids[k + 1]});
  }
  return obj;
}

std::shared_ptr<Scene> import_obj_sequence(const fs::path& pattern, const ImportOptions& options) {
  if (!(options.fps >= 0) || !std::isfinite(options.fps)) throw SceneError(SceneInput::Fps, "must be >= 0");
  const auto files = find_sequence_files(pattern);
  // Default object name: the pattern's stem before the '#' run ("arm.####.obj" -> "arm").
  std::string stem = pattern.filename().string().substr(0, pattern.filename().string().find('#'));
  while (!stem.empty() && (stem.back() == '.' || stem.back() == '_' || stem.back() == '-')) stem.pop_back();
  if (stem.empty()) stem = "object";

  auto scene = std::make_shared<Scene>();
  scene->source = pattern.string();
  scene->fps = options.fps > 0 ? options.fps : kDefaultFps;
  const ObjFile first = parse_obj(files[0].path, stem);
  if (first.objects.empty())
    throw SceneError(SceneInput::Source, files[0].path.filename().string() + " has no faces");
  for (const ObjObject& o : first.objects) {
    SceneMesh m;
    m.name = o.name;
    const bool has_uv = std::all_of(o.corners.begin(), o.corners.end(), [](auto c) { return c.y != ~0u; });
    const bool has_n = std::all_of(o.corners.begin(), o.corners.end(), [](auto c) { return c.z != ~0u; });
    if (has_uv) {
      m.uv_sets.emplace_back();
      m.uv_set_names.push_back("");
    }
    for (const auto& c : o.corners) {
      m.positions.push_back(first.v[c.x]);
      m.point_ids.push_back(c.x);
      if (has_uv) m.uv_sets[0].push_back(first.vt[c.y]);
      if (has_n) m.normals.push_back(first.vn[c.z]);
    }
    for (size_t t = 0; t + 2 < o.triangles.size(); t += 3)
      m.triangles.emplace_back(o.triangles[t], o.triangles[t + 1], o.triangles[t + 2]);
    if (!has_n) compute_normals(m);
    SceneNode node;
    node.name = o.name;
    node.meshes = {uint32_t(scene->meshes.size())};
    scene->nodes.push_back(std::move(node));
    scene->meshes.push_back(std::move(m));
  }
  for (size_t fi = 0; fi < files.size(); ++fi) {
    const ObjFile frame = fi == 0 ? ObjFile{} : parse_obj(files[fi].path, stem);
    const ObjFile& f = fi == 0 ? first : frame;
    if (fi > 0) {
      bool same = f.objects.size() == first.objects.size();
      for (size_t k = 0; same && k < f.objects.size(); ++k)
        same = f.objects[k].name == first.objects[k].name &&
               f.objects[k].triangles == first.objects[k].triangles &&
               f.objects[k].corners.size() == first.objects[k].corners.size() &&
               std::equal(f.objects[k].corners.begin(), f.objects[k].corners.end(),
                          first.objects[k].corners.begin(), [](auto a, auto b) { return a.x == b.x; });
      if (!same)
        throw SceneError(SceneInput::Source, "'" + files[fi].path.filename().string() +
                                                 "' does not have the same objects and faces as '" +
                                                 files[0].path.filename().string() +
                                                 "' (a sequence may only move vertices)");
    }
    for (size_t k = 0; k < f.objects.size(); ++k) {
      std::vector<glm::vec3> pos;
      pos.reserve(f.objects[k].corners.size());
      for (const auto& c : f.objects[k].corners) pos.push_back(f.v[c.x]);
      scene->meshes[k].sequence_positions.push_back(std::move(pos));
    }
    scene->sequence_frames.push_back(double(files[fi].frame));
  }
  // Objects that never move in the sequence (a static ground, a prop) are stored once and rigid.
  for (auto& m : scene->meshes) {
    bool still = true;
    for (size_t f = 1; still && f < m.sequence_positions.size(); ++f)
      still = m.sequence_positions[f] == m.sequence_positions[0];
    if (still) m.sequence_positions.clear();
  }
  scene->time_begin = scene->sequence_frames.front() / scene->fps;
  scene->time_end = scene->sequence_frames.back() / scene->fps;
  validate_scene(*scene);
  return scene;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
