#pragma once
// What libtexgraph exports, and under which name. The library is built with hidden visibility
// (-fvisibility=hidden -fvisibility-inlines-hidden): a symbol leaves it only when declared in a public
// header (between TEXGRAPH_BEGIN_PUBLIC_NAMESPACE and TEXGRAPH_END_PUBLIC_NAMESPACE) or marked
// TEXGRAPH_API. Everything is inside the inline namespace texgraph::v0: code says texgraph::Graph, the
// linker sees texgraph::v0::Graph, so a library with an incompatible ABI (v1, with a new soname) can sit
// in the same process as this one without their symbols binding to each other. See docs/embedding.md.
#if defined(__GNUC__)
#define TEXGRAPH_API __attribute__((visibility("default")))
#define TEXGRAPH_VISIBILITY_PUSH _Pragma("GCC visibility push(default)")
#define TEXGRAPH_VISIBILITY_POP _Pragma("GCC visibility pop")
#else
#define TEXGRAPH_API
#define TEXGRAPH_VISIBILITY_PUSH
#define TEXGRAPH_VISIBILITY_POP
#endif

// The ABI's version: the inline namespace's name and the library's soname (libtexgraph.so.0).
#define TEXGRAPH_ABI_VERSION 0

// Opens namespace texgraph (inline namespace v0) in the library's sources and internal headers.
#define TEXGRAPH_BEGIN_NAMESPACE \
  namespace texgraph {           \
  inline namespace v0 {
#define TEXGRAPH_END_NAMESPACE \
  }                            \
  }

// The same in the installed headers: what they declare is the exported API.
#define TEXGRAPH_BEGIN_PUBLIC_NAMESPACE TEXGRAPH_BEGIN_NAMESPACE TEXGRAPH_VISIBILITY_PUSH
#define TEXGRAPH_END_PUBLIC_NAMESPACE TEXGRAPH_VISIBILITY_POP TEXGRAPH_END_NAMESPACE
