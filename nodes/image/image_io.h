#pragma once
// Image files through OpenImageIO, with texgraph's colour rules:
//  - inside, colour images are linear light with straight (unassociated) alpha; data images are numbers;
//  - 8/16-bit colour files (PNG, JPEG, TIFF) hold sRGB-encoded values: decoded on read, encoded on write
//    (exact quantizers, alpha is never encoded); float/half files (EXR) hold linear values;
//  - EXR colour images with alpha are premultiplied on disk (the OpenEXR convention): multiplied on
//    write, divided on read;
//  - data images are written as they are (8/16-bit: round(levels * clamp(v, 0, 1))).
// Writes are atomic (temporary file in the same folder, then rename).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "texgraph/choice.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

enum class RoleChoice {
  Auto,   // 3+ channels (after selection) = colour, 1-2 = data; metadata saying linear skips decoding
  Color,  // colour: integer files are sRGB-decoded unless their metadata says linear
  Data,   // numbers as stored (integers scaled to [0, 1])
};
inline constexpr Choice<RoleChoice> kRoleChoices[] = {
    {"auto", RoleChoice::Auto}, {"color", RoleChoice::Color}, {"data", RoleChoice::Data}};

struct ReadOptions {
  RoleChoice role = RoleChoice::Auto;
  std::vector<std::string> channels;  // names ("R", "A") or indices ("0"); empty = all
};

// Whether `path` names UDIM tiles ("albedo.<UDIM>.png") rather than one file.
inline bool is_udim_pattern(const std::string& path) { return path.find("<UDIM>") != std::string::npos; }

// Reads `path`; if it contains "<UDIM>", every existing file matching it with a 4-digit tile number
// becomes a tile. Throws std::runtime_error with a readable message.
Image read_image_file(const std::string& path, const ReadOptions& options = {}, int threads = 0);

enum class Bits { Auto, U8, U16, Half, Float };
inline constexpr Choice<Bits> kBits[] = {
    {"auto", Bits::Auto}, {"8", Bits::U8}, {"16", Bits::U16}, {"half", Bits::Half}, {"float", Bits::Float}};

struct WriteOptions {
  Bits bits =
      Bits::Auto;  // auto: PNG/TIFF 8 (16 for 1-channel data), JPEG 8, EXR half (colour) / float (data)
  int compression =
      -1;  // zlib level 0..9 for PNG, EXR (zip) and TIFF (zip); -1 = kDefaultPngLevel / format default
  int quality = 90;  // JPEG
  // PNG encoder: texgraph's band-parallel one (png_writer.h), or OpenImageIO's (libpng, one thread).
  enum class PngEncoder { Texgraph, Oiio } png_encoder = PngEncoder::Texgraph;
  // Row filter. Texgraph encoder: 0 none, 1 sub, 2 up, 4 paeth. OIIO encoder: its png:filter flags
  // (0 = libpng's adaptive choice, 8 none, 16 sub, 32 up, 128 paeth). -1 = kDefaultPngFilter.
  int png_filter = -1;
};

// PNG deflate level used when compression = -1. Chosen from bench_image's PNG sweep (see
// tests/bench/image_chain.cpp): level 1 encodes a 4K heat map several times faster than libpng's
// default 6 for a file only slightly larger.
inline constexpr int kDefaultPngLevel = 1;
inline constexpr int kDefaultPngFilter =
    2;  // up: smallest files at level 1 in BM_PngWrite, same speed as sub

struct WrittenFile {
  std::string path;
  uint64_t size = 0;
  int64_t mtime_ns = 0;
};

// A bit depth the file format cannot store (bits=half for a PNG): the fix is the `bits` param. Every
// other std::invalid_argument from writing is about the path (its format) or the image.
struct UnsupportedBits : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

// Writes every tile (path with "<UDIM>": one file per tile, the tile number substituted; otherwise the
// first tile only). Throws UnsupportedBits for format/bits combinations, std::invalid_argument for a
// format with no writer, and std::runtime_error for I/O failures.
std::vector<WrittenFile> write_image_file(const Image& image, const std::string& path,
                                          const WriteOptions& options = {}, int threads = 0);

// One buffer to one file (atomic). Returns its fingerprint.
WrittenFile write_buffer(const ImageBuffer& buffer, ImageRole role, const std::string& path,
                         const WriteOptions& options = {}, int threads = 0);

// The bit depth auto would choose (exposed for tests and --describe docs).
Bits auto_bits(const std::string& path, ImageRole role, int channels);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
