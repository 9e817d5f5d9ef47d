#pragma once
// OBJ sequences: one .obj per frame ("arm.####.obj" -> arm.0001.obj, arm.0002.obj, ...), the usual
// way baked deformation (cloth, simulations, deformers) leaves a DCC. Every frame must have the same
// objects and faces; only positions change.
//
// Read with our own OBJ parser, not Assimp: Assimp's OBJ importer emits one vertex per face corner
// and drops the file's 'v' indices, and frame-to-frame correspondence and vertex welding need them.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "scene/assimp_import.h"
#include "scene/scene_model.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

// The file name contains a run of '#' standing for the frame number's digits.
bool is_sequence_pattern(const std::string& source);

struct SequenceFile {
  int64_t frame = 0;
  std::filesystem::path path;
};

// The files matching a pattern, by ascending frame number: the '#' run matches exactly that many
// digits (zero-padded), or more when the number needs them. Throws SceneError(Source) when none.
std::vector<SequenceFile> find_sequence_files(const std::filesystem::path& pattern);

std::shared_ptr<Scene> import_obj_sequence(const std::filesystem::path& pattern,
                                           const ImportOptions& options);

// One OBJ file parsed into objects (by 'o', else 'g' names, else `default_name`).
struct ObjObject {
  std::string name;
  std::vector<glm::uvec3> corners;  // per face corner: (v, vt, vn) 0-based, ~0u if absent
  std::vector<uint32_t> triangles;  // 3 corner indices per triangle (polygons fan-triangulated)
};
struct ObjFile {
  std::vector<glm::vec3> v, vn;
  std::vector<glm::vec2> vt;
  std::vector<ObjObject> objects;
};
ObjFile parse_obj(const std::filesystem::path& file, const std::string& default_name);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
