#pragma once
// What texgraph's OpenImageIO module (libtexgraph_oiio.so) offers. Linking OpenImageIO costs every process
// about 0.3 s of start-up (Debian's build pulls in some 260 shared libraries), so the runtime reads and
// writes PNG and EXR itself and loads this module (oiio_module.h) only when a file format, a resampling
// or a hole filling needs OpenImageIO. Only standard-library types cross: the module links no texgraph
// code, so any host (libtexgraph, a test, a statically linked tool) can load it.
#include <memory>
#include <string>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::oiio {

inline constexpr int kApiVersion = 1;

enum class Sample { U8, U16, Half, Float };

// A file's pixels as stored: `channels` interleaved samples per texel, rows top to bottom.
struct FileSpec {
  int width = 0, height = 0, channels = 0;
  std::vector<std::string> channel_names;
  int alpha_channel = -1;
  Sample sample = Sample::U8;  // what read_rows delivers: U8, U16 or Float (anything else as Float)
  std::string colorspace;      // the reader's colour space name ("sRGB", "linear", "Linear", "Gamma2.2")
};

class FileReader {
 public:
  virtual ~FileReader() = default;
  virtual const FileSpec& spec() const = 0;
  // Rows [y0, y1) of every channel into `dest` (sample type spec().sample). Throws std::runtime_error.
  virtual void read_rows(int y0, int y1, void* dest) = 0;
};

// One image file to write; pixels are `channel_names.size()` interleaved samples per texel, U8/U16 as
// stored, Half and Float given as float (converted by the writer).
struct FileWrite {
  int width = 0, height = 0;
  std::vector<std::string> channel_names;
  int alpha_channel = -1;
  Sample sample = Sample::U8;
  std::string colorspace;  // "sRGB", "Linear" or empty (data)
  std::string datetime;    // "YYYY:MM:DD HH:MM:SS", stamped by formats that record one
  bool unassociated_alpha = false;
  int png_level = -1, png_filter = -1;  // OpenImageIO's png:compressionLevel and png:filter flags
  std::string compression;              // "none", "zip:N" or empty (the format's default)
  int jpeg_quality = -1;
};

struct SheetCell {
  std::string image;  // file to show (skipped when it cannot be read)
  std::string label;
  int x = 0, y = 0;  // top-left corner of the cell's label row
};

struct ContactSheet {
  int width = 0, height = 0, cell = 0, label_height = 0;
  std::vector<SheetCell> cells;
  std::string font;  // TrueType file for the labels; empty = OpenImageIO's default
};

struct Api {
  int version = kApiVersion;
  // Throws std::runtime_error naming the file.
  std::unique_ptr<FileReader> (*open)(const std::string& path) = nullptr;
  bool (*can_write)(const std::string& path) = nullptr;  // a writer exists for this file name
  // Writes `file_path` (whose name chooses the format) at `temp_path`. Throws std::runtime_error.
  void (*write)(const std::string& file_path, const std::string& temp_path, const FileWrite& spec,
                const void* pixels) = nullptr;
  // ImageBufAlgo::resize with a triangle filter (widened when shrinking).
  void (*resize)(const float* src, int width, int height, int channels, float* dst, int dst_width,
                 int dst_height, int threads) = nullptr;
  // ImageBufAlgo::fillholes_pushpull; the last of `channels` is the alpha marking known texels.
  void (*fillholes_pushpull)(const float* src, int width, int height, int channels, float* dst,
                             int threads) = nullptr;
  // Writes a contact sheet (8-bit RGB PNG) at `temp_path`. Throws std::runtime_error.
  void (*contact_sheet)(const ContactSheet& sheet, const std::string& temp_path) = nullptr;
};

}  // namespace imaging::oiio
TEXGRAPH_END_NAMESPACE  // namespace texgraph

    // The module's one exported symbol.
    extern "C" const texgraph::imaging::oiio::Api*
    texgraph_oiio_api();
