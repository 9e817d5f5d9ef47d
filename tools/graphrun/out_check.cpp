#include "out_check.h"

#include <unistd.h>

namespace graphrun {

std::string out_dir_problem(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec).lexically_normal();
  while (!p.empty() && !fs::exists(p, ec)) {
    if (p == p.parent_path()) break;
    p = p.parent_path();
  }
  if (!fs::is_directory(p, ec)) return "'" + p.string() + "' is a file, not a folder";
  if (::access(p.c_str(), W_OK | X_OK) != 0) return "cannot write in '" + p.string() + "'";
  return "";
}

}  // namespace graphrun
