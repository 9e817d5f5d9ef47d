# Embedding tests. They link the shared libtexgraph only and include only <texgraph/...> headers,
# as a host application does (not texgraph_add_test, which links the framework objects directly).
add_executable(api_tests api_eval_test.cpp api_host_node_test.cpp api_cancel_test.cpp api_errors_test.cpp
  api_log_test.cpp api_callbacks_test.cpp api_host_errors_test.cpp api_builder_test.cpp api_shared_work_test.cpp api_param_value_test.cpp host_nodes.cpp)
target_link_libraries(api_tests PRIVATE texgraph GTest::gtest GTest::gtest_main)
target_compile_options(api_tests PRIVATE ${TEXGRAPH_WARNINGS})
target_compile_definitions(api_tests PRIVATE TEXGRAPH_GRAPHRUN="$<TARGET_FILE:graphrun>"
  TEXGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(api_tests graphrun)
gtest_discover_tests(api_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS api)
# The host's own spdlog logger next to texgraph's (api_log_test).
target_link_libraries(api_tests PRIVATE spdlog::spdlog)

# Replacing a built-in node type: its own process, so no other test sees the replacement.
add_executable(api_override_tests api_override_test.cpp)
target_link_libraries(api_override_tests PRIVATE texgraph GTest::gtest GTest::gtest_main)
target_compile_options(api_override_tests PRIVATE ${TEXGRAPH_WARNINGS})
target_compile_definitions(api_override_tests PRIVATE TEXGRAPH_GRAPHRUN="$<TARGET_FILE:graphrun>")
add_dependencies(api_override_tests graphrun)
add_test(NAME api_override COMMAND api_override_tests)
set_tests_properties(api_override PROPERTIES TIMEOUT 120 LABELS api)

# Sanitizer builds: Python must load the sanitizer runtime first (and libstdc++ with it, or ASan's
# __cxa_throw interceptor finds nothing to forward to), and the consumer must link it.
set(_api_preload "")
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _asan
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE _stdcxx
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(_api_preload "${_asan}:${_stdcxx}")
endif()

# The installed package: install to a temporary prefix, build tests/api/consumer against it, run the
# installed graphrun, move the prefix and run again (tests/api/install_test.cmake).
set(_api_module OFF)
if(TARGET texgraph_python)
  set(_api_module ON)
endif()
add_test(NAME api_install
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
    -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_MODULE=${_api_module} -DPYTHON_PRELOAD=${_api_preload}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(api_install PROPERTIES TIMEOUT 600 LABELS "api;install")

# libtexgraph exports texgraph's symbols only (nm -D; binutils is part of the toolchain).
add_test(NAME api_exported_symbols
  COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:texgraph> -P ${CMAKE_CURRENT_SOURCE_DIR}/exported_symbols.cmake)
set_tests_properties(api_exported_symbols PROPERTIES TIMEOUT 60 LABELS api)

# The installed headers include no third-party header but glm's (texgraph/json.h and json_value.h, which
# bring nlohmann::json on purpose, aside): one compilation of them all with g++ -H.
# Debian's own interpreter: the asan preset builds no Python module and finds no Python3_EXECUTABLE.
find_program(TEXGRAPH_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME api_public_headers
  COMMAND ${TEXGRAPH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/public_headers_check.py ${CMAKE_CXX_COMPILER}
    ${PROJECT_SOURCE_DIR}/framework/include ${PROJECT_BINARY_DIR}/include ${PROJECT_SOURCE_DIR}/domain/include)
set_tests_properties(api_public_headers PROPERTIES TIMEOUT 120 LABELS api)

# Prints an image evaluated through the C++ API, for the Python tests to compare pixels with.
add_executable(api_dump_image dump_image.cpp)
target_link_libraries(api_dump_image PRIVATE texgraph)
target_compile_options(api_dump_image PRIVATE ${TEXGRAPH_WARNINGS})

if(TARGET texgraph_python)
  set(_api_py_env
    PYTHONPATH=${TEXGRAPH_PYTHON_MODULE_DIR}
    TEXGRAPH_GRAPHRUN=$<TARGET_FILE:graphrun>
    TEXGRAPH_DUMP_IMAGE=$<TARGET_FILE:api_dump_image>)
  if(_api_preload)
    list(APPEND _api_py_env LD_PRELOAD=${_api_preload} ASAN_OPTIONS=detect_leaks=0)
  endif()
  # The module's behaviour from Python (unittest, Debian's /usr/bin/python3 and python3-numpy).
  add_test(NAME api_python
    COMMAND ${Python3_EXECUTABLE} -m unittest -v test_texgraph
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(api_python PROPERTIES ENVIRONMENT "${_api_py_env}" TIMEOUT 120 LABELS "api;python")
  # texgraph.Scene (host:NAME scenes from arrays) against brute force and an OBJ sequence via graphrun.
  add_test(NAME api_python_host_scene
    COMMAND ${Python3_EXECUTABLE} -m unittest -v test_host_scene
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(api_python_host_scene PROPERTIES ENVIRONMENT "${_api_py_env}" TIMEOUT 120
    LABELS "api;python")
  # Inside Blender (Debian's blender runs on the same Python 3.11); skipped if blender is not installed.
  add_test(NAME api_blender
    COMMAND ${Python3_EXECUTABLE} blender_smoke.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(api_blender PROPERTIES ENVIRONMENT "${_api_py_env}" TIMEOUT 300 SKIP_RETURN_CODE 77
    LABELS "api;python")
endif()

# The embedding examples run, and a parameter change leaves the scene and its sampling as cache hits.
add_test(NAME api_example COMMAND ${CMAKE_COMMAND}
  "-DEXPECT=after threshold = 0.75: 4 of 6 nodes computed[^\n]*\n  recomputed: contacts hist smooth covered\n  cache hits: scene sample\n"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake -- $<TARGET_FILE:texgraph_example_embed>)
set_tests_properties(api_example PROPERTIES TIMEOUT 120 LABELS api)
if(TARGET texgraph_python)
  add_test(NAME api_example_python COMMAND ${CMAKE_COMMAND}
    "-DEXPECT=after threshold = 0.75: computed \\['contacts', 'hist', 'smooth', 'covered'\\]"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.cmake -- ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/examples/example.py)
  set_tests_properties(api_example_python PROPERTIES ENVIRONMENT "${_api_py_env}" TIMEOUT 120 LABELS "api;python")
endif()
