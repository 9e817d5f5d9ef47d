add_library(texgraph_framework OBJECT
  src/hash.cpp
  src/value.cpp
  src/image.cpp
  src/contacts.cpp
  src/huge_page_allocator.cpp
  src/node.cpp
  src/registry.cpp
  src/graph_loader.cpp
  src/validate.cpp
  src/diagnostics.cpp
  src/cache.cpp
  src/evaluator.cpp
  src/warning_list.cpp
  src/atomic_file.cpp
  src/resources.cpp
  src/session.cpp
  src/version.cpp
  src/json_value.cpp
  src/part_set.cpp
)
target_include_directories(texgraph_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(texgraph_framework PUBLIC nlohmann_json::nlohmann_json glm::glm
  PRIVATE TBB::tbb spdlog::spdlog fmt::fmt Threads::Threads)
target_compile_options(texgraph_framework PRIVATE ${TEXGRAPH_WARNINGS})
target_compile_definitions(texgraph_framework PRIVATE
  TEXGRAPH_VERSION="${PROJECT_VERSION}"
  TEXGRAPH_SOURCE_GRAPHS_DIR="${PROJECT_SOURCE_DIR}/graphs")
