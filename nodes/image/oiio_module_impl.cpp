// texgraph_oiio.so: OpenImageIO behind oiio_module_api.h, loaded on demand (oiio_module.h).
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <stdexcept>

#include "image/oiio_module_api.h"

namespace {

using namespace OIIO;
namespace api = texgraph::imaging::oiio;

TypeDesc type_of(api::Sample s) {
  switch (s) {
    case api::Sample::U8:
      return TypeDesc::UINT8;
    case api::Sample::U16:
      return TypeDesc::UINT16;
    case api::Sample::Half:
      return TypeDesc::HALF;
    case api::Sample::Float:
      break;
  }
  return TypeDesc::FLOAT;
}

class Reader final : public api::FileReader {
 public:
  explicit Reader(const std::string& path) : path_(path) {
    // Straight alpha stays straight (OpenImageIO would premultiply PNG/TIFF alpha on read).
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    in_ = ImageInput::open(path, &config);
    if (!in_) {
      std::string err = OIIO::geterror();
      throw std::runtime_error("cannot read '" + path + "': " + (err.empty() ? "unknown format" : err));
    }
    const ImageSpec& s = in_->spec();
    spec_.width = s.width;
    spec_.height = s.height;
    spec_.channels = s.nchannels;
    for (int c = 0; c < s.nchannels; ++c) spec_.channel_names.push_back(s.channel_name(c));
    spec_.alpha_channel = s.alpha_channel;
    const auto bt = TypeDesc::BASETYPE(s.format.basetype);
    spec_.sample = bt == TypeDesc::UINT8    ? api::Sample::U8
                   : bt == TypeDesc::UINT16 ? api::Sample::U16
                                            : api::Sample::Float;
    spec_.colorspace = s.get_string_attribute("oiio:ColorSpace");
  }
  const api::FileSpec& spec() const override { return spec_; }
  void read_rows(int y0, int y1, void* dest) override {
    if (!in_->read_scanlines(0, 0, y0, y1, 0, 0, spec_.channels, type_of(spec_.sample), dest))
      throw std::runtime_error("cannot read '" + path_ + "': " + in_->geterror());
  }

 private:
  std::string path_;
  std::unique_ptr<ImageInput> in_;
  api::FileSpec spec_;
};

std::unique_ptr<api::FileReader> open(const std::string& path) { return std::make_unique<Reader>(path); }

bool can_write(const std::string& path) { return ImageOutput::create(path) != nullptr; }

void write(const std::string& file_path, const std::string& temp_path, const api::FileWrite& w,
           const void* pixels) {
  auto out = ImageOutput::create(file_path);
  if (!out) throw std::runtime_error("no image writer for '" + file_path + "'");
  const TypeDesc fmt = type_of(w.sample);
  ImageSpec spec(w.width, w.height, int(w.channel_names.size()), fmt);
  spec.channelnames = w.channel_names;
  spec.alpha_channel = w.alpha_channel;
  if (!w.colorspace.empty()) spec.attribute("oiio:ColorSpace", w.colorspace);
  if (!w.datetime.empty()) spec.attribute("DateTime", w.datetime);
  if (w.unassociated_alpha) spec.attribute("oiio:UnassociatedAlpha", 1);
  if (w.png_level >= 0) spec.attribute("png:compressionLevel", w.png_level);
  if (w.png_filter >= 0) spec.attribute("png:filter", w.png_filter);
  if (!w.compression.empty()) spec.attribute("compression", w.compression);
  if (w.jpeg_quality >= 0) spec.attribute("CompressionQuality", w.jpeg_quality);
  const bool integer = w.sample == api::Sample::U8 || w.sample == api::Sample::U16;
  if (!out->open(temp_path, spec)) throw std::runtime_error(out->geterror());
  if (!out->write_image(integer ? fmt : TypeDesc(TypeDesc::FLOAT), pixels))
    throw std::runtime_error(out->geterror());
  if (!out->close()) throw std::runtime_error(out->geterror());
}

void resize(const float* src, int width, int height, int channels, float* dst, int dst_width, int dst_height,
            int threads) {
  // ImageBuf only reads through this pointer.
  const ImageBuf in(ImageSpec(width, height, channels, TypeDesc::FLOAT), const_cast<float*>(src));
  ImageBuf out(ImageSpec(dst_width, dst_height, channels, TypeDesc::FLOAT), dst);
  if (!ImageBufAlgo::resize(out, in, "triangle", 0.f, ROI(0, dst_width, 0, dst_height, 0, 1, 0, channels),
                            threads))
    throw std::runtime_error("resize failed: " + out.geterror());
}

void fillholes_pushpull(const float* src, int width, int height, int channels, float* dst, int threads) {
  ImageSpec spec(width, height, channels, TypeDesc::FLOAT);
  spec.alpha_channel = channels - 1;
  const ImageBuf in(spec, const_cast<float*>(src));
  ImageBuf out = ImageBufAlgo::fillholes_pushpull(in, {}, threads);
  if (out.has_error()) throw std::runtime_error("fillholes_pushpull: " + out.geterror());
  out.get_pixels(ROI(0, width, 0, height, 0, 1, 0, channels), TypeDesc::FLOAT, dst);
}

void contact_sheet(const api::ContactSheet& s, const std::string& temp_path) {
  const float grey[4] = {0.12f, 0.12f, 0.12f, 1.f};
  ImageBuf sheet(ImageSpec(s.width, s.height, 3, TypeDesc::UINT8));
  ImageBufAlgo::fill(sheet, {grey[0], grey[1], grey[2]});
  for (const api::SheetCell& c : s.cells) {
    ImageBuf img(c.image);
    if (img.read(0, 0, true, TypeDesc::FLOAT)) {
      ImageBuf rgb = img;
      if (img.nchannels() == 4) {
        // Transparent texels show the sheet's grey instead of black.
        ImageBuf bg(img.spec());
        ImageBufAlgo::fill(bg, {grey[0], grey[1], grey[2], grey[3]});
        rgb = ImageBufAlgo::over(img, bg);
      }
      int ch[3] = {0, 1, 2};
      if (rgb.nchannels() < 3) ch[1] = ch[2] = 0;
      rgb = ImageBufAlgo::channels(rgb, 3, ch);
      ImageBuf small = ImageBufAlgo::resize(rgb, "", 0, ROI(0, s.cell, 0, s.cell, 0, 1, 0, 3));
      ImageBufAlgo::paste(sheet, c.x, c.y + s.label_height, 0, 0, small);
    }
    ImageBufAlgo::render_text(sheet, c.x + 4, c.y + 15, c.label, 13, s.font, {0.9f, 0.9f, 0.9f});
  }
  if (!sheet.write(temp_path)) throw std::runtime_error(sheet.geterror());
}

const api::Api kApi{api::kApiVersion, open, can_write, write, resize, fillholes_pushpull, contact_sheet};

}  // namespace

extern "C" __attribute__((visibility("default"))) const api::Api* texgraph_oiio_api() { return &kApi; }
