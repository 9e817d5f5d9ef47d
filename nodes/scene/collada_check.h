#pragma once
// Checks a Collada file's arrays and index lists before Assimp reads them. Debian's Assimp 5.2 Collada
// importer trusts them: a non-numeric token inside <p> became a huge allocation (fuzz_scene: a 1 KB file
// made graphrun take 12 GB and 140 s before std::bad_alloc), and an accessor reaching past its array, or
// an array whose count disagrees with its values, made it read through a null pointer. Refused up front:
//   - <p>, <v>, <vcount>, <h> holding anything but whitespace-separated unsigned integers (list_of_uints);
//   - a <*_array> whose count attribute is not the number of values it holds;
//   - an <accessor> whose offset + count * stride runs past the array it names.
#include <filesystem>
#include <string_view>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

// Throws SceneError(Source, ...) naming the file, the element and what is wrong. `text` is the file's
// contents; `file` names it in the message.
void check_collada_layout(std::string_view text, const std::filesystem::path& file);
// The same for a file on disk (unreadable files are left for the importer to report).
void check_collada_layout(const std::filesystem::path& file);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
