#pragma once
// Scratch appearance presets: what a scratch exposes and how it differs from the intact surface, per
// kind of scratchee. The hardness (Mohs scale) of the scratchee against the scratcher's sets how readily
// it scratches (the thesis' future-work item: scratch appearance from the hardness of both parts).
#include <array>
#include <string>
#include <vector>

#include "image/scratch_pattern.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

struct MaterialPreset {
  const char* name;
  std::array<float, 3> exposed;  // display colour of the exposed layer
  float base_roughness, base_metallic;
  float scratch_roughness, scratch_metallic;
  ScratchProfile profile;
  float hardness;  // Mohs
};

// null if `name` is not a preset.
const MaterialPreset* find_material_preset(const std::string& name);
std::vector<std::string> material_preset_names();
// A 'material' param's choices: "custom" (the node's own params), then the presets.
std::vector<std::string> material_choices();

// How readily a scratcher of hardness `scratcher` marks a scratchee of hardness `scratchee`:
// clamp((scratcher - scratchee) / 3, 0.05, 1.5); 1 for a steel tool (6) on paint (3).
double scratch_severity(double scratcher, double scratchee);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
