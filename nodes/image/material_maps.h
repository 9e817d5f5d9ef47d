#pragma once
// Maps derived from the scratch blend for a PBR material (the thesis' future work): where scratches
// expose bare metal the surface is metallic and its roughness changes.
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// Per-texel scratch coverage in [0, 1]: the alpha the thesis blend gives the scratches there
// (scratch_alpha of the mask, times the scratch image's alpha when `scratches` has one; null = opaque).
ImageBuffer scratch_coverage(const ImageBuffer& mask, bool mask_is_color, float padding,
                             const ImageBuffer* scratches, int threads = 0);

// out = base + (scratched - base) * coverage, 1 channel.
ImageBuffer lerp_by_coverage(const ImageBuffer& coverage, float base, float scratched, int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
