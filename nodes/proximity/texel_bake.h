#pragma once
// proximity.texels' computation (beyond the thesis; how Blender's Dynamic Paint bakes): for every
// texel of the scratchee's UV layout (texel_raster.h), its 3D point at each sampled time is tested
// against the scratcher's *surface*; texels within the threshold become contacts at the texel
// centre's UV. Only texels near the scratcher are queried: texels are grouped in 8x8 blocks of one
// triangle, a block's 3D box must overlap the scratcher's box grown by the threshold, and one
// bounded query from the block's centre must find the scratcher within threshold + half the
// block's diagonal, before its texels are queried one by one against a BVH of the scratcher. Within
// a chunk of several times, a block found out of reach keeps a lower bound of its distance and is not
// queried again until the scratcher's farthest-moving vertex has travelled far enough to close it.
//
// Side (side "outer"): the texel's normal must face the scratcher's closest point, or the scratcher
// is inside the surface by at most `penetration` and the straight line from the texel to it does
// not pass through the scratchee elsewhere. That line test is what keeps the far side of a thin
// part clean here: a scratcher just above a 0.1 plate is within the threshold of the bottom face's
// texels, but only through the plate.
//
// Contacts: uv = texel centre, position = the texel's 3D point (world), triangle = the scratchee
// triangle it lies on, distance = texel to scratcher surface (signed as in proximity.filter),
// point_id = index of the texel in rasterize_texels' order, depth/wear/direction as contact_math.h
// (velocity of the scratcher's surface relative to the scratchee's, at the texel), previous = -1
// (a texel does not move in UV, there is no stroke to draw). Ordered by time, pair, texel.
//
// The scratcher's surface comes from Samples::scratcher_triangles and scratcher_surface_positions;
// ProximityError (Samples) when the Samples value has none (has_scratcher_surface() is false).
#include <cstddef>
#include <string>

#include "proximity/contact_extract.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

// The contact settings of proximity.filter (chunk_times 0 here: about 64k texel queries per chunk; a texel
// list or a whole contact list projected above memory_budget is refused), and the texel grid per tile.
struct TexelSettings : ProximitySettings {
  int width = 1024, height = 1024;
  // The proximity.texels node's id: a refusal raised while another node (a histogram) pulls the sums
  // names the node and param the user can change.
  std::string node_id = "proximity.texels";
};

ProximityResult bake_texel_contacts(const Samples& samples, const TexelSettings& settings,
                                    const ProgressFn& progress = {});
// The same contacts as a stream (see filter_contact_stream).
StreamResult texel_contact_stream(std::shared_ptr<const Samples> samples, const TexelSettings& settings);

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
