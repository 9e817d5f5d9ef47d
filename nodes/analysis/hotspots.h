#pragma once
// The hottest regions of a wear (or density) map, for engineers: where, on the part and in UV,
// and what share of the total each carries.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "texgraph/domain/contacts.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE

struct Hotspot {
  int x = 0, y = 0;       // peak texel (row 0 at the top)
  glm::vec2 uv{0};        // UV of the peak texel's centre (V up)
  double peak = 0;        // map value at the peak
  double share = 0;       // this region's sum / the whole map's sum, in [0, 1]
  glm::vec3 position{0};  // contact-weighted mean 3D position of the region (world space)
  size_t contacts = 0;    // contacts whose UV falls in the region
};

struct HotspotOptions {
  int count = 5;         // how many regions
  double radius = 0.05;  // region radius as a fraction of the map width (peaks closer than 2r merge)
};

// Greedy peak picking: take the largest texel, claim every texel within `radius` of it as its region,
// repeat on what is left. `weights` (one per contact, may be empty = 1 each) weight the 3D positions.
std::vector<Hotspot> find_hotspots(const ImageBuffer& map, const Contacts& contacts,
                                   std::span<const float> weights, const HotspotOptions& options);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
