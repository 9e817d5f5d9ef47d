#pragma once
// Scenes supplied by a host application (a DCC such as Blender) instead of read from a file: the host
// evaluates its own animation (modifiers, rigs, constraints, simulations) frame by frame and hands over
// the resulting meshes as arrays. A graph reads one with scene.load's source "host:NAME".
//
// Each object is a triangle mesh whose corners index points; points move per frame (world space,
// like an OBJ sequence), while corners carry the UV sets, so a UV seam does not split a point.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <string>
#include <vector>

#include "scene/scene_model.h"
#include "texgraph/hash.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

struct HostObject {
  std::string name;
  // frames x points positions in world space, or a single frame for an object that does not move.
  std::vector<std::vector<glm::vec3>> positions;
  std::vector<uint32_t> corner_points;          // per corner: its point (empty: corner i is point i)
  std::vector<glm::uvec3> triangles;            // corner indices
  std::vector<std::vector<glm::vec2>> uv_sets;  // per corner, V up
  std::vector<std::string> uv_set_names;
  int texture_uv_set = -1;         // the UV set the material's base colour uses (-1: none)
  std::vector<glm::vec3> normals;  // per corner (frame 0), may be empty: computed from triangles
};

// Builds and validates a Scene: one node per object (identity transform), per-frame positions as a
// sequence over `frames` (frame numbers, ascending), time = frame / fps. Objects whose positions are
// the same in every frame are stored once. Throws SceneError(Source, ...) naming the object for
// inconsistent arrays (counts, indices out of range, non-finite numbers).
// Exported (TEXGRAPH_API) for the Python module's texgraph.Scene; not installed: no ABI promise.
TEXGRAPH_API std::shared_ptr<Scene> build_host_scene(const std::string& name, double fps,
                                                     const std::vector<double>& frames,
                                                     std::vector<HostObject> objects);

// The registry scene.load reads "host:NAME" from. Registering a name again replaces its scene; an
// evaluation already running keeps the scene it started with. Thread-safe.
TEXGRAPH_API void register_host_scene(const std::string& name, std::shared_ptr<const Scene> scene);
TEXGRAPH_API bool unregister_host_scene(const std::string& name);
TEXGRAPH_API std::vector<std::string> host_scene_names();

struct HostScene {
  std::shared_ptr<const Scene> scene;
  Hash128 content;  // of everything the scene holds: the cache key of scene.load follows it
};
// The registered scene for "host:NAME"; throws SceneError(Source, ...) when none is registered.
HostScene find_host_scene(const std::string& source);
// The content hash's hex, or a marker that none is registered (then compute reports the error).
std::string host_scene_fingerprint(const std::string& source);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
