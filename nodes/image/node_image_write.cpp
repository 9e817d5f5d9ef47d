// image.write: image files through OpenImageIO, written atomically.
#include <memory>

#include "image/image_io.h"
#include "image/node_common.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging::nodes {
namespace {

NodeSpec spec() {
  return {
      .type = "image.write",
      .version = 1,
      .doc =
          "Writes an image; the format comes from the extension (.png .jpg .tif .exr ...). Colour images are "
          "sRGB-encoded in 8/16-bit files and linear in EXR (premultiplied there when they have alpha); data "
          "images are written as they are. bits = auto: 8-bit PNG/TIFF/JPEG (16-bit for 1-channel data such "
          "as heights), half EXR for colour, float EXR for data. A path with <UDIM> writes one file per tile "
          "(name.1001.png, ...); without it only the first tile is written. The file is written to a "
          "temporary name in the same folder and renamed, so a failed or interrupted write never leaves a "
          "half file.",
      .inputs = {{.name = "image", .type = "image", .doc = "image to write"}},
      .outputs = {{.name = "files", .type = "files", .doc = "the files written, with size and mtime"}},
      .params = {{.name = "path",
                  .type = ParamType::OutputPath,
                  .default_value = nullptr,
                  .doc = "file to write, relative to --out; may contain <UDIM>"},
                 {.name = "bits",
                  .type = ParamType::Enum,
                  .default_value = "auto",
                  .doc = "sample format: auto, 8, 16, half or float",
                  .choices = choice_names(kBits)},
                 {.name = "compression",
                  .type = ParamType::Int,
                  .default_value = -1,
                  .doc =
                      "deflate level 0..9 for PNG, EXR and TIFF (zip); -1 = default (PNG: level 1, measured "
                      "to encode several times faster than level 6 for a few percent more bytes; EXR: zip)",
                  .min = -1.0,
                  .max = 9.0},
                 {.name = "quality",
                  .type = ParamType::Int,
                  .default_value = 90,
                  .doc = "JPEG quality",
                  .min = 1.0,
                  .max = 100.0}},
      .cache = CachePolicy::Disk,
      .writes_files = true,
  };
}

void compute(ComputeContext& ctx) {
  const ParamView& p = ctx.params();
  auto in = image_input(ctx, "image");
  const std::string path = p.get_path("path");
  WriteOptions o;
  o.bits = p.get_enum("bits", kBits);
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
