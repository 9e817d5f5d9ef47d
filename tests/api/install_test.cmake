# The installed package, end to end (cmake -P, run by ctest as api_install):
#   1. cmake --install <build> --prefix <tmp>/prefix
#   2. the installed headers include nothing but the standard library, nlohmann-json, glm and each other
#   3. tests/api/consumer is configured with -DCMAKE_PREFIX_PATH=<prefix> only, built (CMake package and
#      pkg-config, every header standalone) and run
#   4. the installed graphrun runs a shipped graph by its bare name from an unrelated folder, and a
#      test-local graph
#   5. the prefix is moved; graphrun, the Python module and the pkg-config file still work from there
#
# Inputs: BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR CXX_COMPILER CXX_FLAGS LINKER_FLAGS PYTHON
#         PYTHON_MODULE (ON if the module is built) PYTHON_PRELOAD (LD_PRELOAD for sanitizer builds)
cmake_minimum_required(VERSION 3.25)

set(prefix ${WORK_DIR}/prefix)
set(moved ${WORK_DIR}/moved-prefix)
set(elsewhere ${WORK_DIR}/elsewhere)  # an unrelated working folder
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${elsewhere})

# Runs a command with a clean environment for texgraph lookups; fails the test on a non-zero exit.
# run(<name> <out-var> [DIR <dir>] COMMAND ...)
# Under TSan, LD_LIBRARY_PATH is the tsan preset's TSan-built oneTBB and stays: with Debian's uninstrumented
# libtbb every task hand-off would be reported as a race.
set(unset_library_path --unset=LD_LIBRARY_PATH)
if(CXX_FLAGS MATCHES "sanitize=thread")
  set(unset_library_path "")
endif()
function(run name out)
  cmake_parse_arguments(R "" "DIR" "COMMAND" ${ARGN})
  if(NOT R_DIR)
    set(R_DIR ${WORK_DIR})
  endif()
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env --unset=TEXGRAPH_GRAPHS_DIR --unset=PKG_CONFIG_PATH --unset=CMAKE_PREFIX_PATH
            --unset=PYTHONPATH ${unset_library_path} ${R_COMMAND}
    WORKING_DIRECTORY ${R_DIR}
    RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${R_COMMAND}")
    message(FATAL_ERROR "${name} failed (${rc}): ${cmd}\n--- stdout\n${stdout}\n--- stderr\n${stderr}")
  endif()
  string(TIMESTAMP now "%H:%M:%S")
  message(STATUS "${now} ok: ${name}")
  set(${out} "${stdout}${stderr}" PARENT_SCOPE)
endfunction()

function(expect_contains name text needle)
  string(FIND "${text}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${name}: expected to find\n  ${needle}\nin\n${text}")
  endif()
endfunction()

# 1. Install.
run("install" out COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# 2. The headers stay within their declared dependencies (no OpenImageIO, Embree, Assimp, TBB, spdlog, fmt).
file(GLOB headers ${prefix}/include/texgraph/*.h)
list(LENGTH headers n_headers)
if(n_headers LESS 5)
  message(FATAL_ERROR "only ${n_headers} headers installed in ${prefix}/include/texgraph")
endif()
file(GLOB domain_headers ${prefix}/include/texgraph/domain/*.h)
list(LENGTH domain_headers n_domain_headers)
if(n_domain_headers LESS 5)
  message(FATAL_ERROR "only ${n_domain_headers} headers installed in ${prefix}/include/texgraph/domain")
endif()
list(APPEND headers ${domain_headers})
foreach(h IN LISTS headers)
  file(STRINGS ${h} includes REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS includes)
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*(<[a-z_0-9]+>|<nlohmann/[^>]+>|<glm/[^>]+>|[<\"]texgraph/[^>\"]+[>\"])")
      message(FATAL_ERROR "${h} includes something outside the package's interface: ${line}")
    endif()
  endforeach()
endforeach()
message(STATUS "ok: ${n_headers} installed headers include only std, nlohmann-json, glm and texgraph/")

# 3. The consumer project, from the installed package only (no build type: no optimisation or debug
#    info to spend time on).
set(consumer_args -S ${SOURCE_DIR}/tests/api/consumer -B ${WORK_DIR}/consumer -G ${GENERATOR}
    "-DCMAKE_BUILD_TYPE=" -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
if(CXX_FLAGS)  # sanitizer builds: the consumer must link the same runtime
  list(APPEND consumer_args "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
endif()
run("configure consumer" out COMMAND ${CMAKE_COMMAND} ${consumer_args})
expect_contains("consumer found the installed package" "${out}" "from ${prefix}/")
run("build consumer" out COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/consumer)
foreach(exe consumer consumer_pkgconfig)
  run("run ${exe}" out DIR ${elsewhere} COMMAND ${WORK_DIR}/consumer/${exe})
  expect_contains("${exe}" "${out}" "graphs in ${prefix}/share/texgraph/graphs")
endforeach()

# 4 and 5. graphrun from the prefix, then from the moved prefix.
file(WRITE ${WORK_DIR}/probe.json [[{
  "texgraph": 1,
  "nodes": {
    "a":     { "type": "const.number", "params": { "value": 40 } },
    "b":     { "type": "math.add", "inputs": { "values": ["a"] }, "params": { "offset": 2 } },
    "write": { "type": "util.write_number", "inputs": { "in": "b" }, "params": { "path": "answer.txt" } }
  }
}]])
# A JPEG needs OpenImageIO, which the runtime loads on demand from lib/texgraph/ beside itself.
file(WRITE ${WORK_DIR}/jpeg.json [[{
  "texgraph": 1,
  "nodes": {
    "g":     { "type": "util.gradient", "params": { "resolution": [16, 8] } },
    "write": { "type": "image.write", "inputs": { "image": "g" }, "params": { "path": "g.jpg" } }
  }
}]])
# Small enough to take seconds; every output file of the default graph is still produced.
set(small --set "resolution=[64,64]" --set "frames=[1,32]")
set(default_graph_outputs counts.exr density.exr heatmap.png overlay.png albedo.png height.png normal.png)

macro(check_graphrun where)
  set(graphrun ${where}/bin/graphrun)
  run("graphrun --version (${where})" out COMMAND ${graphrun} --version)
  run("graphrun on a test-local graph (${where})" out DIR ${elsewhere}
      COMMAND ${graphrun} ${WORK_DIR}/probe.json --no-cache -q --out ${where}-out/probe)
  file(READ ${where}-out/probe/answer.txt answer)
  if(NOT answer STREQUAL "42\n")
    message(FATAL_ERROR "probe graph wrote '${answer}', expected 42")
  endif()
  run("graphrun writes a JPEG through the OpenImageIO module (${where})" out DIR ${elsewhere}
      COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=files ${graphrun} ${WORK_DIR}/jpeg.json --no-cache -q
              --out ${where}-out/jpeg)
  expect_contains("module loaded from the prefix" "${out}" "${where}/lib/texgraph/libtexgraph_oiio.so")
  if(NOT EXISTS ${where}-out/jpeg/g.jpg)
    message(FATAL_ERROR "the JPEG graph run from ${where} did not write g.jpg")
  endif()
  run("graphrun finds scratch_default.json under ${where}" out DIR ${elsewhere}
      COMMAND ${graphrun} scratch_default.json --dry-run --no-cache)
  expect_contains("bare graph name" "${out}" "plan for ${where}/share/texgraph/graphs/scratch_default.json")
  run("graphrun scratch_default.json (${where})" out DIR ${elsewhere}
      COMMAND ${graphrun} scratch_default.json ${small} --no-cache -q --out ${where}-out/default)
  foreach(f IN LISTS default_graph_outputs)
    if(NOT EXISTS ${where}-out/default/${f})
      message(FATAL_ERROR "scratch_default.json run from ${where} did not write ${f}")
    endif()
  endforeach()
endmacro()

check_graphrun(${prefix})
file(RENAME ${prefix} ${moved})
check_graphrun(${moved})

# 6. The installed library knows no source tree: without its share/ folder a bare graph name is not found
#    (however near the sources are), and TEXGRAPH_GRAPHS_DIR names another folder.
file(GLOB _installed_libs ${moved}/lib/libtexgraph.so.*.*)
foreach(_lib IN LISTS _installed_libs)
  file(STRINGS ${_lib} _source_paths REGEX "${SOURCE_DIR}/graphs")
  if(_source_paths)
    message(FATAL_ERROR "${_lib} names the source tree's graphs: ${_source_paths}")
  endif()
endforeach()
file(RENAME ${moved}/share/texgraph/graphs ${WORK_DIR}/graphs-elsewhere)
execute_process(
  COMMAND ${CMAKE_COMMAND} -E env --unset=TEXGRAPH_GRAPHS_DIR ${unset_library_path}
          ${moved}/bin/graphrun scratch_default.json --dry-run --no-cache
  WORKING_DIRECTORY ${SOURCE_DIR}/tools RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "the installed graphrun found scratch_default.json without share/texgraph/graphs:\n${out}${err}")
endif()
message(STATUS "ok: without share/texgraph/graphs the installed graphrun finds no shipped graph (${rc})")
run("TEXGRAPH_GRAPHS_DIR names the graphs folder" out DIR ${elsewhere}
    COMMAND ${CMAKE_COMMAND} -E env TEXGRAPH_GRAPHS_DIR=${WORK_DIR}/graphs-elsewhere
            ${moved}/bin/graphrun scratch_default.json --dry-run --no-cache)
expect_contains("TEXGRAPH_GRAPHS_DIR" "${out}" "plan for ${WORK_DIR}/graphs-elsewhere/scratch_default.json")
file(RENAME ${WORK_DIR}/graphs-elsewhere ${moved}/share/texgraph/graphs)

run("pkg-config after the move" out
    COMMAND ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${moved}/lib/pkgconfig pkg-config --variable=prefix texgraph)
string(STRIP "${out}" pc_prefix)
get_filename_component(pc_prefix "${pc_prefix}" REALPATH)
get_filename_component(moved_real "${moved}" REALPATH)
if(NOT pc_prefix STREQUAL moved_real)
  message(FATAL_ERROR "pkg-config prefix after the move is ${pc_prefix}, expected ${moved_real}")
endif()

# A program compiled and linked by hand with pkg-config's flags alone runs without LD_LIBRARY_PATH: the
# .pc file's Libs carry the rpath to the (moved) prefix's library folder.
run("pkg-config --cflags --libs after the move" pc_flags
    COMMAND ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${moved}/lib/pkgconfig pkg-config --cflags --libs texgraph)
string(STRIP "${pc_flags}" pc_flags)
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
separate_arguments(extra_flags UNIX_COMMAND "${CXX_FLAGS} ${LINKER_FLAGS}")
run("compile a consumer with pkg-config's flags only" out
    COMMAND ${CXX_COMPILER} ${extra_flags} "-DCONSUMER_GRAPHS_DIR=\"${moved}/share/texgraph/graphs\""
            ${SOURCE_DIR}/tests/api/consumer/main.cpp ${pc_flags} -o ${WORK_DIR}/consumer_by_hand)
run("run the hand-linked consumer without LD_LIBRARY_PATH" out DIR ${elsewhere}
    COMMAND ${WORK_DIR}/consumer_by_hand)
expect_contains("consumer_by_hand" "${out}" "graphs in ${moved}/share/texgraph/graphs")

if(PYTHON_MODULE)
  file(GLOB_RECURSE module ${moved}/lib/*/texgraph*.so)
  if(NOT module)
    message(FATAL_ERROR "the Python module was not installed under ${moved}/lib")
  endif()
  get_filename_component(module_dir ${module} DIRECTORY)
  set(py_env PYTHONPATH=${module_dir})
  if(PYTHON_PRELOAD)
    list(APPEND py_env LD_PRELOAD=${PYTHON_PRELOAD} ASAN_OPTIONS=detect_leaks=0)
  endif()
  run("Python module after the move" out DIR ${elsewhere}
      COMMAND ${CMAKE_COMMAND} -E env ${py_env} ${PYTHON} -c [[
import texgraph
g = texgraph.Graph.load_string('{"texgraph": 1, "nodes": {"g": {"type": "util.gradient", "params": {"resolution": [4, 2]}}}}')
px = texgraph.Evaluator(use_disk=False).evaluate(g)["g"].pixels
assert px.shape == (2, 4, 3) and abs(px[0, 3, 0] - 0.875) < 1e-6, px
print("module", texgraph.__file__)
print("graph", texgraph.find_graph_file("scratch_default.json"))
]])
  expect_contains("module location" "${out}" "module ${moved}/")
  expect_contains("module finds shipped graphs" "${out}" "graph ${moved}/share/texgraph/graphs/scratch_default.json")
endif()

file(REMOVE_RECURSE ${WORK_DIR})
message(STATUS "installed package works, relocated too")
