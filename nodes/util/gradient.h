#pragma once
// A known test image: every texel holds its own texture coordinates, so a consumer that flips,
// transposes or mis-strides pixels is caught by comparing against the formula.
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE

// width x height x channels (1..4). Channel 0 = u of the texel centre, (x + 0.5) / width;
// channel 1 = v of the texel centre, 1 - (y + 0.5) / height (V up, row 0 at the top);
// channel 2 = texel index ramp, (y * width + x) / (width * height); channel 3 = 1.
ImageBuffer uv_gradient(int width, int height, int channels);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
