# Reliability and security (issue 8): the bad-input corpus, interruption at random points, several
# processes and threads on one cache. The graphrun-level tests are Python drivers (python3 is a
# build dependency already); cache_check loads every entry of a cache folder for them.
find_package(Python3 COMPONENTS Interpreter REQUIRED)

add_executable(cache_check cache_check.cpp)
target_link_libraries(cache_check PRIVATE texgraph)
target_compile_options(cache_check PRIVATE ${TEXGRAPH_WARNINGS})

add_test(NAME reliability_corpus
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.py $<TARGET_FILE:graphrun>)
add_test(NAME reliability_interrupt
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.py $<TARGET_FILE:graphrun>
                 $<TARGET_FILE:cache_check> --runs 30)
add_test(NAME reliability_processes
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/processes_test.py $<TARGET_FILE:graphrun>
                 $<TARGET_FILE:cache_check>)
set_tests_properties(reliability_corpus reliability_interrupt reliability_processes PROPERTIES
  LABELS "reliability" TIMEOUT 300)

texgraph_add_test(reliability_tests
  SOURCES shared_evaluator_test.cpp limits_test.cpp no_code_execution_test.cpp
  LIBS texgraph_nodes_util)
