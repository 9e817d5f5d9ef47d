#pragma once
// Resampling to another resolution (OpenImageIO's ImageBufAlgo::resize with a triangle, i.e. bilinear,
// filter widened when shrinking): no ringing, so masks and alpha stay within [0, 1].
#include "texgraph/image.h"

namespace texgraph::imaging {

ImageBuffer resize(const ImageBuffer& src, int width, int height, int threads = 0);

}  // namespace texgraph::imaging
