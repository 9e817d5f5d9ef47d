#include "export/pbr_material.h"

#include <stdexcept>

#include "export/png_bytes.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {
namespace {

// The first `channels` channels of `src` (a 1-channel image repeated), as a new image.
ImageBuffer take_channels(const ImageBuffer& src, int channels) {
  ImageBuffer out(src.width, src.height, channels);
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x)
      for (int c = 0; c < channels; ++c) out.at(x, y, c) = src.at(x, y, c < src.channels ? c : 0);
  return out;
}

// 8-bit PNG with image.write's level and filter, so a map also written as a file is encoded once.
std::string encode(const ImageBuffer& img, bool srgb) {
  imaging::PngEncodeOptions o;
  o.bits = 8;
  o.srgb = srgb;
  return png_bytes(img, o);
}

// The first `channels` channels of `src` encoded (no copy when that is all of them).
std::string encode_channels(const ImageBuffer& src, int channels, bool srgb) {
  return channels == src.channels ? encode(src, srgb) : encode(take_channels(src, channels), srgb);
}

}  // namespace

ImageBuffer pack_orm(const ImageBuffer* occlusion, const ImageBuffer* roughness, const ImageBuffer* metallic,
                     float occlusion_value, float roughness_value, float metallic_value) {
  const ImageBuffer* maps[3] = {occlusion, roughness, metallic};
  const char* names[3] = {"occlusion", "roughness", "metallic"};
  const float values[3] = {occlusion_value, roughness_value, metallic_value};
  const ImageBuffer* first = nullptr;
  for (const ImageBuffer* m : maps)
    if (m && !first) first = m;
  if (!first) throw std::invalid_argument("no occlusion, roughness or metallic map to pack");
  for (int k = 0; k < 3; ++k)
    if (maps[k] && (maps[k]->width != first->width || maps[k]->height != first->height))
      throw std::invalid_argument(std::string(names[k]) + " map is " + std::to_string(maps[k]->width) + "x" +
                                  std::to_string(maps[k]->height) + ", the others " +
                                  std::to_string(first->width) + "x" + std::to_string(first->height));
  ImageBuffer out(first->width, first->height, 3);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int k = 0; k < 3; ++k) out.at(x, y, k) = maps[k] ? maps[k]->at(x, y, 0) : values[k];
  return out;
}

int add_pbr_material(Builder& b, const MaterialMaps& maps, const std::string& name) {
  json pbr = json::object();
  json material = {{"name", name}};
  if (maps.base_color) {
    const int channels = maps.base_color->channels >= 3 ? 3 : maps.base_color->channels;
    const int tex = b.add_png_texture(encode_channels(*maps.base_color, channels == 2 ? 1 : channels, true),
                                      name + "_baseColor");
    pbr["baseColorTexture"] = {{"index", tex}};
  }
  pbr["roughnessFactor"] = maps.roughness_value;
  pbr["metallicFactor"] = maps.metallic_value;
  if (maps.occlusion || maps.roughness || maps.metallic) {
    // The texture carries the constants of missing maps too, so the factors are 1.
    const ImageBuffer orm = pack_orm(maps.occlusion, maps.roughness, maps.metallic, 1.f, maps.roughness_value,
                                     maps.metallic_value);
    const int tex = b.add_png_texture(encode(orm, false), name + "_occlusionRoughnessMetallic");
    pbr["metallicRoughnessTexture"] = {{"index", tex}};
    pbr["roughnessFactor"] = 1.0;
    pbr["metallicFactor"] = 1.0;
    if (maps.occlusion) material["occlusionTexture"] = {{"index", tex}};
  }
  if (maps.normal) {
    const int tex = b.add_png_texture(encode_channels(*maps.normal, 3, false), name + "_normal");
    material["normalTexture"] = {{"index", tex}};
    if (maps.normal_scale != 1.f) material["normalTexture"]["scale"] = maps.normal_scale;
  }
  material["pbrMetallicRoughness"] = std::move(pbr);
  return b.add("materials", std::move(material));
}

int add_plain_material(Builder& b, const std::string& name, float grey, float roughness, float metallic) {
  return b.add("materials", {{"name", name},
                             {"pbrMetallicRoughness",
                              {{"baseColorFactor", {grey, grey, grey, 1.0}},
                               {"roughnessFactor", roughness},
                               {"metallicFactor", metallic}}}});
}

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
