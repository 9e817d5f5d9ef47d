#pragma once
// Textures compiled into the runtime (image.read's "builtin:NAME"), generated procedurally at any
// resolution; deterministic and tileable.
//   painted_metal  a painted-metal base colour: muted blue-grey paint with large-scale mottling, fine
//                  orange-peel grain, grime streaks and a few chips showing primer and bare steel
//   blue           the thesis' plain blue test texture (sRGB 0, 0, 255)
//   procedural     pattern.scratches' default imagery (RGBA, alpha = scratch coverage)
#include <string>
#include <vector>

#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

std::vector<std::string> builtin_texture_names();
// name without the "builtin:" prefix; throws std::invalid_argument naming the known textures if unknown.
Image builtin_texture(const std::string& name, int width, int height, int threads = 0);
// Floats per texel builtin_texture(name) allocates at its peak (3 for RGB, 5 for procedural's colour and
// height), for an estimate before drawing; 4 for an unknown name (which is refused anyway).
int builtin_texture_floats(const std::string& name);

ImageBuffer painted_metal(int width, int height, uint32_t seed = 7, int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
