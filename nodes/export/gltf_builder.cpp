#include "export/gltf_builder.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {
namespace {

// Sampler codes (the OpenGL enums glTF 2.0 reuses).
constexpr int kLinear = 9729, kLinearMipmapLinear = 9987, kRepeat = 10497;

void pad_to_4(std::string& s, char fill) {
  while (s.size() % 4) s.push_back(fill);
}

void put_u32(std::string& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(char((v >> (8 * i)) & 0xFF));
}

template <class T>
void min_max(const T* data, size_t count, int components, json& mins, json& maxs) {
  mins = json::array();
  maxs = json::array();
  for (int c = 0; c < components; ++c) {
    T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
    for (size_t i = 0; i < count; ++i) {
      const T v = data[i * size_t(components) + size_t(c)];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    mins.push_back(lo);
    maxs.push_back(hi);
  }
}

size_t component_size(Component c) {
  switch (c) {
    case Component::UnsignedByte:
      return 1;
    case Component::UnsignedShort:
      return 2;
    default:
      return 4;
  }
}

}  // namespace

const char* accessor_type(int components) {
  switch (components) {
    case 1:
      return "SCALAR";
    case 2:
      return "VEC2";
    case 3:
      return "VEC3";
    case 4:
      return "VEC4";
    case 16:
      return "MAT4";
    default:
      throw std::invalid_argument("no glTF accessor type has " + std::to_string(components) + " components");
  }
}

Builder::Builder(const std::string& generator) {
  doc_["asset"] = {{"version", "2.0"}, {"generator", generator}};
}

int Builder::add(const char* array, json object) {
  json& a = doc_[array];
  if (!a.is_array()) a = json::array();
  a.push_back(std::move(object));
  return int(a.size() - 1);
}

int Builder::add_buffer_view(const void* data, size_t bytes, Target target) {
  pad_to_4(bin_, '\0');
  json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
  if (target != Target::None) view["target"] = int(target);
  bin_.append(static_cast<const char*>(data), bytes);
  return add("bufferViews", std::move(view));
}

int Builder::add_floats(const float* data, size_t count, int components, Target target) {
  if (count == 0) throw std::invalid_argument("an accessor needs at least one element");
  const size_t n = count * size_t(components);
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(data[i])) throw std::invalid_argument("non-finite value in a glTF accessor");
  json acc = {{"bufferView", add_buffer_view(data, n * sizeof(float), target)},
              {"componentType", int(Component::Float)},
              {"count", count},
              {"type", accessor_type(components)}};
  min_max(data, count, components, acc["min"], acc["max"]);
  return add("accessors", std::move(acc));
}

int Builder::add_uints(const void* data, size_t count, int components, Component component, Target target,
                       bool normalized) {
  if (count == 0) throw std::invalid_argument("an accessor needs at least one element");
  const size_t n = count * size_t(components);
  json acc = {{"bufferView", add_buffer_view(data, n * component_size(component), target)},
              {"componentType", int(component)},
              {"count", count},
              {"type", accessor_type(components)}};
  if (normalized) acc["normalized"] = true;
  switch (component) {
    case Component::UnsignedByte:
      min_max(static_cast<const uint8_t*>(data), count, components, acc["min"], acc["max"]);
      break;
    case Component::UnsignedShort:
      min_max(static_cast<const uint16_t*>(data), count, components, acc["min"], acc["max"]);
      break;
    case Component::UnsignedInt:
      min_max(static_cast<const uint32_t*>(data), count, components, acc["min"], acc["max"]);
      break;
    case Component::Float:
      throw std::invalid_argument("add_uints takes integer components");
  }
  return add("accessors", std::move(acc));
}

int Builder::add_indices(const std::vector<uint32_t>& indices) {
  const uint32_t top = indices.empty() ? 0 : *std::max_element(indices.begin(), indices.end());
  // 65535 is the primitive-restart value of unsigned short indices, so it may not appear as an index.
  if (top < 65535) {
    std::vector<uint16_t> small(indices.begin(), indices.end());
    return add_uints(small.data(), small.size(), 1, Component::UnsignedShort, Target::ElementArrayBuffer);
  }
  return add_uints(indices.data(), indices.size(), 1, Component::UnsignedInt, Target::ElementArrayBuffer);
}

int Builder::add_png_texture(const std::string& png_bytes, const std::string& name) {
  if (sampler_ < 0)
    sampler_ = add(
        "samplers",
        {{"magFilter", kLinear}, {"minFilter", kLinearMipmapLinear}, {"wrapS", kRepeat}, {"wrapT", kRepeat}});
  const int view = add_buffer_view(png_bytes.data(), png_bytes.size());
  const int image = add("images", {{"bufferView", view}, {"mimeType", "image/png"}, {"name", name}});
  return add("textures", {{"sampler", sampler_}, {"source", image}, {"name", name}});
}

std::string Builder::glb() const {
  json doc = doc_;
  if (!bin_.empty()) doc["buffers"] = json::array({{{"byteLength", bin_.size()}}});
  std::string text = doc.dump();
  pad_to_4(text, ' ');
  std::string bin = bin_;
  pad_to_4(bin, '\0');
  const size_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size());
  if (total > std::numeric_limits<uint32_t>::max())
    throw std::invalid_argument("the model is larger than a .glb can hold (4 GiB)");
  std::string out;
  out.reserve(total);
  out.append("glTF", 4);
  put_u32(out, 2);
  put_u32(out, uint32_t(total));
  put_u32(out, uint32_t(text.size()));
  out.append("JSON", 4);
  out += text;
  if (!bin.empty()) {
    put_u32(out, uint32_t(bin.size()));
    out.append("BIN\0", 4);
    out += bin;
  }
  return out;
}

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
