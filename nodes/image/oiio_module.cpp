#include "image/oiio_module.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

namespace fs = std::filesystem;

std::atomic<const oiio::Api*> g_api{nullptr};

std::vector<std::string> candidates() {
  std::vector<std::string> paths;
  if (const char* e = std::getenv("TEXGRAPH_OIIO_MODULE"); e && *e) paths.push_back(e);
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&oiio_module_loaded), &info) && info.dli_fname && *info.dli_fname) {
    std::error_code ec;
    const fs::path self = fs::canonical(info.dli_fname, ec);
    if (!ec) paths.push_back((self.parent_path() / "texgraph" / TEXGRAPH_OIIO_MODULE_NAME).string());
  }
  paths.push_back(TEXGRAPH_OIIO_MODULE_BUILD_PATH);
  return paths;
}

const oiio::Api* load(const std::string& purpose) {
  std::string tried;
  for (const std::string& path : candidates()) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      tried += (tried.empty() ? "" : ", ") + path + " (absent)";
      continue;
    }
    // Never closed: OpenImageIO keeps threads and caches for the life of the process.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = dlerror();
      tried += (tried.empty() ? "" : ", ") + path + " (" + (why ? why : "cannot load") + ")";
      continue;
    }
    auto entry = reinterpret_cast<const oiio::Api* (*)()>(dlsym(handle, "texgraph_oiio_api"));
    const oiio::Api* api = entry ? entry() : nullptr;
    if (!api || api->version != oiio::kApiVersion) {
      tried += (tried.empty() ? "" : ", ") + path + " (another texgraph version's module)";
      continue;
    }
    return api;
  }
  throw std::runtime_error(purpose + " needs OpenImageIO, through texgraph's module " +
                           TEXGRAPH_OIIO_MODULE_NAME + ", which did not load: " + tried);
}

}  // namespace

const oiio::Api& oiio_module(const std::string& purpose) {
  if (const oiio::Api* api = g_api.load(std::memory_order_acquire)) return *api;
  static std::mutex m;
  std::lock_guard lock(m);
  if (const oiio::Api* api = g_api.load(std::memory_order_relaxed)) return *api;
  const oiio::Api* api = load(purpose);
  g_api.store(api, std::memory_order_release);
  return *api;
}

bool oiio_module_loaded() { return g_api.load(std::memory_order_acquire) != nullptr; }

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
