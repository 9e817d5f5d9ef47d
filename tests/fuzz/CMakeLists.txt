# Fuzz targets (issue 8). In every build: replay_<target> runs a target over its seeds and over every
# crash found so far (regressions/<target>/), as ctest tests. With TEXGRAPH_BUILD_FUZZERS=ON and clang
# (CXX=clang++, CMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined; see .ci/run): fuzz_<target>,
# the libFuzzer binaries. Each links only the framework objects and the node families it needs.
option(TEXGRAPH_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
find_package(Python3 COMPONENTS Interpreter REQUIRED)

function(texgraph_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  foreach(kind replay fuzz)
    if(kind STREQUAL "fuzz" AND NOT TEXGRAPH_BUILD_FUZZERS)
      continue()
    endif()
    set(t ${kind}_${name})
    add_executable(${t} fuzz_${name}.cpp $<$<STREQUAL:${kind},replay>:${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp>)
    target_link_libraries(${t} PRIVATE texgraph_framework texgraph_domain ${F_LIBS} TBB::tbb)
    target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/nodes)
    target_compile_options(${t} PRIVATE ${TEXGRAPH_WARNINGS})
    if(kind STREQUAL "fuzz")
      target_link_options(${t} PRIVATE -fsanitize=fuzzer)
    endif()
  endforeach()
  add_test(NAME fuzz_replay_${name}
           COMMAND replay_${name} ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS "reliability;fuzz" FIXTURES_REQUIRED fuzz_seeds TIMEOUT 300)
endfunction()

texgraph_fuzz_target(graph LIBS texgraph_nodes_util)
texgraph_fuzz_target(set_value LIBS texgraph_nodes_util)
texgraph_fuzz_target(scene LIBS texgraph_nodes_scene)

# Seeds: the shipped graphs, the bad-input corpus, --set values from it, generated scenes (make_seeds.py).
add_test(NAME fuzz_seeds
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/make_seeds.py ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS "reliability;fuzz")
