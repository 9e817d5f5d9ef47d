#include "texgraph/domain/uv_layout.h"

#include <fmt/format.h>

#include <istream>
#include <ostream>
#include <stdexcept>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE

size_t UvLayout::byte_size() const {
  return uv.size() * sizeof(glm::vec2) + triangles.size() * (sizeof(glm::uvec3) + 4) + sizeof(UvLayout);
}

bool UvLayout::serialize(std::ostream& out) const {
  io::write_pod_vector(out, uv), io::write_pod_vector(out, triangles), io::write_pod_vector(out, island);
  return true;
}

ValuePtr UvLayout::read(std::istream& in) {
  auto l = std::make_shared<UvLayout>();
  l->uv = io::read_pod_vector<glm::vec2>(in);
  l->triangles = io::read_pod_vector<glm::uvec3>(in);
  l->island = io::read_pod_vector<uint32_t>(in);
  if (l->island.size() != l->triangles.size())
    throw std::runtime_error("uv layout islands do not match triangles");
  for (auto& t : l->triangles)
    if (t.x >= l->uv.size() || t.y >= l->uv.size() || t.z >= l->uv.size())
      throw std::runtime_error("uv layout index out of range");
  return l;
}

std::string UvLayout::summary() const { return fmt::format("uv layout, {} triangles", triangles.size()); }

TEXGRAPH_REGISTER_VALUE("uvlayout", &UvLayout::read);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
