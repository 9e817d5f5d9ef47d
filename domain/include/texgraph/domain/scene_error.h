#pragma once
// What the scene kernels (loaders, part selection, sampling) throw for input they cannot work with: a
// KernelError naming which of their inputs is at fault. The scene nodes map these to their params
// (nodes/scene/node_errors.h); a node of another family that calls a scene kernel (the glTF writer
// selecting the scratchee's parts) maps them to its own. Here, not in the scene family, so that such
// a node needs only this header to catch them.
#include "texgraph/domain/kernel_error.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

// nodes/scene/node_errors.h names a param for each, in this order.
enum class SceneInput {
  Source,          // the scene file, OBJ sequence, built-in or host scene, and what it holds
  Unit,            // LoadOptions::unit
  Fps,             // the frame rate asked for (LoadOptions::fps, SampleSettings::fps), and the one in use
  Subdivisions,    // a built-in's tessellation
  FrameCount,      // a built-in's length
  NoiseAmplitude,  // a built-in's noise
  Scene,           // the scene handed to sampling
  Scratcher,       // SampleSettings::scratcher, and the parts it picks
  Scratchee,       // SampleSettings::scratchee, and the parts it picks
  Pairs,           // SampleSettings::pairs
  Frames,          // SampleSettings frame range, and the poses at its times
  Substeps,        // SampleSettings::substeps
  Density,         // SampleSettings::density
  Threshold,       // SampleSettings::threshold, and the surface spacing it makes
  Spacing,         // SampleSettings::spacing
  UvSet,           // SampleSettings::uv_set, and the scratchee's UV sets
};
using SceneError = KernelError<SceneInput>;

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
