// AtomicFile without the fsync (a watch session): the file is still replaced whole, by a rename, and no
// temporary is left beside it.
#include "texgraph/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support.h"

namespace {

using namespace tgtest;

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, WithoutSyncStillReplacesTheWholeFile) {
  TempDir dir;
  const fs::path file = dir / "out.bin";
  texgraph::write_file_atomically(file, std::string(100000, 'a'));
  ASSERT_TRUE(texgraph::atomic_file_sync());
  texgraph::set_atomic_file_sync(false);
  const std::string second = std::string(300, 'b') + std::string(5, '\0') + "end";
  {
    texgraph::AtomicFile f(file);
    std::ofstream(f.temp_path(), std::ios::binary) << second;
    EXPECT_EQ(contents(file), std::string(100000, 'a'));  // until the commit, the old file as it was
    f.commit();
  }
  texgraph::set_atomic_file_sync(true);
  EXPECT_EQ(contents(file), second);
  size_t files = 0;
  for (auto& e : fs::directory_iterator(dir.path())) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
}

}  // namespace
