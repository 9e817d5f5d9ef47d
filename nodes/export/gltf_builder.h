#pragma once
// A glTF 2.0 document under construction: the JSON tree and the one binary buffer it points into.
// Every add_* call appends to both and returns the index of what it added, so exporters read like the
// file they make. Accessors get exact min/max (the validator compares them with the data), buffer views
// start on 4-byte boundaries, and glb() packs the result as a binary glTF (.glb).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

using json = nlohmann::json;

// glTF's numeric codes.
enum class Component : int { UnsignedByte = 5121, UnsignedShort = 5123, UnsignedInt = 5125, Float = 5126 };
enum class Target : int { None = 0, ArrayBuffer = 34962, ElementArrayBuffer = 34963 };
enum class PrimitiveMode : int { Triangles = 4 };

// "SCALAR", "VEC2", "VEC3", "VEC4" or "MAT4" for 1, 2, 3, 4 or 16 components.
const char* accessor_type(int components);

class Builder {
 public:
  // Starts a document with asset.version "2.0" and `generator`.
  explicit Builder(const std::string& generator);

  json& doc() { return doc_; }
  const json& doc() const { return doc_; }
  const std::string& bin() const { return bin_; }

  // Appends `object` to the top-level array `array` ("nodes", "meshes", ...) and returns its index.
  int add(const char* array, json object);

  // Copies `bytes` into the buffer as a new buffer view (4-byte aligned) and returns its index.
  int add_buffer_view(const void* data, size_t bytes, Target target = Target::None);

  // Float accessors of `count` elements of `components` floats each (1, 2, 3, 4 or 16), with min/max.
  // Throws std::invalid_argument on a non-finite value: glTF has no NaN.
  int add_floats(const float* data, size_t count, int components, Target target = Target::ArrayBuffer);
  // Integer accessors: unsigned byte/short/int elements, with min/max; `normalized` for colours.
  int add_uints(const void* data, size_t count, int components, Component component, Target target,
                bool normalized = false);
  // Triangle indices (3 per triangle): unsigned short when every index fits below 65535, else unsigned int.
  int add_indices(const std::vector<uint32_t>& indices);

  // An embedded image (its bytes in a buffer view) and a texture sampling it with trilinear filtering.
  int add_png_texture(const std::string& png_bytes, const std::string& name);

  // The binary glTF: header, JSON chunk (padded with spaces), BIN chunk (padded with zeros).
  std::string glb() const;

 private:
  json doc_;
  std::string bin_;
  int sampler_ = -1;
};

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
