#pragma once
// A glTF metallic-roughness material from texture maps: base colour (sRGB), a tangent-space normal map
// (OpenGL convention, which is glTF's) and occlusion/roughness/metallic packed into one texture's R, G, B
// channels, as glTF's occlusionTexture and metallicRoughnessTexture read them.
#include <optional>
#include <string>

#include "export/gltf_builder.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

// Occlusion in R, roughness in G, metallic in B, each from channel 0 of its map; a missing map is the
// constant given. The maps present must share one size. Throws std::invalid_argument naming the map that
// differs ("roughness", "metallic") or when no map is given.
ImageBuffer pack_orm(const ImageBuffer* occlusion, const ImageBuffer* roughness, const ImageBuffer* metallic,
                     float occlusion_value, float roughness_value, float metallic_value);

struct MaterialMaps {
  const ImageBuffer* base_color = nullptr;  // linear light (encoded to sRGB in the file); RGB or RGBA
  const ImageBuffer* normal = nullptr;      // n * 0.5 + 0.5 in RGB, OpenGL convention (+Y up the image)
  const ImageBuffer* occlusion = nullptr;   // channel 0, 1 = unoccluded
  const ImageBuffer* roughness = nullptr;   // channel 0
  const ImageBuffer* metallic = nullptr;    // channel 0
  float roughness_value = 0.5f;             // used when the map is missing
  float metallic_value = 0.0f;
  float normal_scale = 1.0f;
};

// Adds the textures and the material; returns the material's index.
int add_pbr_material(Builder& builder, const MaterialMaps& maps, const std::string& name);

// A plain untextured material.
int add_plain_material(Builder& builder, const std::string& name, float grey, float roughness,
                       float metallic);

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
