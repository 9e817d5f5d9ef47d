#pragma once
// Tangent-space normal map from a height map.
//
// Heights are in [0, 1]; slopes are per texel: with strength s, n = normalize(-s dh/dx, -s dh/dy, 1) where
// x runs right and y runs up the image (+V, the tangent frame's bitangent in the OpenGL convention).
// A ramp rising by 1/s per texel therefore tilts the normal 45 degrees. DirectX flips the green channel.
// Output: 3 channels n * 0.5 + 0.5 (a Data image).
#include "image/edge.h"
#include "texgraph/choice.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

enum class NormalMethod {
  Central,  // (h[x+1] - h[x-1]) / 2
  Sobel,    // 3x3 Sobel, weights (1 2 1) across, scaled by 1/8 so a ramp gives the same slope as central
};
enum class NormalConvention { OpenGL, DirectX };
inline constexpr Choice<NormalMethod> kNormalMethods[] = {{"sobel", NormalMethod::Sobel},
                                                          {"central", NormalMethod::Central}};
inline constexpr Choice<NormalConvention> kNormalConventions[] = {{"opengl", NormalConvention::OpenGL},
                                                                  {"directx", NormalConvention::DirectX}};

ImageBuffer normal_from_height(const ImageBuffer& height, float strength, NormalMethod method,
                               NormalConvention convention, Edge edge = Edge::Clamp, int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
