# graphrun's report and watch mode: pure parts as unit tests, the page in headless Chromium, the watch
# loop against a running graphrun.
# Linked against graphrun's own library (and so libtexgraph), not the node objects the other tests use.
add_executable(test_report report_test.cpp)
target_link_libraries(test_report PRIVATE graphrun_report GTest::gtest GTest::gtest_main)
target_compile_options(test_report PRIVATE ${TEXGRAPH_WARNINGS})
gtest_discover_tests(test_report DISCOVERY_TIMEOUT 60)

# About 30-60 s on 2 busy cores (Chromium with SwiftShader WebGL); needs tools/install-test-deps.sh.
add_test(NAME report_page_chromium
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_page_test.sh $<TARGET_FILE:graphrun>
          ${CMAKE_CURRENT_BINARY_DIR}/report_page.png ${PROJECT_SOURCE_DIR}/../shared)
# playwright-core: tools/install-test-deps.sh puts it under build/npm of the source tree.
set_tests_properties(report_page_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "chromium;slow;asan_slow"
  ENVIRONMENT "NODE_PATH=${PROJECT_SOURCE_DIR}/build/npm/node_modules:/usr/local/lib/node_modules:/usr/lib/node_modules")

add_test(NAME watch_mode COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/watch_test.py $<TARGET_FILE:graphrun>)
set_tests_properties(watch_mode PROPERTIES TIMEOUT 300)
