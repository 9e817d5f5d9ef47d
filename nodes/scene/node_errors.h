#pragma once
// The scene nodes' side of the scene kernels' errors: scene.load and animation.sample name the kernel
// inputs' params alike (each node meets only the inputs its kernels take).
#include <cstddef>
#include <iterator>
#include <utility>

#include "texgraph/domain/scene_error.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

inline const char* node_param(SceneInput input) {
  // In SceneInput's order.
  static constexpr const char* kParams[] = {
      "source",  "unit",      "fps",       "subdivisions", "frame_count", "noise_amplitude",
      "scene",   "scratcher", "scratchee", "pairs",        "frames",      "substeps",
      "density", "threshold", "spacing",   "uv_set"};
  static_assert(std::size(kParams) == size_t(SceneInput::UvSet) + 1, "one param per SceneInput");
  return kParams[size_t(input)];
}

// Runs f(), turning a SceneError into NodeError(its param, message).
template <class F>
auto map_scene_errors(F&& f) -> decltype(f()) {
  return map_kernel_errors<SceneInput>(node_param, std::forward<F>(f));
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
