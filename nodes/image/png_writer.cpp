#include "image/png_writer.h"

#include <zlib.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <vector>

#include "image/parallel.h"
#include "image/srgb.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

constexpr int kBandRows = 256;

void put32(std::vector<uint8_t>& o, uint32_t v) {
  o.push_back(uint8_t(v >> 24));
  o.push_back(uint8_t(v >> 16));
  o.push_back(uint8_t(v >> 8));
  o.push_back(uint8_t(v));
}

// A chunk: length, type, data, CRC of type + data.
void chunk(std::string& out, const char* type, const uint8_t* data, size_t n) {
  std::vector<uint8_t> head;
  put32(head, uint32_t(n));
  head.insert(head.end(), type, type + 4);
  uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(type), 4);
  // zlib answers 0 for a null buffer whatever the running CRC, so an empty chunk (IEND) must not call it.
  if (n) crc = crc32_z(crc, data, n);
  std::vector<uint8_t> tail;
  put32(tail, uint32_t(crc));
  out.append(reinterpret_cast<const char*>(head.data()), head.size());
  if (n) out.append(reinterpret_cast<const char*>(data), n);
  out.append(reinterpret_cast<const char*>(tail.data()), tail.size());
}

inline uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return uint8_t(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

int zlib_strategy(PngStrategy s) {
  switch (s) {
    case PngStrategy::Rle:
      return Z_RLE;
    case PngStrategy::Huffman:
      return Z_HUFFMAN_ONLY;
    case PngStrategy::Default:
      break;
  }
  return Z_DEFAULT_STRATEGY;
}

struct Band {
  std::vector<uint8_t> z;  // raw deflate data
  uLong adler = 1;
  size_t raw_len = 0;
};

}  // namespace

std::string encode_png(const ImageBuffer& src, const PngEncodeOptions& o, int threads) {
  const int W = src.width, H = src.height, C = src.channels;
  if (W <= 0 || H <= 0) throw std::invalid_argument("image is empty");
  if (C < 1 || C > 4)
    throw std::invalid_argument("PNG holds 1 to 4 channels, image has " + std::to_string(C));
  if (o.bits != 8 && o.bits != 16) throw std::invalid_argument("PNG bits must be 8 or 16");
  const int bytes = o.bits / 8, bpp = C * bytes;
  const size_t stride = size_t(W) * size_t(bpp);
  const int nbands = (H + kBandRows - 1) / kBandRows;
  std::vector<Band> bands(static_cast<size_t>(nbands));

  // Quantize, filter and deflate each band.
  parallel_ranges(0, nbands, threads, 1, [&](int64_t b0, int64_t b1) {
    std::vector<uint8_t> prev(stride), cur(stride), line(stride + 1);
    for (int64_t b = b0; b < b1; ++b) {
      const int y0 = int(b) * kBandRows, y1 = std::min(H, y0 + kBandRows);
      Band& band = bands[size_t(b)];
      z_stream zs{};
      if (deflateInit2(&zs, o.level, Z_DEFLATED, -15, 8, zlib_strategy(o.strategy)) != Z_OK)
        throw std::runtime_error("deflateInit2 failed");
      band.z.resize(deflateBound(&zs, uLong(size_t(y1 - y0) * (stride + 1))) + 64);
      zs.next_out = band.z.data();
      zs.avail_out = uInt(band.z.size());
      std::vector<uint16_t> wide(bytes == 2 ? size_t(W) * size_t(C) : 0);
      auto quantize_row = [&](int y, std::vector<uint8_t>& out) {
        const float* p = src.pixels.data() + size_t(y) * size_t(W) * size_t(C);
        if (bytes == 1) {
          quantize_row8(p, out.data(), size_t(W), C, o.srgb);
          return;
        }
        quantize_row16(p, wide.data(), size_t(W), C, o.srgb);
        for (size_t i = 0; i < wide.size(); ++i) {
          out[2 * i] = uint8_t(wide[i] >> 8);
          out[2 * i + 1] = uint8_t(wide[i]);
        }
      };
      // The row above the band (filters look one row up); zeros above the image.
      if (y0 > 0)
        quantize_row(y0 - 1, prev);
      else
        std::fill(prev.begin(), prev.end(), 0);
      for (int y = y0; y < y1; ++y) {
        quantize_row(y, cur);
        line[0] = uint8_t(o.filter);
        uint8_t* f = line.data() + 1;
        switch (o.filter) {
          case PngFilter::None:
            std::copy(cur.begin(), cur.end(), f);
            break;
          case PngFilter::Sub:
            for (size_t i = 0; i < stride; ++i)
              f[i] = uint8_t(cur[i] - (i >= size_t(bpp) ? cur[i - size_t(bpp)] : 0));
            break;
          case PngFilter::Up:
            for (size_t i = 0; i < stride; ++i) f[i] = uint8_t(cur[i] - prev[i]);
            break;
          case PngFilter::Paeth:
            for (size_t i = 0; i < stride; ++i) {
              const int a = i >= size_t(bpp) ? cur[i - size_t(bpp)] : 0,
                        c = i >= size_t(bpp) ? prev[i - size_t(bpp)] : 0;
              f[i] = uint8_t(cur[i] - paeth(a, prev[i], c));
            }
            break;
        }
        band.adler = adler32_z(band.adler, line.data(), line.size());
        band.raw_len += line.size();
        zs.next_in = line.data();
        zs.avail_in = uInt(line.size());
        const int flush = y + 1 < y1 ? Z_NO_FLUSH : (b + 1 < nbands ? Z_SYNC_FLUSH : Z_FINISH);
        const int rc = deflate(&zs, flush);
        if (rc == Z_STREAM_ERROR || zs.avail_in != 0) throw std::runtime_error("deflate failed");
        std::swap(prev, cur);
      }
      // Shrink only (erase, not resize: GCC 12 warns about resize's fill path under ASan).
      band.z.erase(band.z.end() - std::ptrdiff_t(zs.avail_out), band.z.end());
      deflateEnd(&zs);
    }
  });

  size_t total = 8 + 25 + (o.srgb ? 13 : 0) + 12 + 6;
  for (const Band& band : bands) total += band.z.size() + 12;
  std::string out;
  out.reserve(total);
  static const char sig[8] = {char(0x89), 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  out.append(sig, 8);
  std::vector<uint8_t> ihdr;
  put32(ihdr, uint32_t(W));
  put32(ihdr, uint32_t(H));
  static const uint8_t colour_type[5] = {0, 0, 4, 2, 6};
  ihdr.insert(ihdr.end(), {uint8_t(o.bits), colour_type[C], 0, 0, 0});
  chunk(out, "IHDR", ihdr.data(), ihdr.size());
  if (o.srgb) {
    const uint8_t intent = 0;  // perceptual
    chunk(out, "sRGB", &intent, 1);
  }
  // zlib header: deflate with a 32K window; FLEVEL from the level; check bits make it a multiple of 31.
  const int flevel = o.level <= 1 ? 0 : o.level <= 5 ? 1 : o.level == 6 ? 2 : 3;
  uint8_t cmf = 0x78, flg = uint8_t(flevel << 6);
  flg = uint8_t(flg + (31 - (cmf * 256 + flg) % 31) % 31);
  uLong adler = 1;
  for (int b = 0; b < nbands; ++b) {
    Band& band = bands[size_t(b)];
    adler = b == 0 ? band.adler : adler32_combine(adler, band.adler, z_off_t(band.raw_len));
    std::vector<uint8_t>& d = band.z;
    if (b == 0) d.insert(d.begin(), {cmf, flg});
    if (b + 1 == nbands) put32(d, uint32_t(adler));
    chunk(out, "IDAT", d.data(), d.size());
    std::vector<uint8_t>().swap(d);
  }
  chunk(out, "IEND", nullptr, 0);
  return out;
}

void write_png(const ImageBuffer& src, const std::string& path, const PngEncodeOptions& o, int threads) {
  write_png_bytes(encode_png(src, o, threads), path);
}

void write_png_bytes(const std::string& bytes, const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f) throw std::runtime_error("cannot open '" + path + "' for writing");
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size() || std::fflush(f.get()) != 0)
    throw std::runtime_error("write failed");
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
