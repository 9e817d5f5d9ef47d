#pragma once
// Checks a Collada file's index lists before Assimp reads it. Debian's Assimp 5.2 Collada importer turns
// a non-numeric token inside <p> into a huge allocation (fuzz_scene: a 1 KB file made graphrun take 12 GB
// and 140 s before std::bad_alloc), so files whose <p>, <v>, <vcount> or <h> hold anything but
// whitespace-separated unsigned integers (the schema's list_of_uints) are refused up front.
#include <filesystem>
#include <string_view>

namespace texgraph::scene {

// Throws NodeError("source", ...) naming the file, the element and the byte offset of the first bad
// character. `text` is the file's contents; `file` names it in the message.
void check_collada_index_lists(std::string_view text, const std::filesystem::path& file);
// The same for a file on disk (unreadable files are left for the importer to report).
void check_collada_index_lists(const std::filesystem::path& file);

}  // namespace texgraph::scene
