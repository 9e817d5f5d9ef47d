#pragma once
// Resampling to another resolution (OpenImageIO's ImageBufAlgo::resize with a triangle, i.e. bilinear,
// filter widened when shrinking): no ringing, so masks and alpha stay within [0, 1].
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

ImageBuffer resize(const ImageBuffer& src, int width, int height, int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
