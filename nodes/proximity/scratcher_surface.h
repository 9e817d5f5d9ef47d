#pragma once
// proximity.texels needs the scratcher as a surface (triangles), and nodes/scene/samples.h only
// gives its sample points. Until Samples itself offers this (proposed: the two methods below as
// virtuals of Samples), a Samples implementation also derives from ScratcherSurface and
// proximity.texels finds it with dynamic_cast.
#include <cstddef>
#include <glm/vec3.hpp>
#include <vector>

namespace texgraph::proximity {

class ScratcherSurface {
 public:
  virtual ~ScratcherSurface() = default;
  // The scratcher's triangles for pair p, indexing the positions of scratcher_surface_positions.
  virtual const std::vector<glm::uvec3>& scratcher_triangles(size_t p) const = 0;
  // World-space vertex positions of the scratcher surface at time index t (same count every time).
  virtual void scratcher_surface_positions(size_t p, size_t t, std::vector<glm::vec3>& positions) const = 0;
};

}  // namespace texgraph::proximity
