#include "image/image_io.h"

#include <sys/stat.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <regex>
#include <stdexcept>

#include "image/buffer.h"
#include "image/exr_file.h"
#include "image/file_readers.h"
#include "image/oiio_module.h"
#include "image/parallel.h"
#include "image/png_memo.h"
#include "image/png_writer.h"
#include "image/srgb.h"
#include "texgraph/atomic_file.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace fs = std::filesystem;

namespace {

std::string reproducible_datetime() {
  long long t = 0;
  if (const char* e = std::getenv("SOURCE_DATE_EPOCH"); e && *e) t = std::atoll(e);
  std::time_t tt = std::time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y:%m:%d %H:%M:%S", &tm);
  return buf;
}

std::string lower_ext(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

bool is_exr(const std::string& e) { return e == ".exr" || e == ".sxr" || e == ".mxr"; }
bool is_jpeg(const std::string& e) { return e == ".jpg" || e == ".jpeg" || e == ".jpe"; }
bool is_png(const std::string& e) { return e == ".png"; }
bool is_tiff(const std::string& e) { return e == ".tif" || e == ".tiff"; }
bool is_float_format(const std::string& e) { return is_exr(e) || e == ".hdr" || e == ".pfm"; }

bool says_linear(const std::string& cs) {
  std::string l = cs;
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return l == "linear" || l == "scene_linear" || l == "lin_srgb" || l == "lin_rec709" || l == "raw";
}

// One file -> one buffer.
ImageBuffer read_one(const std::string& path, const ReadOptions& opt, int threads, ImageRole& role_out) {
  // PNG and EXR are read here; every other format through OpenImageIO, loaded for it.
  std::unique_ptr<oiio::FileReader> in = open_png_or_exr(path);
  if (!in) in = oiio_module("reading '" + path + "'").open(path);
  const oiio::FileSpec& spec = in->spec();
  const int W = spec.width, H = spec.height, NC = spec.channels;
  if (W <= 0 || H <= 0 || NC <= 0) throw std::runtime_error("'" + path + "' has no pixels");
  // Channel selection.
  std::vector<int> sel;
  if (opt.channels.empty()) {
    for (int c = 0; c < NC; ++c) sel.push_back(c);
  } else {
    for (const std::string& name : opt.channels) {
      int idx = -1;
      for (int c = 0; c < NC; ++c)
        if (spec.channel_names[size_t(c)] == name) idx = c;
      if (idx < 0 && !name.empty() && std::all_of(name.begin(), name.end(), ::isdigit)) idx = std::stoi(name);
      if (idx < 0 || idx >= NC) {
        std::string have;
        for (int c = 0; c < NC; ++c) {
          if (c) have += ",";
          have += spec.channel_names[size_t(c)];
        }
        throw std::invalid_argument("'" + path + "' has no channel '" + name + "' (channels: " + have + ")");
      }
      sel.push_back(idx);
    }
  }
  const int C = int(sel.size());
  const bool u8 = spec.sample == oiio::Sample::U8, u16 = spec.sample == oiio::Sample::U16;
  const std::string& cs = spec.colorspace;
  const std::string ext = lower_ext(path);

  ImageRole role;
  if (opt.role == RoleChoice::Color)
    role = ImageRole::Color;
  else if (opt.role == RoleChoice::Data)
    role = ImageRole::Data;
  else
    role = C >= 3 ? ImageRole::Color : ImageRole::Data;
  role_out = role;
  const bool integer = u8 || u16;
  const bool decode = role == ImageRole::Color && (integer ? !says_linear(cs) : cs == "sRGB");
  const int alpha = spec.alpha_channel;
  std::vector<bool> is_alpha(static_cast<size_t>(C));
  for (int k = 0; k < C; ++k) is_alpha[size_t(k)] = sel[size_t(k)] == alpha;

  ImageBuffer b = make_buffer(W, H, C);
  const size_t n = size_t(W) * size_t(H);
  const size_t bytes = u8 ? 1 : u16 ? 2 : sizeof(float);
  const float* lut8 = srgb8_decode_table();
  const float* lut16 = u16 ? srgb16_decode_table() : nullptr;
  // Decoding (libpng / libtiff / OpenEXR on this thread) is pipelined with the conversion to linear
  // float (another task): chunk k+1 is decoded while chunk k is converted, through two small buffers.
  const int chunk_rows =
      std::max(1, int((size_t(1) << 20) / std::max<size_t>(1, size_t(W) * size_t(NC) * bytes)));
  const size_t row_bytes = size_t(W) * size_t(NC) * bytes;
  std::vector<unsigned char> raw[2];
  raw[0].resize(size_t(chunk_rows) * row_bytes);
  raw[1].resize(size_t(chunk_rows) * row_bytes);
  auto convert = [&](const unsigned char* data, int y0, int y1) {
    for (size_t i = size_t(y0) * size_t(W), r = 0; i < size_t(y1) * size_t(W); ++i, ++r)
      for (int k = 0; k < C; ++k) {
        const size_t src = r * size_t(NC) + size_t(sel[size_t(k)]);
        const bool dec = decode && !is_alpha[size_t(k)];
        float v;
        if (u8) {
          const uint8_t q = data[src];
          v = dec ? lut8[q] : float(q) * (1.f / 255.f);
        } else if (u16) {
          const uint16_t q = reinterpret_cast<const uint16_t*>(data)[src];
          v = dec ? lut16[q] : float(q) * (1.f / 65535.f);
        } else {
          v = reinterpret_cast<const float*>(data)[src];
          if (dec) v = srgb_to_linear(v);
        }
        b.pixels[i * size_t(C) + size_t(k)] = v;
      }
  };
  {
    tbb::task_group pending;
    int k = 0;
    for (int y0 = 0; y0 < H; y0 += chunk_rows, k ^= 1) {
      const int y1 = std::min(H, y0 + chunk_rows);
      std::exception_ptr failed;
      try {
        in->read_rows(y0, y1, raw[k].data());
      } catch (...) {
        failed = std::current_exception();
      }
      pending.wait();  // the conversion of the previous chunk (the other buffer) is done
      if (failed) std::rethrow_exception(failed);
      const unsigned char* data = raw[k].data();
      if (threads == 1)
        convert(data, y0, y1);
      else
        pending.run([&convert, data, y0, y1] { convert(data, y0, y1); });
    }
    pending.wait();
  }
  in.reset();
  // EXR colour with alpha: premultiplied on disk -> straight inside.
  int alpha_k = -1;
  for (int k = 0; k < C; ++k)
    if (is_alpha[size_t(k)]) alpha_k = k;
  if (is_exr(ext) && role == ImageRole::Color && alpha_k >= 0) {
    parallel_ranges(0, int64_t(n), threads, 1 << 16, [&](int64_t a, int64_t e) {
      for (size_t i = size_t(a); i < size_t(e); ++i) {
        const float al = b.pixels[i * size_t(C) + size_t(alpha_k)];
        if (al > 0.f && al != 1.f)
          for (int k = 0; k < C; ++k)
            if (k != alpha_k) b.pixels[i * size_t(C) + size_t(k)] /= al;
      }
    });
  }
  return b;
}

std::vector<std::pair<int, std::string>> udim_files(const std::string& pattern) {
  const size_t at = pattern.find("<UDIM>");
  const fs::path full(pattern);
  const fs::path dir = full.parent_path().empty() ? fs::path(".") : full.parent_path();
  const std::string name = full.filename().string();
  const size_t nat = name.find("<UDIM>");
  if (at == std::string::npos || nat == std::string::npos)
    throw std::invalid_argument("<UDIM> must be in the file name, not a folder: " + pattern);
  const std::string pre = name.substr(0, nat), post = name.substr(nat + 6);
  std::vector<std::pair<int, std::string>> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    if (f.size() != pre.size() + 4 + post.size() || f.compare(0, pre.size(), pre) != 0 ||
        f.compare(pre.size() + 4, post.size(), post) != 0)
      continue;
    const std::string num = f.substr(pre.size(), 4);
    if (!std::all_of(num.begin(), num.end(), ::isdigit)) continue;
    const int u = std::stoi(num);
    if (u >= 1001 && u <= 1999) out.emplace_back(u, e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// stat()'s nanosecond mtime, the clock WrittenFiles::still_on_disk() compares against (libstdc++'s
// filesystem::file_time_type counts from a different epoch).
int64_t mtime_ns(const fs::path& p) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return 0;
  return int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
}

}  // namespace

Image read_image_file(const std::string& path, const ReadOptions& opt, int threads) {
  Image img;
  if (path.find("<UDIM>") == std::string::npos) {
    ImageRole role;
    ImageBuffer b = read_one(path, opt, threads, role);
    img.role = role;
    img.tiles.push_back({1001, std::move(b)});
    return img;
  }
  const auto files = udim_files(path);
  if (files.empty()) throw std::runtime_error("no files match '" + path + "'");
  for (const auto& [udim, file] : files) {
    ImageRole role;
    ImageBuffer b = read_one(file, opt, threads, role);
    if (!img.tiles.empty() && role != img.role)
      throw std::runtime_error("UDIM tiles of '" + path + "' disagree on role");
    img.role = role;
    img.tiles.push_back({udim, std::move(b)});
  }
  return img;
}

Bits auto_bits(const std::string& path, ImageRole role, int channels) {
  const std::string e = lower_ext(path);
  if (is_float_format(e)) return role == ImageRole::Data ? Bits::Float : Bits::Half;
  if (is_jpeg(e)) return Bits::U8;
  if (role == ImageRole::Data && channels == 1) return Bits::U16;  // heights: 8 bits would band
  return Bits::U8;
}

WrittenFile write_buffer(const ImageBuffer& src, ImageRole role, const std::string& path,
                         const WriteOptions& opt, int threads) {
  const std::string ext = lower_ext(path);
  if (src.width <= 0 || src.height <= 0 || src.channels <= 0) throw std::invalid_argument("image is empty");
  Bits bits = opt.bits == Bits::Auto ? auto_bits(path, role, src.channels) : opt.bits;
  auto name = [](Bits b) {
    switch (b) {
      case Bits::U8:
        return "8";
      case Bits::U16:
        return "16";
      case Bits::Half:
        return "half";
      case Bits::Float:
        return "float";
      case Bits::Auto:
        break;
    }
    return "auto";
  };
  if (is_jpeg(ext) && bits != Bits::U8)
    throw UnsupportedBits(std::string("JPEG files are 8-bit; bits=") + name(bits) + " is not possible");
  if (is_png(ext) && (bits == Bits::Half || bits == Bits::Float))
    throw UnsupportedBits(std::string("PNG files are 8 or 16-bit; bits=") + name(bits) +
                          " needs .exr or .tif");
  if (is_exr(ext) && (bits == Bits::U8 || bits == Bits::U16))
    throw UnsupportedBits(std::string("EXR files are half or float; bits=") + name(bits) +
                          " needs .png or .tif");
  const bool own_png = is_png(ext) && opt.png_encoder == WriteOptions::PngEncoder::Texgraph;
  // PNG and EXR are written here; every other format through OpenImageIO, loaded for it.
  const oiio::Api* module = nullptr;
  if (!own_png && !is_exr(ext)) {
    module = &oiio_module("writing '" + path + "'");
    if (!module->can_write(path))
      throw std::invalid_argument("no image writer for '" + path + "' (use .png, .jpg, .tif or .exr)");
  }

  // JPEG has no alpha: drop it.
  int C = src.channels;
  const bool has_alpha = C == 2 || C == 4;
  int OC = C;
  if (is_jpeg(ext) && has_alpha) OC = C - 1;
  if (OC > 4 && is_png(ext))
    throw std::invalid_argument("PNG files hold at most 4 channels, image has " + std::to_string(C));
  const int alpha = has_alpha && OC == C ? C - 1 : -1;

  oiio::FileWrite spec;
  spec.width = src.width;
  spec.height = src.height;
  spec.sample = bits == Bits::U8     ? oiio::Sample::U8
                : bits == Bits::U16  ? oiio::Sample::U16
                : bits == Bits::Half ? oiio::Sample::Half
                                     : oiio::Sample::Float;
  static const char* names[4][4] = {{"Y"}, {"Y", "A"}, {"R", "G", "B"}, {"R", "G", "B", "A"}};
  for (int c = 0; c < OC; ++c)
    spec.channel_names.push_back(OC <= 4 ? names[OC - 1][c] : "channel" + std::to_string(c));
  spec.alpha_channel = alpha;
  const bool integer = bits == Bits::U8 || bits == Bits::U16;
  const bool encode = role == ImageRole::Color && integer;
  if (role == ImageRole::Color) spec.colorspace = integer ? "sRGB" : "Linear";
  // OpenEXR output stamps the wall-clock time unless DateTime is set: outputs must be byte-identical for the
  // same graph, so the stamp is SOURCE_DATE_EPOCH (the reproducible-builds convention) or the epoch.
  if (is_exr(ext)) spec.datetime = reproducible_datetime();
  spec.unassociated_alpha = alpha >= 0 && !is_exr(ext);  // our pixels are straight
  if (is_png(ext)) {
    spec.png_level = opt.compression >= 0 ? std::min(opt.compression, 9) : kDefaultPngLevel;
    // OIIO's png:filter flags for the default up filter.
    spec.png_filter = opt.png_filter >= 0 ? opt.png_filter : 32;
  }
  if ((is_exr(ext) || is_tiff(ext)) && opt.compression >= 0)
    spec.compression =
        opt.compression == 0 ? std::string("none") : "zip:" + std::to_string(std::min(opt.compression, 9));
  if (is_jpeg(ext)) spec.jpeg_quality = std::clamp(opt.quality, 1, 100);

  if (own_png && OC == C) {
    PngEncodeOptions po;
    po.bits = bits == Bits::U16 ? 16 : 8;
    po.level = opt.compression >= 0 ? std::min(opt.compression, 9) : kDefaultPngLevel;
    const int filter = opt.png_filter >= 0 ? opt.png_filter : kDefaultPngFilter;
    if (filter != 0 && filter != 1 && filter != 2 && filter != 4)
      throw std::invalid_argument("PNG filter must be 0 (none), 1 (sub), 2 (up) or 4 (paeth)");
    po.filter = PngFilter(filter);
    po.srgb = encode;
    const fs::path dest(path);
    if (!dest.parent_path().empty()) fs::create_directories(dest.parent_path());
    AtomicFile file(dest);
    try {
      write_png_bytes(*encode_png_shared(src, po, threads), file.temp_path());
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("cannot write '" + path + "': " + e.what());
    }
    file.commit();
    return {dest.string(), uint64_t(fs::file_size(dest)), mtime_ns(dest)};
  }

  // Convert to the file's representation.
  const size_t n = size_t(src.width) * size_t(src.height);
  const bool premultiply = is_exr(ext) && role == ImageRole::Color && alpha >= 0;
  const size_t sample_bytes = bits == Bits::U8 ? 1 : bits == Bits::U16 ? 2 : sizeof(float);
  std::vector<unsigned char> buf(n * size_t(OC) * sample_bytes);
  parallel_ranges(0, int64_t(n), threads, 1 << 15, [&](int64_t a, int64_t e) {
    for (size_t i = size_t(a); i < size_t(e); ++i) {
      const float* p = src.pixels.data() + i * size_t(C);
      for (int c = 0; c < OC; ++c) {
        const bool colour = encode && c != alpha;
        const size_t o = i * size_t(OC) + size_t(c);
        if (bits == Bits::U8)
          buf[o] = colour ? linear_to_srgb8(p[c]) : quantize8(p[c]);
        else if (bits == Bits::U16)
          reinterpret_cast<uint16_t*>(buf.data())[o] = colour ? linear_to_srgb16(p[c]) : quantize16(p[c]);
        else
          reinterpret_cast<float*>(buf.data())[o] = premultiply && c != alpha ? p[c] * p[alpha] : p[c];
      }
    }
  });

  const fs::path dest(path);
  if (!dest.parent_path().empty()) fs::create_directories(dest.parent_path());
  AtomicFile file(dest);
  try {
    if (module)
      module->write(path, file.temp_path(), spec, buf.data());
    else
      write_exr(file.temp_path(), spec, reinterpret_cast<const float*>(buf.data()), threads);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot write '" + path + "': " + e.what());
  }
  file.commit();
  return {dest.string(), uint64_t(fs::file_size(dest)), mtime_ns(dest)};
}

std::vector<WrittenFile> write_image_file(const Image& image, const std::string& path,
                                          const WriteOptions& opt, int threads) {
  if (image.tiles.empty()) throw std::invalid_argument("image has no tiles");
  std::vector<WrittenFile> files;
  const size_t at = path.find("<UDIM>");
  if (at == std::string::npos) {
    files.push_back(write_buffer(image.tiles.front().buffer, image.role, path, opt, threads));
    return files;
  }
  for (const ImageTile& t : image.tiles) {
    std::string p = path;
    p.replace(at, 6, std::to_string(t.udim));
    files.push_back(write_buffer(t.buffer, image.role, p, opt, threads));
  }
  return files;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
