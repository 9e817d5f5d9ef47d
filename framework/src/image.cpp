#include "texgraph/image.h"

#include <fmt/format.h>

#include <istream>
#include <ostream>
#include <stdexcept>

TEXGRAPH_BEGIN_NAMESPACE

size_t Image::byte_size() const {
  size_t n = sizeof(Image);
  for (auto& t : tiles) n += t.buffer.pixels.size() * sizeof(float);
  return n;
}

bool Image::serialize(std::ostream& out) const {
  io::write_u64(out, uint64_t(role));
  io::write_u64(out, tiles.size());
  for (auto& t : tiles) {
    io::write_u64(out, uint64_t(t.udim));
    io::write_u64(out, uint64_t(t.buffer.width));
    io::write_u64(out, uint64_t(t.buffer.height));
    io::write_u64(out, uint64_t(t.buffer.channels));
    io::write_pod_vector(out, t.buffer.pixels);
  }
  return true;
}

ValuePtr Image::read(std::istream& in) {
  auto img = std::make_shared<Image>();
  uint64_t role = io::read_u64(in);
  if (role > 1) throw std::runtime_error("bad image role");
  img->role = ImageRole(role);
  uint64_t n = io::read_u64(in);
  if (n > 10000) throw std::runtime_error("implausible tile count");
  for (uint64_t i = 0; i < n; ++i) {
    ImageTile t;
    t.udim = int(io::read_u64(in));
    t.buffer.width = int(io::read_u64(in));
    t.buffer.height = int(io::read_u64(in));
    t.buffer.channels = int(io::read_u64(in));
    io::read_pod_vector(in, t.buffer.pixels);
    if (t.buffer.pixels.size() != size_t(t.buffer.width) * t.buffer.height * t.buffer.channels)
      throw std::runtime_error("image size does not match its pixel count");
    img->tiles.push_back(std::move(t));
  }
  return img;
}

std::string Image::summary() const {
  if (tiles.empty()) return "empty image";
  auto& b = tiles[0].buffer;
  std::string s =
      fmt::format("{}x{}x{} {}", b.width, b.height, b.channels, role == ImageRole::Color ? "color" : "data");
  if (tiles.size() > 1) s += fmt::format(", {} UDIM tiles", tiles.size());
  return s;
}

TEXGRAPH_REGISTER_VALUE("image", &Image::read);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
