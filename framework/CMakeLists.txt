add_library(texgraph_framework OBJECT
  src/hash.cpp
  src/value.cpp
  src/image.cpp
  src/huge_page_allocator.cpp
  src/node.cpp
  src/node_values.cpp
  src/output_file.cpp
  src/registry.cpp
  src/graph_loader.cpp
  src/graph_resolve.cpp
  src/resolve_params.cpp
  src/resolve_inputs.cpp
  src/topological_order.cpp
  src/param_check.cpp
  src/errors.cpp
  src/cache.cpp
  src/cache_key.cpp
  src/evaluator.cpp
  src/eval_nodes.cpp
  src/eval_keys.cpp
  src/eval_plan.cpp
  src/eval_load.cpp
  src/eval_schedule.cpp
  src/eval_dry_run.cpp
  src/eval_result.cpp
  src/node_compute.cpp
  src/warning_list.cpp
  src/atomic_file.cpp
  src/resources.cpp
  src/log.cpp
  src/version.cpp
  src/json_value.cpp
  src/param_value.cpp
  src/part_set.cpp
  src/port_checks.cpp
  src/evaluate_async.cpp
  src/in_flight.cpp
  src/graph_builder.cpp
)
# include/ holds the installed headers, internal/ those that texgraph's own code (nodes, tools, tests)
# shares but hosts never see (cache.h, hash.h, atomic_file.h, ...), under the same texgraph/ prefix.
target_include_directories(texgraph_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Hidden by default: only what texgraph/export.h marks leaves libtexgraph.
set_target_properties(texgraph_framework PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(texgraph_framework PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# texgraph/version.h: the version macros (installed with the public headers).
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in ${PROJECT_BINARY_DIR}/include/texgraph/version.h @ONLY)

# The build id (version + a hash of every source of the library) is the built-in node types' identity in
# cache keys: a rebuilt library with changed sources never reads values an older one cached on disk.
file(GLOB_RECURSE _texgraph_id_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/framework/src/*.cpp ${PROJECT_SOURCE_DIR}/framework/src/*.h
  ${PROJECT_SOURCE_DIR}/framework/include/*.h ${PROJECT_SOURCE_DIR}/framework/internal/*.h
  ${PROJECT_SOURCE_DIR}/domain/*.cpp ${PROJECT_SOURCE_DIR}/domain/*.h
  ${PROJECT_SOURCE_DIR}/nodes/*.cpp ${PROJECT_SOURCE_DIR}/nodes/*.h)
string(REPLACE ";" "\n" _texgraph_id_list "${_texgraph_id_sources}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/build_id_sources.txt CONTENT "${_texgraph_id_list}\n")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/build_id.h
  COMMAND ${CMAKE_COMMAND} -DSOURCES_FILE=${CMAKE_CURRENT_BINARY_DIR}/build_id_sources.txt
    -DROOT=${PROJECT_SOURCE_DIR} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/build_id.h
    -P ${PROJECT_SOURCE_DIR}/cmake/TexgraphBuildId.cmake
  DEPENDS ${_texgraph_id_sources} ${PROJECT_SOURCE_DIR}/cmake/TexgraphBuildId.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/build_id_sources.txt
  COMMENT "texgraph build id")
target_sources(texgraph_framework PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/build_id.h)
target_link_libraries(texgraph_framework PUBLIC nlohmann_json::nlohmann_json glm::glm
  PRIVATE TBB::tbb spdlog::spdlog fmt::fmt Threads::Threads)
target_compile_options(texgraph_framework PRIVATE ${TEXGRAPH_WARNINGS})
target_compile_definitions(texgraph_framework PRIVATE TEXGRAPH_VERSION="${PROJECT_VERSION}")
# The library finds shipped graphs in <its folder>/../share/texgraph/graphs (or one level further up),
# never in a source tree: the build tree gets that layout too, pointing at the sources' graphs.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/texgraph)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/graphs ${PROJECT_BINARY_DIR}/share/texgraph/graphs SYMBOLIC)
