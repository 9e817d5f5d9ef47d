#pragma once
// The scratchee's UV layout, a value on an edge: proximity and the scene's UV tools make it, the image
// family pads and masks by it, the glTF writers draw it.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "texgraph/export.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

// The scratchee's UV layout: triangles in UV space with island ids, for island-aware filtering and padding.
class UvLayout final : public Value {
 public:
  std::vector<glm::vec2> uv;
  std::vector<glm::uvec3> triangles;  // indices into uv
  std::vector<uint32_t> island;       // per triangle; triangles sharing UV edges share an island

  std::string type_name() const override { return "uvlayout"; }
  size_t byte_size() const override;
  bool serialize(std::ostream& out) const override;
  std::string summary() const override;
  static ValuePtr read(std::istream& in);
};

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
