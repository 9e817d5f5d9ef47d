#pragma once
// scene.load's pure function: a source string to a Scene. "builtin:NAME" (see builtin_scene_names()), an OBJ
// sequence pattern ("arm.####.obj"), or a scene file Assimp reads.
#include <memory>
#include <string>
#include <vector>

#include "scene/builtin_pendulum.h"
#include "scene/scene_model.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

struct LoadOptions {
  // Built-in scenes only (ignored for files).
  int subdivisions = 0;
  int frame_count = 256;
  double noise_amplitude_deg = 30.0;
  uint64_t seed = 0;
  // > 0 overrides the frame rate; 0 = the file's (24 if it states none; built-ins 24).
  double fps = 0;
  // A unit name ("mm", "cm", "m", "in", ...) overriding what the file declares; "" = the file's.
  std::string unit;
};

std::shared_ptr<Scene> load_scene(const std::string& source, const LoadOptions& options);

const std::vector<std::string>& builtin_scene_names();

// What a source's content depends on besides the main file (which the framework hashes itself for
// InputPath params): every frame of an OBJ sequence, a .gltf's external buffers. One line per file:
// path, size and modification time. Empty for builtins and self-contained files.
std::string source_fingerprint(const std::string& source);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
