add_executable(graphrun graphrun/main.cpp graphrun/progress.cpp graphrun/wedge.cpp graphrun/info.cpp graphrun/out_check.cpp)
target_link_libraries(graphrun PRIVATE texgraph OpenImageIO::OpenImageIO CLI11::CLI11 spdlog::spdlog fmt::fmt TBB::tbb)
target_compile_options(graphrun PRIVATE ${TEXGRAPH_WARNINGS})
set_target_properties(graphrun PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
