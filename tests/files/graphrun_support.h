#pragma once
// Running the graphrun binary the way a user does, and reading what it wrote with OpenImageIO.
#include <OpenImageIO/imageio.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scene_files.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace files {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

// `graphrun ARGS` run from `cwd` through the shell, so a bare graph name is looked up as in a user's
// terminal (the working folder first, then the shipped graphs).
inline CommandResult run_graphrun(const fs::path& cwd, const std::string& args) {
  const fs::path log = cwd / "graphrun.log";
  const std::string cmd = "cd '" + cwd.string() + "' && '" + std::string(TEXGRAPH_GRAPHRUN) + "' " + args +
                          " > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = "$ " + cmd + "\n" + ss.str();
  return r;
}

struct Picture {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // row 0 = top, as OIIO reads scanlines
  float at(int x, int y, int c = 0) const {
    return pixels[(size_t(y) * size_t(width) + size_t(x)) * size_t(channels) + size_t(c)];
  }
};

// The file's values as stored: EXR floats as they are, 8-bit PNG as code / 255 (no colour conversion).
inline Picture read_picture(const fs::path& p) {
  Picture pic;
  auto in = OIIO::ImageInput::open(p.string());
  if (!in) return pic;
  const OIIO::ImageSpec& spec = in->spec();
  pic.width = spec.width, pic.height = spec.height, pic.channels = spec.nchannels;
  pic.pixels.resize(size_t(pic.width) * size_t(pic.height) * size_t(pic.channels));
  if (!in->read_image(0, 0, 0, pic.channels, OIIO::TypeDesc::FLOAT, pic.pixels.data())) pic = Picture{};
  in->close();
  return pic;
}

// An 8-bit RGB PNG from codes (row 0 = top).
inline bool write_png(const fs::path& p, int w, int h, const std::vector<uint8_t>& rgb) {
  auto out = OIIO::ImageOutput::create(p.string());
  if (!out) return false;
  OIIO::ImageSpec spec(w, h, 3, OIIO::TypeDesc::UINT8);
  if (!out->open(p.string(), spec)) return false;
  const bool ok = out->write_image(OIIO::TypeDesc::UINT8, rgb.data());
  return out->close() && ok;
}

inline const std::vector<std::string>& default_graph_outputs() {
  static const std::vector<std::string> files = {"counts.exr", "density.exr", "heatmap.png", "overlay.png",
                                                 "albedo.png", "height.png",  "normal.png"};
  return files;
}

// Lit texels of a one-channel map: their bounding box and how many.
struct LitBox {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  size_t count = 0;
  double total = 0;
};
inline LitBox lit_box(const Picture& p) {
  LitBox b;
  for (int y = 0; y < p.height; ++y)
    for (int x = 0; x < p.width; ++x) {
      const float v = p.at(x, y);
      if (v == 0.f) continue;
      b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
      ++b.count;
      b.total += double(v);
    }
  return b;
}

}  // namespace files
TEXGRAPH_END_NAMESPACE  // namespace texgraph
