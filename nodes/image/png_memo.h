#pragma once
// Encoded PNGs by content, shared within a process. The default graph writes the albedo three times
// (albedo.png, and the base colour texture of model.glb and of uv_layout.glb) and a watch session
// rewrites model.glb with textures that mostly did not change; encoding is most of the time of such a
// re-evaluation. Entries are keyed by a 128-bit hash of the pixels, the size and the encoder options, so
// a hit returns exactly the bytes encode_png would, and the least recently used entries are dropped past
// a byte budget.
#include <cstddef>
#include <memory>
#include <string>

#include "image/png_writer.h"
#include "texgraph/export.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

using PngBytes = std::shared_ptr<const std::string>;

// encode_png(src, options, threads), or the bytes of an earlier call with the same pixels and options.
// Thread-safe; a second caller of a key being encoded waits for it and lends its thread to the encoding.
PngBytes encode_png_shared(const ImageBuffer& src, const PngEncodeOptions& options, int threads = 0);

// Bytes the store keeps at most (the entries in use by a caller live on in the caller's hands).
inline constexpr size_t kPngMemoBytes = size_t(64) << 20;

struct PngMemoStats {
  size_t entries = 0, bytes = 0;
  uint64_t hits = 0, misses = 0;
};
PngMemoStats png_memo_stats();

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
