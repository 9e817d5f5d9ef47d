#pragma once
// Sources the runtime supplies itself instead of a file, named where an InputPath param takes a path:
// compiled-in resources ("builtin:NAME": scenes and textures) and scenes a host application registered
// ("host:NAME").
#include <string>
#include <string_view>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE

inline constexpr std::string_view kBuiltinPrefix = "builtin:";
inline constexpr std::string_view kHostSourcePrefix = "host:";

inline bool is_builtin(std::string_view source) { return source.starts_with(kBuiltinPrefix); }
// "builtin:robot" -> "robot".
inline std::string_view builtin_name(std::string_view source) { return source.substr(kBuiltinPrefix.size()); }
// "robot" -> "builtin:robot".
inline std::string builtin_source(std::string_view name) { return std::string(kBuiltinPrefix).append(name); }
inline bool is_host_source(std::string_view source) { return source.starts_with(kHostSourcePrefix); }
// "host:blender" -> "blender".
inline std::string_view host_name(std::string_view source) { return source.substr(kHostSourcePrefix.size()); }
// "blender" -> "host:blender".
inline std::string host_source(std::string_view name) { return std::string(kHostSourcePrefix).append(name); }
// Neither kind is a file: resolution leaves them as written and fingerprints nothing.
inline bool is_runtime_source(std::string_view source) {
  return is_builtin(source) || is_host_source(source);
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
