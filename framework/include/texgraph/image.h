#pragma once
// The image value: one or more UDIM tiles of float pixels, interleaved, row 0 at the top.
// Colour images hold linear-light values (converted from/to sRGB at read/write); data images
// (counts, density, height, normals) hold their numbers as they are.
#include <cstdint>
#include <string>
#include <vector>

#include "texgraph/huge_page_allocator.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

struct ImageBuffer {
  int width = 0, height = 0, channels = 0;
  HugePageVector<float>
      pixels;  // width * height * channels, row-major, row 0 = top (huge pages: see the allocator)

  ImageBuffer() = default;
  ImageBuffer(int w, int h, int c, float fill = 0.f)
      : width(w), height(h), channels(c), pixels(size_t(w) * size_t(h) * size_t(c), fill) {}
  size_t index(int x, int y, int c = 0) const {
    return (size_t(y) * size_t(width) + size_t(x)) * size_t(channels) + size_t(c);
  }
  float& at(int x, int y, int c = 0) { return pixels[index(x, y, c)]; }
  float at(int x, int y, int c = 0) const { return pixels[index(x, y, c)]; }
  bool same_shape(const ImageBuffer& o) const {
    return width == o.width && height == o.height && channels == o.channels;
  }
};

enum class ImageRole : uint8_t { Data = 0, Color = 1 };

struct ImageTile {
  int udim = 1001;  // 1001 + u_tile + 10 * v_tile
  ImageBuffer buffer;
};

class Image final : public Value {
 public:
  std::vector<ImageTile> tiles;  // sorted by udim; usually exactly one (1001)
  ImageRole role = ImageRole::Data;

  Image() = default;
  Image(ImageBuffer b, ImageRole r) : role(r) { tiles.push_back({1001, std::move(b)}); }

  const ImageBuffer& first() const { return tiles.at(0).buffer; }
  ImageBuffer& first() { return tiles.at(0).buffer; }

  std::string type_name() const override { return "image"; }
  size_t byte_size() const override;
  bool serialize(std::ostream& out) const override;
  std::string summary() const override;
  static ValuePtr read(std::istream& in);
};

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
