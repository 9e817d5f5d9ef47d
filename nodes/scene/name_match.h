#pragma once
// Picking objects by name: globs ("arm*", "?late", "wheel[12]") matched against the importer's node
// names with Maya-style namespaces ignored ("rig:arm", "a:b:arm" both answer to "arm").
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene_model.h"
#include "texgraph/domain/scene_error.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

// "a:b:name" -> "name".
std::string_view strip_namespace(std::string_view name);

// Shell-style glob: * any run, ? any one character, [abc] / [a-z] / [!a] a class. Case-sensitive.
bool glob_match(std::string_view pattern, std::string_view text);

// True if `pattern` picks the node called `name`: as written, or with namespaces stripped from both.
bool name_matches(std::string_view pattern, std::string_view name);

// Nodes with geometry that any of the patterns picks, in scene order, each once. Throws
// SceneError(input, ...) listing the scene's object names if a pattern picks nothing.
std::vector<uint32_t> match_objects(const Scene& scene, const std::vector<std::string>& patterns,
                                    SceneInput input);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
