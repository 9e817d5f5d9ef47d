# Domain value types: what the node families hand each other and the API hands embedding apps
# (contacts, UV layouts, sampled animation, meshes, lengths with units). Above the framework, which
# knows only generic values, images and params; below every node family. Headers: texgraph/domain/*.h.
add_library(texgraph_domain OBJECT
  src/contacts.cpp
  src/uv_layout.cpp
)
target_include_directories(texgraph_domain PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(texgraph_domain PUBLIC texgraph_framework PRIVATE TBB::tbb fmt::fmt)
target_compile_options(texgraph_domain PRIVATE ${TEXGRAPH_WARNINGS})
