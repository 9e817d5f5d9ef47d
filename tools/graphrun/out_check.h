#pragma once
// --out is checked before anything is computed: a path through a file, or a folder that cannot be
// written, would otherwise fail only after the whole graph ran.
#include <filesystem>
#include <string>

namespace graphrun {

// Why `dir` cannot be the output folder ("" when it can): the nearest existing ancestor must be a
// writable folder. Creates nothing.
std::string out_dir_problem(const std::filesystem::path& dir);

}  // namespace graphrun
