# The report page's files, compiled into graphrun (an installed graphrun needs no template folder).
set(_report_page index.html report.js report.css)
list(TRANSFORM _report_page PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/graphrun/report_page/)
string(REPLACE ";" "|" _report_page_arg "${_report_page}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/report_page.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report_page.cpp -DNAMESPACE=graphrun
          "-DFILES=${_report_page_arg}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  VERBATIM
  DEPENDS ${_report_page} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding the report page")

# @google/model-viewer (tools/install-report-deps.sh puts it under npm's global root). A report copies
# it from share/texgraph/report of an install, or from where it was found here for the build tree.
find_path(TEXGRAPH_MODEL_VIEWER_DIR model-viewer-umd.min.js
  PATHS /usr/local/lib/node_modules/@google/model-viewer/dist /usr/lib/node_modules/@google/model-viewer/dist
  NO_DEFAULT_PATH DOC "folder of @google/model-viewer's model-viewer-umd.min.js (for graphrun --report)")

add_library(graphrun_report STATIC graphrun/report.cpp graphrun/heat_legend.cpp graphrun/thumbnail.cpp graphrun/watch.cpp
  graphrun/load.cpp graphrun/shard.cpp graphrun/shard_plan.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_page.cpp)
target_link_libraries(graphrun_report PUBLIC texgraph PRIVATE fmt::fmt spdlog::spdlog)
target_include_directories(graphrun_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/graphrun)
target_compile_options(graphrun_report PRIVATE ${TEXGRAPH_WARNINGS})
if(TEXGRAPH_MODEL_VIEWER_DIR)
  target_compile_definitions(graphrun_report PRIVATE TEXGRAPH_MODEL_VIEWER_BUILD_DIR="${TEXGRAPH_MODEL_VIEWER_DIR}")
else()
  message(STATUS "@google/model-viewer not found: graphrun --report writes pages without the 3D view "
                 "(tools/install-report-deps.sh installs it)")
endif()

add_executable(graphrun graphrun/main.cpp graphrun/progress.cpp graphrun/wedge.cpp graphrun/info.cpp graphrun/out_check.cpp)
target_link_libraries(graphrun PRIVATE graphrun_report texgraph CLI11::CLI11 spdlog::spdlog fmt::fmt TBB::tbb)
target_compile_options(graphrun PRIVATE ${TEXGRAPH_WARNINGS})
set_target_properties(graphrun PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
