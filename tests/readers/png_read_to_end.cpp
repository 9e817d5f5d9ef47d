// Reads each PNG named on the command line with libpng, every row and then png_read_end, so the chunks
// after the image data (IEND and its CRC) are checked too; CRC errors are fatal, not warnings.
// Prints "ok: FILE WxH, B-bit, C channels" or "FAILED: FILE: libpng's message"; exits 1 if any failed.
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace {

struct Failure {
  std::string message;
};

void on_error(png_structp png, png_const_charp message) {
  static_cast<Failure*>(png_get_error_ptr(png))->message = message;
  png_longjmp(png, 1);
}

void on_warning(png_structp png, png_const_charp message) {
  // A warning is a defect too: a reader less forgiving than libpng may reject the file.
  static_cast<Failure*>(png_get_error_ptr(png))->message = std::string("warning: ") + message;
}

struct Decoded {
  png_uint_32 width = 0, height = 0;
  int depth = 0, channels = 0;
  std::vector<png_byte> row;
};

// Everything between setjmp and a possible longjmp writes through `out`, whose own value never changes,
// so no local is left indeterminate by the jump (and no C++ object is constructed in between).
void decode(png_structp png, png_infop info, png_infop end_info, FILE* file, Decoded* out) {
  if (setjmp(png_jmpbuf(png)) != 0) return;
  // Critical and ancillary chunks alike: a bad CRC is an error, never silently ignored.
  png_set_crc_action(png, PNG_CRC_ERROR_QUIT, PNG_CRC_ERROR_QUIT);
  png_init_io(png, file);
  png_read_info(png, info);
  out->width = png_get_image_width(png, info);
  out->height = png_get_image_height(png, info);
  out->depth = png_get_bit_depth(png, info);
  out->channels = png_get_channels(png, info);
  const int passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (out->row.size() < png_get_rowbytes(png, info)) return;  // the caller sized it from the header
  for (int pass = 0; pass < passes; ++pass)
    for (png_uint_32 y = 0; y < out->height; ++y) png_read_row(png, out->row.data(), nullptr);
  png_read_end(png, end_info);
}

bool read_to_end(const char* path) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path, "rb"), &std::fclose);
  if (!file) {
    std::printf("FAILED: %s: cannot open\n", path);
    return false;
  }
  // The row buffer must exist before decoding starts: read the header once to size it.
  Decoded d;
  {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png_create_info_struct(png);
    if (setjmp(png_jmpbuf(png)) == 0) {
      png_init_io(png, file.get());
      png_read_info(png, info);
      png_set_interlace_handling(png);
      png_read_update_info(png, info);
      d.row.resize(png_get_rowbytes(png, info));
    }
    png_destroy_read_struct(&png, &info, nullptr);
    std::rewind(file.get());
  }
  Failure failure;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &failure, on_error, on_warning);
  png_infop info = png_create_info_struct(png);
  png_infop end_info = png_create_info_struct(png);
  decode(png, info, end_info, file.get(), &d);
  png_destroy_read_struct(&png, &info, &end_info);
  if (failure.message.empty() && d.row.empty()) failure.message = "header could not be read";
  if (!failure.message.empty()) {
    std::printf("FAILED: %s: %s\n", path, failure.message.c_str());
    return false;
  }
  // Nothing may follow IEND.
  if (std::fgetc(file.get()) != EOF) {
    std::printf("FAILED: %s: bytes after IEND\n", path);
    return false;
  }
  std::printf("ok: %s %ux%u, %d-bit, %d channels\n", path, unsigned(d.width), unsigned(d.height), d.depth,
              d.channels);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  int failed = 0;
  for (int i = 1; i < argc; ++i) failed += !read_to_end(argv[i]);
  return failed ? 1 : 0;
}
