#pragma once
// EXR files written with OpenEXR directly (no OpenImageIO in the process). The header is the one
// OpenImageIO's writer makes for the same image (channels, windows, zip level 4 unless told, capDate
// from `datetime`), so the bytes are the same whichever writes them.
#include <string>

#include "image/oiio_module_api.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// `pixels`: spec.channel_names.size() interleaved floats per texel; spec.sample Half or Float.
// Throws std::runtime_error.
void write_exr(const std::string& path, const oiio::FileWrite& spec, const float* pixels, int threads);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
