// image.write: image files through OpenImageIO, written atomically.
#include <memory>

#include "image/image_io.h"
#include "image/node_common.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  NodeSpec s;
  s.type = "image.write";
  s.version = 1;
  s.doc =
      "Writes an image; the format comes from the extension (.png .jpg .tif .exr ...). Colour images are "
      "sRGB-encoded in 8/16-bit files and linear in EXR (premultiplied there when they have alpha); data "
      "images are written as they are. bits = auto: 8-bit PNG/TIFF/JPEG (16-bit for 1-channel data such as "
      "heights), half EXR for colour, float EXR for data. A path with <UDIM> writes one file per tile "
      "(name.1001.png, ...); without it only the first tile is written. The file is written to a temporary "
      "name in the same folder and renamed, so a failed or interrupted write never leaves a half file.";
  s.inputs = {{"image", "image", "image to write"}};
  s.outputs = {{"files", "files", "the files written, with size and mtime"}};
  s.params = {
      {"path", ParamType::OutputPath, nullptr, "file to write, relative to --out; may contain <UDIM>"},
      {"bits",
       ParamType::Enum,
       "auto",
       "sample format: auto, 8, 16, half or float",
       {},
       {},
       {"auto", "8", "16", "half", "float"}},
      {"compression", ParamType::Int, -1,
       "deflate level 0..9 for PNG, EXR and TIFF (zip); -1 = default (PNG: level 1, measured to encode "
       "several "
       "times faster than level 6 for a few percent more bytes; EXR: zip)",
       -1.0, 9.0},
      {"quality", ParamType::Int, 90, "JPEG quality", 1.0, 100.0},
  };
  s.cache = CachePolicy::Disk;
  s.writes_files = true;
  return s;
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto in = image_input(ctx, "image");
  const std::string path = p.get_path("path");
  const std::string bits = p.get_string("bits");
  WriteOptions o;
  o.bits = bits == "8"       ? Bits::U8
           : bits == "16"    ? Bits::U16
           : bits == "half"  ? Bits::Half
           : bits == "float" ? Bits::Float
                             : Bits::Auto;
  o.compression = int(p.get_int("compression"));
  o.quality = int(p.get_int("quality"));
  std::vector<WrittenFile> written;
  try {
    written = write_image_file(*in, path, o);
  } catch (const UnsupportedBits& e) {
    throw NodeError("bits", e.what());
  } catch (const std::exception& e) {
    throw NodeError("path", e.what());
  }
  auto files = std::make_shared<WrittenFiles>();
  for (const WrittenFile& f : written) files->files.push_back({f.path, f.size, f.mtime_ns});
  ctx.set_output("files", files);
}

}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
}  // namespace imaging::nodes
TEXGRAPH_END_NAMESPACE  // namespace texgraph
