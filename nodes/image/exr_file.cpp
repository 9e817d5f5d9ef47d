#include "image/exr_file.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>

#include <algorithm>
#include <stdexcept>
#include <thread>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

// "none", "zip:N" or empty -> compression and zip level (OpenImageIO's default is zip at level 4).
void set_compression(Imf::Header& header, const std::string& c) {
  if (c == "none") {
    header.compression() = Imf::NO_COMPRESSION;
    return;
  }
  int level = 4;
  if (c.rfind("zip:", 0) == 0) {
    const int q = std::atoi(c.c_str() + 4);
    if (q >= 1 && q <= 9) level = q;
  } else if (!c.empty() && c != "zip") {
    throw std::invalid_argument("EXR compression '" + c + "' is not none or zip:N");
  }
  header.compression() = Imf::ZIP_COMPRESSION;
  header.zipCompressionLevel() = level;
}

}  // namespace

void write_exr(const std::string& path, const oiio::FileWrite& w, const float* pixels, int threads) {
  const int C = int(w.channel_names.size());
  if (w.width <= 0 || w.height <= 0 || C <= 0) throw std::invalid_argument("image is empty");
  const Imf::PixelType type = w.sample == oiio::Sample::Float ? Imf::FLOAT : Imf::HALF;
  const Imath::Box2i window(Imath::V2i(0, 0), Imath::V2i(w.width - 1, w.height - 1));
  Imf::Header header(window, window);
  for (const std::string& name : w.channel_names)
    header.channels().insert(name, Imf::Channel(type, 1, 1, false));
  set_compression(header, w.compression);
  header.lineOrder() = Imf::INCREASING_Y;
  if (!w.datetime.empty()) header.insert("capDate", Imf::StringAttribute(w.datetime));
  const int nthreads = threads > 0 ? threads : int(std::max(1u, std::thread::hardware_concurrency()));
  try {
    Imf::OutputFile file(path.c_str(), header, nthreads);
    // OpenEXR converts types when reading only: half channels are given half samples (rounded to
    // nearest, as OpenImageIO converts).
    std::vector<half> halves;
    char* base = reinterpret_cast<char*>(const_cast<float*>(pixels));
    size_t bytes = sizeof(float);
    if (type == Imf::HALF) {
      halves.resize(size_t(w.width) * size_t(w.height) * size_t(C));
      for (size_t i = 0; i < halves.size(); ++i) halves[i] = half(pixels[i]);
      base = reinterpret_cast<char*>(halves.data());
      bytes = sizeof(half);
    }
    Imf::FrameBuffer fb;
    const size_t xs = bytes * size_t(C), ys = xs * size_t(w.width);
    for (int c = 0; c < C; ++c)
      fb.insert(w.channel_names[size_t(c)], Imf::Slice(type, base + size_t(c) * bytes, xs, ys));
    file.setFrameBuffer(fb);
    file.writePixels(w.height);
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what());
  }
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
