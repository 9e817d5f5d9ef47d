#include "scene/scene_load.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "scene/assimp_import.h"
#include "scene/builtin_robot.h"
#include "scene/gltf_animation.h"
#include "scene/obj_sequence.h"
#include "texgraph/builtin_source.h"
#include "texgraph/domain/length_units.h"
#include "texgraph/domain/scene_error.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace fs = std::filesystem;

const std::vector<std::string>& builtin_scene_names() {
  static const std::vector<std::string> names = {"pendulum", "robot"};
  return names;
}

namespace {
std::shared_ptr<Scene> load_without_unit(const std::string& source, const LoadOptions& o);
}

std::shared_ptr<Scene> load_scene(const std::string& source, const LoadOptions& o) {
  double metres = 0;
  if (!o.unit.empty() && !((metres = unit_in_metres(o.unit)) > 0))
    throw SceneError(SceneInput::Unit, "unknown unit '" + o.unit +
                                           "' (units: um, mm, cm, dm, m, km, in, ft; \"\" = the file's)");
  auto scene = load_without_unit(source, o);
  if (metres > 0) {
    scene->metres_per_unit = metres;
    scene->unit_source = "set: " + o.unit;
  }
  return scene;
}

namespace {

// The options a built-in takes (PendulumParams, RobotParams: the same fields).
template <class Params>
Params builtin_params(const LoadOptions& o) {
  Params p;
  p.subdivisions = o.subdivisions;
  p.frame_count = o.frame_count;
  p.noise_amplitude_deg = o.noise_amplitude_deg;
  p.seed = o.seed;
  p.fps = o.fps > 0 ? o.fps : kDefaultFps;
  return p;
}

std::shared_ptr<Scene> load_without_unit(const std::string& source, const LoadOptions& o) {
  if (source.empty()) throw SceneError(SceneInput::Source, "no scene given");
  if (!(o.fps >= 0) || !std::isfinite(o.fps))
    throw SceneError(SceneInput::Fps, "must be >= 0 (0 = the file's frame rate)");
  if (is_builtin(source)) {
    const std::string name(builtin_name(source));
    if (name == "pendulum") return make_pendulum_scene(builtin_params<PendulumParams>(o));
    if (name == "robot") return make_robot_scene(builtin_params<RobotParams>(o));
    std::string list;
    for (const auto& n : builtin_scene_names())
      list += (list.empty() ? "" : ", ") + (std::string(kBuiltinPrefix) + n);
    throw SceneError(SceneInput::Source, "unknown built-in scene '" + source + "' (available: " + list + ")");
  }
  ImportOptions io;
  io.fps = o.fps;
  if (is_sequence_pattern(source)) {
    const std::string ext = fs::path(source).extension().string();
    if (ext != ".obj" && ext != ".OBJ")
      throw SceneError(SceneInput::Source,
                       "sequence patterns are supported for .obj files only, not '" + ext + "'");
    return import_obj_sequence(source, io);
  }
  return import_scene_file(source, io);
}

}  // namespace

namespace {
void fingerprint_line(std::string& out, const fs::path& p) {
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  const auto mtime = fs::last_write_time(p, ec);
  out +=
      p.string() + "\t" + std::to_string(ec ? 0 : size) + "\t" +
      std::to_string(
          ec ? 0 : std::chrono::duration_cast<std::chrono::nanoseconds>(mtime.time_since_epoch()).count()) +
      "\n";
}
}  // namespace

std::string source_fingerprint(const std::string& source) {
  std::string out;
  if (is_builtin(source)) return out;
  try {
    if (is_sequence_pattern(source)) {
      for (const auto& f : find_sequence_files(source)) fingerprint_line(out, f.path);
      return out;
    }
    std::string ext = fs::path(source).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".gltf")
      for (const auto& f : gltf_external_files(source)) fingerprint_line(out, f);
  } catch (const SceneError&) {
    // A missing sequence is reported by compute(); the key then just has no extra material.
  }
  return out;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
