#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "texgraph/domain/scene_error.h"

namespace scene_test {

inline std::filesystem::path gltf_dir() {
  return std::filesystem::path(TEXGRAPH_SHARED_DIR) / "data" / "gltf";
}

#define REQUIRE_GLTF_SAMPLES()                                                                \
  do {                                                                                        \
    if (!std::filesystem::exists(scene_test::gltf_dir()))                                     \
      GTEST_SKIP() << "Khronos glTF samples not found at " << scene_test::gltf_dir().string() \
                   << " (TEXGRAPH_SHARED_DIR/data/gltf); conformance tests need them";        \
  } while (0)

// A fresh temporary folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ =
        std::filesystem::temp_directory_path() / ("texgraph_scene_" + std::string(info->test_suite_name()) +
                                                  "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return (path_ / name).string();
  }

 private:
  std::filesystem::path path_;
};

// Runs f and returns the SceneError it throws (fails the test if it throws nothing or something else:
// a NodeError too, which a scene kernel never throws).
template <class F>
texgraph::SceneError expect_scene_error(F&& f) {
  const texgraph::SceneError none(texgraph::SceneInput::Source, "(none)");
  try {
    f();
  } catch (const texgraph::SceneError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected SceneError, got std::exception: " << e.what();
    return none;
  }
  ADD_FAILURE() << "expected SceneError, nothing thrown";
  return none;
}

}  // namespace scene_test
