add_library(texgraph_framework OBJECT
  src/hash.cpp
  src/value.cpp
  src/image.cpp
  src/contacts.cpp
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
