// libFuzzer target: scene import from bytes through the scene family's own import function
// (scene::import_scene_file: Assimp with the node's flags, our glTF animation reader, the Builder).
// That function reads files, so the bytes go to a file in /dev/shm (memory) first; the first byte picks
// the extension, which picks the importer. A refused file is a SceneError; nothing may crash.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "scene/assimp_import.h"
#include "texgraph/domain/scene_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* kExts[] = {".glb", ".gltf", ".obj", ".dae", ".fbx"};
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::path(std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp") /
             ("texgraph-fuzz-scene-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  auto file = dir / (std::string("input") + kExts[data[0] % 5]);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  try {
    auto scene = texgraph::scene::import_scene_file(file, {});
    (void)scene;
  } catch (const texgraph::SceneError&) {
  }
  std::filesystem::remove(file);
  return 0;
}
