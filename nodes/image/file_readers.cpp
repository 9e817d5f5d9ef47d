#include "image/file_readers.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <png.h>
#include <strings.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

// libpng reports errors through longjmp; the message is kept for the exception thrown after it.
struct PngErrors {
  std::string message;
};

void png_error_fn(png_structp png, png_const_charp msg) {
  static_cast<PngErrors*>(png_get_error_ptr(png))->message = msg ? msg : "libpng error";
  png_longjmp(png, 1);
}
void png_warning_fn(png_structp, png_const_charp) {}

// The setjmp targets live in these functions, which hold no C++ objects a longjmp could skip.
bool png_read_header(png_structp png, png_infop info, std::FILE* file) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_swap(png);  // 16-bit samples in host (little-endian) order
  png_read_update_info(png, info);
  return true;
}

bool png_read_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  return true;
}

// PNG rows are decoded in order, so the image is decoded whole on the first read (interlaced files
// need every pass anyway) and handed out by rows.
class PngReader final : public oiio::FileReader {
 public:
  explicit PngReader(const std::string& path) : path_(path) {
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) throw std::runtime_error("cannot read '" + path + "': " + std::strerror(errno));
    png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors_, png_error_fn, png_warning_fn);
    if (png_) info_ = png_create_info_struct(png_);
    if (!png_ || !info_) fail("out of memory");
    if (!png_read_header(png_, info_, file_)) fail(errors_.message);
    spec_.width = int(png_get_image_width(png_, info_));
    spec_.height = int(png_get_image_height(png_, info_));
    spec_.channels = png_get_channels(png_, info_);
    spec_.sample = png_get_bit_depth(png_, info_) == 16 ? oiio::Sample::U16 : oiio::Sample::U8;
    static const char* names[4][4] = {{"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
    if (spec_.channels < 1 || spec_.channels > 4) fail("unexpected channel count");
    for (int c = 0; c < spec_.channels; ++c) spec_.channel_names.push_back(names[spec_.channels - 1][c]);
    spec_.alpha_channel = spec_.channels == 2 ? 1 : spec_.channels == 4 ? 3 : -1;
    int intent = 0;
    double gamma = 0;
    if (png_get_sRGB(png_, info_, &intent)) {
      spec_.colorspace = "sRGB";
    } else if (png_get_gAMA(png_, info_, &gamma) && gamma > 0) {
      // Rounded to hundredths, as OpenImageIO does: 2.2, not 2.19998.
      float g = float(1.0 / gamma);
      g = std::round(100.f * g) / 100.f;
      char buf[32];
      std::snprintf(buf, sizeof buf, "Gamma%.2g", double(g));
      spec_.colorspace = g == 1.f ? "linear" : buf;
    } else {
      spec_.colorspace = "sRGB";  // no information: sRGB
    }
  }
  ~PngReader() override {
    if (png_) png_destroy_read_struct(&png_, info_ ? &info_ : nullptr, nullptr);
    if (file_) std::fclose(file_);
  }
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;

  const oiio::FileSpec& spec() const override { return spec_; }

  void read_rows(int y0, int y1, void* dest) override {
    const size_t row =
        size_t(spec_.width) * size_t(spec_.channels) * (spec_.sample == oiio::Sample::U16 ? 2 : 1);
    if (pixels_.empty()) decode(row);
    std::memcpy(dest, pixels_.data() + size_t(y0) * row, size_t(y1 - y0) * row);
  }

 private:
  [[noreturn]] void fail(const std::string& why) {
    throw std::runtime_error("cannot read '" + path_ + "': " + why);
  }

  void decode(size_t row) {
    std::vector<unsigned char> pixels(row * size_t(spec_.height));
    std::vector<png_bytep> rows(size_t(spec_.height));
    for (size_t y = 0; y < rows.size(); ++y) rows[y] = pixels.data() + y * row;
    if (!png_read_rows(png_, rows.data())) fail(errors_.message);
    pixels_ = std::move(pixels);
  }

  std::string path_;
  std::FILE* file_ = nullptr;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  PngErrors errors_;
  oiio::FileSpec spec_;
  std::vector<unsigned char> pixels_;
};

// OpenImageIO's channel order: by layer, then R, G, B, Y, A (and their long names) first, then by name.
struct Chan {
  std::string full, layer, suffix;
  int special = 10000;
};

std::vector<std::string> oiio_channel_order(const Imf::ChannelList& list) {
  std::vector<Chan> chans;
  for (auto it = list.begin(); it != list.end(); ++it) {
    Chan c;
    c.full = it.name();
    const size_t dot = c.full.rfind('.');
    c.layer = dot == std::string::npos ? "" : c.full.substr(0, dot + 1);
    c.suffix = dot == std::string::npos ? c.full : c.full.substr(dot + 1);
    chans.push_back(c);
  }
  std::stable_sort(chans.begin(), chans.end(),
                   [](const Chan& a, const Chan& b) { return a.layer < b.layer; });
  static const char* usual[] = {"R",     "Red", "G",  "Green", "B",  "Blue", "Y",  "real", "imag",  "A",
                                "Alpha", "AR",  "RA", "AG",    "GA", "AB",   "BA", "Z",    "Depth", "Zback"};
  static const char* xyz[] = {"R", "Red",   "G",  "Green", "B",  "Blue", "X",  "Y",  "Z",     "real", "imag",
                              "A", "Alpha", "AR", "RA",    "AG", "GA",   "AB", "BA", "Depth", "Zback"};
  for (size_t b = 0; b < chans.size();) {
    size_t e = b + 1;
    while (e < chans.size() && chans[e].layer == chans[b].layer) ++e;
    auto has = [&](const char* n) {
      for (size_t i = b; i < e; ++i)
        if (strcasecmp(chans[i].suffix.c_str(), n) == 0) return true;
      return false;
    };
    const bool position = has("X") && (has("Y") || has("Z"));
    for (size_t i = b; i < e; ++i) {
      const char** names = position ? xyz : usual;
      const size_t n = position ? std::size(xyz) : std::size(usual);
      for (size_t k = 0; k < n; ++k)
        if (strcasecmp(chans[i].suffix.c_str(), names[k]) == 0) {
          chans[i].special = int(k);
          break;
        }
    }
    std::sort(chans.begin() + long(b), chans.begin() + long(e), [](const Chan& x, const Chan& y) {
      if (x.special != y.special) return x.special < y.special;
      return x.suffix < y.suffix;
    });
    b = e;
  }
  std::vector<std::string> out;
  for (auto& c : chans) out.push_back(c.full);
  return out;
}

class ExrReader final : public oiio::FileReader {
 public:
  ExrReader(const std::string& path, std::unique_ptr<Imf::InputFile> file, std::vector<std::string> names)
      : path_(path), file_(std::move(file)) {
    const Imath::Box2i dw = file_->header().dataWindow();
    x0_ = dw.min.x;
    y0_ = dw.min.y;
    spec_.width = dw.max.x - dw.min.x + 1;
    spec_.height = dw.max.y - dw.min.y + 1;
    spec_.channels = int(names.size());
    spec_.sample = oiio::Sample::Float;
    spec_.colorspace = "Linear";
    for (int c = 0; c < spec_.channels; ++c) {
      const std::string& n = names[size_t(c)];
      const size_t dot = n.rfind('.');
      const std::string suffix = dot == std::string::npos ? n : n.substr(dot + 1);
      if (spec_.alpha_channel < 0 &&
          (strcasecmp(suffix.c_str(), "A") == 0 || strcasecmp(suffix.c_str(), "Alpha") == 0))
        spec_.alpha_channel = c;
    }
    spec_.channel_names = std::move(names);
  }
  const oiio::FileSpec& spec() const override { return spec_; }
  void read_rows(int y0, int y1, void* dest) override {
    const size_t C = size_t(spec_.channels), xs = sizeof(float) * C, ys = xs * size_t(spec_.width);
    // The slice base is where texel (0, 0) of the data window would be: OpenEXR addresses absolute
    // coordinates.
    char* base =
        static_cast<char*>(dest) - (ptrdiff_t(y0_) + y0) * ptrdiff_t(ys) - ptrdiff_t(x0_) * ptrdiff_t(xs);
    Imf::FrameBuffer fb;
    for (size_t c = 0; c < C; ++c)
      fb.insert(spec_.channel_names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), xs, ys));
    try {
      file_->setFrameBuffer(fb);
      file_->readPixels(y0_ + y0, y0_ + y1 - 1);
    } catch (const std::exception& e) {
      throw std::runtime_error("cannot read '" + path_ + "': " + e.what());
    }
  }

 private:
  std::string path_;
  std::unique_ptr<Imf::InputFile> file_;
  oiio::FileSpec spec_;
  int x0_ = 0, y0_ = 0;
};

std::unique_ptr<oiio::FileReader> open_exr(const std::string& path) {
  std::unique_ptr<Imf::InputFile> file;
  try {
    file = std::make_unique<Imf::InputFile>(path.c_str(),
                                            int(std::max(1u, std::thread::hardware_concurrency())));
  } catch (const std::exception& e) {
    throw std::runtime_error("cannot read '" + path + "': " + e.what());
  }
  const Imf::Header& h = file->header();
  if (h.hasType() && h.type().rfind("deep", 0) == 0) return nullptr;
  const Imf::ChannelList& list = h.channels();
  if (list.begin() == list.end()) return nullptr;
  for (auto it = list.begin(); it != list.end(); ++it)
    if (it.channel().type == Imf::UINT || it.channel().xSampling != 1 || it.channel().ySampling != 1)
      return nullptr;
  return std::make_unique<ExrReader>(path, std::move(file), oiio_channel_order(list));
}

}  // namespace

std::unique_ptr<oiio::FileReader> open_png_or_exr(const std::string& path) {
  unsigned char magic[8] = {};
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    const size_t n = std::fread(magic, 1, sizeof magic, f);
    std::fclose(f);
    if (n == sizeof magic && png_sig_cmp(magic, 0, sizeof magic) == 0)
      return std::make_unique<PngReader>(path);
    if (n >= 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01)
      return open_exr(path);
  }
  return nullptr;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
