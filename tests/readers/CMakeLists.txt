# Independent readers on every file texgraph writes: every shipped graph's outputs, every format and
# sample depth of image.write, and the README's pictures (check_outputs.py says which readers).
# libpng's headers come with the test-only dependencies (tools/install-test-deps.sh); without them the
# reader is not built and the test fails saying so, rather than passing with one reader fewer.
find_package(PNG QUIET)
if(PNG_FOUND)
  add_executable(png_read_to_end png_read_to_end.cpp)
  target_link_libraries(png_read_to_end PRIVATE PNG::PNG)
  target_compile_options(png_read_to_end PRIVATE ${TEXGRAPH_WARNINGS})
  set(png_reader $<TARGET_FILE:png_read_to_end>)
else()
  set(png_reader "libpng-dev-missing:run-tools/install-test-deps.sh")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME independent_readers
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py --graphrun $<TARGET_FILE:graphrun>
                 --png-reader ${png_reader} --source-dir ${PROJECT_SOURCE_DIR}
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/independent_readers)
# Runs every shipped graph: in the release build only (the asan preset skips asan_slow).
set_tests_properties(independent_readers PROPERTIES LABELS "asan_slow;readers" TIMEOUT 600 COST 1000)
