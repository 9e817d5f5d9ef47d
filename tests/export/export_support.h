#pragma once
// Shared by the export tests: writing a scene with the library, where the samples and tools are.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "export/gltf_builder.h"
#include "export/pbr_material.h"
#include "export/scene_export.h"
#include "scene/scene_model.h"

namespace export_test {

namespace fs = std::filesystem;

inline fs::path gltf_samples() { return fs::path(TEXGRAPH_SHARED_DIR) / "data" / "gltf"; }

// The Khronos samples the writer is tried on: skins, morph targets, the three interpolations, UV-less.
inline std::map<std::string, fs::path> sample_files() {
  std::map<std::string, fs::path> out;
  for (const char* name :
       {"CesiumMan", "RiggedSimple", "SimpleSkin", "AnimatedMorphCube", "InterpolationTest", "BoxAnimated"}) {
    for (const char* ext : {".glb", ".gltf"}) {
      const fs::path p = gltf_samples() / name / (std::string(name) + ext);
      if (fs::exists(p)) out[name] = p;
    }
  }
  return out;
}

// A fresh folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("texgraph_export_" + std::string(info->test_suite_name()) + "_" +
                                         info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  ASSERT_TRUE(bool(out)) << p;
}

// The whole scene as .glb with the library (no textured parts).
inline std::string scene_glb(const texgraph::scene::Scene& scene) {
  texgraph::gltf::Builder b("texgraph tests");
  texgraph::gltf::SceneExportOptions o;
  o.default_material = texgraph::gltf::add_plain_material(b, "default", 0.6f, 0.5f, 0.f);
  texgraph::gltf::add_scene(b, scene, {}, o);
  return b.glb();
}

struct CommandRun {
  int exit_code = -1;
  std::string output;
};
inline CommandRun run(const std::string& cmd) {
  const std::string log =
      (fs::temp_directory_path() / ("texgraph_export_run_" + std::to_string(::getpid()))).string();
  const int status = std::system((cmd + " > '" + log + "' 2>&1").c_str());
  CommandRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = "$ " + cmd + "\n" + ss.str();
  fs::remove(log);
  return r;
}

inline bool have_program(const std::string& name) { return run("command -v " + name).exit_code == 0; }

// The validator's npm package as tools/install-test-deps.sh installs it.
inline fs::path validator_modules() {
  return fs::path(TEXGRAPH_SOURCE_DIR) / "build" / "npm" / "node_modules";
}

#define REQUIRE_VALIDATOR()                                                                           \
  do {                                                                                                \
    if (!export_test::have_program("node") ||                                                         \
        !fs::exists(export_test::validator_modules() / "gltf-validator" / "package.json"))            \
      GTEST_SKIP() << "Node or the npm package gltf-validator is absent (tools/install-test-deps.sh " \
                      "installs them into build/npm)";                                                \
  } while (0)

// Runs the Khronos glTF-Validator: passes with no errors and no warnings but "unused object".
inline CommandRun validate(const fs::path& file) {
  return run("NODE_PATH='" + validator_modules().string() + "' node '" + TEXGRAPH_SOURCE_DIR +
             "/tests/export/validate_gltf.js' '" + file.string() + "'");
}

}  // namespace export_test
