#pragma once
// The scene value: what scene.load produces and animation.sample reads. A node hierarchy with rest
// transforms and keyframed channels, and meshes with UV sets, skins, morph targets and (for OBJ
// sequences) per-frame positions. Plain data; evaluation lives in animation_eval.h and skinning.h.
//
// Times are seconds. Frames are numbered as in the source: frame = time * fps.
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "texgraph/domain/scene_error.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

// Frames per second where neither the scene file nor a param says: the film rate most DCC tools default to.
inline constexpr double kDefaultFps = 24.0;

// glTF's three modes. Linear rotation tracks slerp; CubicSpline is glTF's Hermite form.
enum class Interpolation : uint8_t { Step = 0, Linear = 1, CubicSpline = 2 };

// A keyframed channel of `width` numbers per key: 3 for translation/scale, 4 for rotation (x, y, z, w,
// glTF order), K for K morph weights. CubicSpline keys hold three elements each, in glTF order:
// in-tangent, value, out-tangent (tangents in units per second).
struct Track {
  Interpolation interpolation = Interpolation::Linear;
  uint32_t width = 0;
  std::vector<double> times;   // seconds, non-decreasing
  std::vector<double> values;  // times.size() * width * (CubicSpline ? 3 : 1)
  bool empty() const { return times.empty(); }
  size_t elements_per_key() const { return interpolation == Interpolation::CubicSpline ? 3 : 1; }
  // The key's value (not a tangent): width numbers.
  const double* key_value(size_t k) const {
    return values.data() +
           (k * elements_per_key() + (interpolation == Interpolation::CubicSpline ? 1 : 0)) * width;
  }
};

struct SceneNode {
  std::string name;  // as the importer names it ("nodes[3]" for an unnamed glTF node)
  int32_t parent = -1;
  // Local transform in the file. Used as is unless a channel animates the node; an animated node
  // composes T * R * S from its channels and this matrix's decomposition for the others.
  glm::dmat4 rest{1.0};
  glm::dvec3 rest_translation{0.0};
  glm::dquat rest_rotation{1.0, 0.0, 0.0, 0.0};  // glm order: w, x, y, z
  glm::dvec3 rest_scale{1.0};
  Track translation, rotation, scale;  // empty when not animated
  Track weights;                       // morph weights of this node's meshes (width = target count)
  std::vector<uint32_t> meshes;        // indices into Scene::meshes
  bool animated() const { return !translation.empty() || !rotation.empty() || !scale.empty(); }
};

struct BoneRef {
  uint32_t node = 0;       // the joint's node
  glm::dmat4 offset{1.0};  // inverse bind matrix: mesh space to the joint's space in the bind pose
};

struct SceneMesh {
  std::string name;  // as the importer names it (a glTF mesh with several primitives: "name-1", ...)
  // Where it came from in the file, for part selectors: the file's mesh name, which primitive of it
  // (glTF primitive index; FBX/Collada: the material split, in order) and its material's name.
  std::string source_mesh;
  uint32_t primitive = 0;
  std::string material;
  std::vector<glm::vec3> positions;             // mesh space (bind pose for skinned meshes)
  std::vector<glm::vec3> normals;               // per vertex, may be empty
  std::vector<std::vector<glm::vec2>> uv_sets;  // per vertex, V up
  std::vector<std::string> uv_set_names;        // same length as uv_sets ("" when the file has none)
  // The UV set (index into uv_sets) the mesh's material reads its base colour texture through (glTF
  // baseColorTexture.texCoord, FBX/Collada diffuse UV source), or -1 when the material has no texture.
  int texture_uv_set = -1;
  std::vector<glm::uvec3> triangles;
  // Linear blend skinning, compressed rows: vertex v's influences are [influence_offsets[v], [v+1]).
  std::vector<BoneRef> bones;
  std::vector<uint32_t> influence_offsets;  // positions.size() + 1 entries when skinned, else empty
  std::vector<uint32_t> influence_bones;    // index into bones
  std::vector<float> influence_weights;
  // Morph targets as position offsets from `positions`.
  std::vector<std::vector<glm::vec3>> morph_deltas;
  std::vector<std::string> morph_names;
  std::vector<float> morph_default_weights;  // used when the node has no weights track
  // OBJ sequences: positions per sequence frame (Scene::sequence_frames), same size as `positions`.
  std::vector<std::vector<glm::vec3>> sequence_positions;
  // Which source point each vertex came from (OBJ 'v' index) when the reader knows it; vertices
  // split at UV seams share one id. Empty: unknown (vertex sampling then welds by value).
  std::vector<uint32_t> point_ids;

  bool skinned() const { return !bones.empty(); }
  bool has_morphs() const { return !morph_deltas.empty(); }
  bool sequenced() const { return !sequence_positions.empty(); }
};

class Scene final : public Value {
 public:
  std::string source;                       // file path or builtin:NAME (for messages)
  double fps = kDefaultFps;                 // frames per second for frame numbers
  bool fps_from_file = false;               // the file stated its frame rate
  double time_begin = 0.0, time_end = 0.0;  // span of all keys (or of the sequence), seconds
  // Length of one scene unit in metres as the file declares it (glTF: 1; FBX: UnitScaleFactor cm;
  // Collada: <unit meter>, which Assimp applies, so 1), 0 when the file declares none.
  double metres_per_unit = 0.0;
  // The source's own frame range when it states one (the built-ins: 1..frame_count; their keys run a
  // frame further each way so velocities are smooth at the ends). Unset: from the key times.
  int64_t range_first = 0, range_last = -1;
  std::string unit_source;       // how the unit was found, for messages ("glTF: metres", ...)
  std::vector<SceneNode> nodes;  // parents come before their children
  std::vector<SceneMesh> meshes;
  std::vector<double> sequence_frames;  // OBJ sequences: frame number of each stored frame, ascending

  // Index of the node with exactly this name, or -1.
  int find_node(const std::string& name) const;
  // Names of the nodes that carry geometry (the objects animation.sample can pick), in node order.
  std::vector<std::string> object_names() const;
  // Frame numbers the animation covers: the stated range, else [time_begin * fps, time_end * fps]
  // rounded outwards to whole frames; {0, 0} for a still scene.
  std::pair<int64_t, int64_t> frame_range() const;
  // The frame rate the animation's key times sit on (formats that store seconds: glTF, Collada): the
  // first of 24, 30, 25, 60, 50, 48, 120, 100, 15, 12 on whose frames every key lies (within 1e-3
  // frames); 0 when none fits, every one fits (keys on whole seconds) or there are fewer than two
  // distinct key times.
  double key_frame_rate() const;
  std::vector<std::vector<uint32_t>> children() const;  // per node, in node order
  size_t vertex_count() const;

  std::string type_name() const override { return "scene"; }
  size_t byte_size() const override;
  bool serialize(std::ostream& out) const override;
  std::string summary() const override;
  static ValuePtr read(std::istream& in);
};

using ScenePtr = std::shared_ptr<const Scene>;

// Checks every number a transform can be built from (rest matrices, keys) and every vertex, and the
// structural invariants (parents first, indices in range). Throws SceneError(Source, ...) naming the
// offending node or mesh.
void validate_scene(const Scene& scene);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
