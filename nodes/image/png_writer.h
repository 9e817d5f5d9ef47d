#pragma once
// A PNG encoder that deflates in parallel: rows are quantized, filtered and deflated in fixed bands of
// 256 rows on different threads (each band an independent raw deflate stream ending on a byte boundary
// with a sync flush, the last one finished; their Adler-32 checksums combined), which together form one
// valid zlib stream. libpng deflates on one thread, which made PNG writing the slowest step of the 4K
// chain (bench_image BM_PngWrite compares both). The band size is fixed, so the file's bytes do not
// depend on the thread count.
#include <cstdint>
#include <string>

#include "texgraph/export.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

enum class PngFilter : uint8_t { None = 0, Sub = 1, Up = 2, Paeth = 4 };
// zlib's match finder: Default (LZ77 over the 32K window), Rle (matches at distance 1 only) or Huffman
// (no matches, entropy coding alone).
enum class PngStrategy : uint8_t { Default, Rle, Huffman };

struct PngEncodeOptions {
  int bits = 8;                      // 8 or 16
  int level = 1;                     // zlib level 0..9
  PngFilter filter = PngFilter::Up;  // image.write's default: smallest files at level 1, as fast as sub
  PngStrategy strategy =
      PngStrategy::Rle;  // smaller and faster than Default with the up filter (bench_png_encode)
  bool srgb = false;     // encode colour channels with the sRGB curve and tag the file sRGB
};

// The bytes of the PNG file of `src` (1 grey, 2 grey+alpha, 3 RGB, 4 RGBA channels). Data values are
// round(levels * clamp(v, 0, 1)); with `srgb` the colour channels are sRGB-encoded (alpha never). Throws
// std::invalid_argument / std::runtime_error.
TEXGRAPH_API std::string encode_png(const ImageBuffer& src, const PngEncodeOptions& options, int threads = 0);

// encode_png written to `path` (not atomically: the caller writes to a temporary path).
TEXGRAPH_API void write_png(const ImageBuffer& src, const std::string& path, const PngEncodeOptions& options,
                            int threads = 0);

// Encoded bytes written to `path` (not atomically). Throws std::runtime_error.
TEXGRAPH_API void write_png_bytes(const std::string& bytes, const std::string& path);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
