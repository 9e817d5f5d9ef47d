# Node types, one family per folder. A family's CMakeLists.txt calls texgraph_node_family() with its
# sources; adding a node type is one new .cpp there plus its line in that list.
function(texgraph_node_family name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_library(texgraph_nodes_${name} OBJECT ${F_SOURCES})
  target_link_libraries(texgraph_nodes_${name} PUBLIC texgraph_framework texgraph_domain ${F_LIBS})
  target_include_directories(texgraph_nodes_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/nodes>)
  target_compile_options(texgraph_nodes_${name} PRIVATE ${TEXGRAPH_WARNINGS})
  set_target_properties(texgraph_nodes_${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  set_property(GLOBAL APPEND PROPERTY TEXGRAPH_NODE_FAMILIES texgraph_nodes_${name})
endfunction()

foreach(family util scene proximity image analysis export)
  add_subdirectory(${family})
endforeach()

# The runtime library: framework, domain types and every node family.
get_property(families GLOBAL PROPERTY TEXGRAPH_NODE_FAMILIES)
add_library(texgraph SHARED)
add_library(texgraph::texgraph ALIAS texgraph)
target_link_libraries(texgraph PUBLIC texgraph_framework texgraph_domain ${families})
set_target_properties(texgraph PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# Only texgraph's own symbols are exported: what texgraph/export.h marks (every object is compiled with
# hidden visibility), filtered again by the version script (tests/api checks the list:
# api_exported_symbols).
target_link_options(texgraph PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/libtexgraph.map")
set_property(TARGET texgraph APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/libtexgraph.map)
