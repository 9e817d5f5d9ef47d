#include "export/png_bytes.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

// The encoder writes to a path; a private temporary file keeps it the one PNG encoder in the project.
std::string png_bytes(const ImageBuffer& src, const imaging::PngEncodeOptions& options) {
  std::string templ = (std::filesystem::temp_directory_path() / "texgraph-png-XXXXXX").string();
  const int fd = mkstemp(templ.data());
  if (fd < 0) throw std::runtime_error("cannot create a temporary file for a PNG texture");
  close(fd);
  struct Remove {
    std::string path;
    ~Remove() { std::remove(path.c_str()); }
  } remove{templ};
  imaging::write_png(src, templ, options);
  std::ifstream in(templ, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw std::runtime_error("cannot read back the PNG texture");
  return bytes.str();
}

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
