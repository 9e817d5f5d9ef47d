#include "image/material_presets.h"

#include <algorithm>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

// Exposed colours are display values of fresh surfaces; hardness from Mohs tables (paint films about 3,
// aluminium 2.75, its anodic oxide about 9, common plastics 2.5, wood about 2).
const MaterialPreset kPresets[] = {
    {"painted_metal", {0.80f, 0.80f, 0.82f}, 0.55f, 0.0f, 0.30f, 1.0f, ScratchProfile::V, 3.0f},
    {"bare_aluminium", {0.92f, 0.92f, 0.93f}, 0.35f, 1.0f, 0.20f, 1.0f, ScratchProfile::U, 2.75f},
    {"anodised_metal", {0.90f, 0.91f, 0.92f}, 0.40f, 1.0f, 0.25f, 1.0f, ScratchProfile::V, 9.0f},
    {"plastic", {0.88f, 0.88f, 0.86f}, 0.45f, 0.0f, 0.75f, 0.0f, ScratchProfile::U, 2.5f},
    {"wood", {0.80f, 0.64f, 0.44f}, 0.50f, 0.0f, 0.85f, 0.0f, ScratchProfile::Flat, 2.0f},
};

}  // namespace

const MaterialPreset* find_material_preset(const std::string& name) {
  for (const MaterialPreset& p : kPresets)
    if (name == p.name) return &p;
  return nullptr;
}

std::vector<std::string> material_preset_names() {
  std::vector<std::string> out;
  for (const MaterialPreset& p : kPresets) out.emplace_back(p.name);
  return out;
}

std::vector<std::string> material_choices() {
  std::vector<std::string> c = {"custom"};
  for (auto& n : material_preset_names()) c.push_back(n);
  return c;
}

double scratch_severity(double scratcher, double scratchee) {
  return std::clamp((scratcher - scratchee) / 3.0, 0.05, 1.5);
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
