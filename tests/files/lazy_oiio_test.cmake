# OpenImageIO is loaded only when a graph needs it (cmake -P, run by ctest as graphrun_lazy_oiio).
# The dynamic loader's own log (LD_DEBUG=files) says which libraries a process opened:
#   1. graphrun --version, and the default graph (PNG and EXR outputs) opening no libOpenImageIO;
#   2. the default graph with a PNG base texture and an EXR re-read opening none either;
#   3. a JPEG base opening texgraph's OpenImageIO module (and so OpenImageIO), and giving maps.
# Inputs: GRAPHRUN SOURCE_DIR WORK_DIR
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run_logged name out)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=files ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${stderr}")
  endif()
  set(${out} "${stdout}${stderr}" PARENT_SCOPE)
endfunction()

function(expect_no_oiio name log)
  string(FIND "${log}" "libOpenImageIO" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${name} loaded OpenImageIO")
  endif()
  string(FIND "${log}" "calling init:" at)  # the loader log is there at all
  if(at EQUAL -1)
    message(FATAL_ERROR "${name}: no LD_DEBUG output to check")
  endif()
  message(STATUS "ok: ${name} opened no OpenImageIO library")
endfunction()

set(small --set "resolution=[64,64]" --set "frames=[1,32]" --no-cache -q --threads 2)
run_logged("graphrun --version" log ${GRAPHRUN} --version)
expect_no_oiio("graphrun --version" "${log}")
run_logged("default graph" log ${GRAPHRUN} ${SOURCE_DIR}/graphs/scratch_default.json ${small} --out ${WORK_DIR}/a)
expect_no_oiio("the default graph" "${log}")
foreach(f counts.exr density.exr albedo.png)
  if(NOT EXISTS ${WORK_DIR}/a/${f})
    message(FATAL_ERROR "the default graph did not write ${f}")
  endif()
endforeach()

# The first run's albedo.png as the base texture (libpng), its counts.exr through image.read (OpenEXR).
file(WRITE ${WORK_DIR}/read_exr.json [[{
  "texgraph": 1,
  "nodes": {
    "r": { "type": "image.read", "params": { "path": "EXR" } },
    "w": { "type": "image.write", "inputs": { "image": "r" }, "params": { "path": "again.exr" } }
  }
}]])
file(READ ${WORK_DIR}/read_exr.json g)
string(REPLACE "EXR" "${WORK_DIR}/a/counts.exr" g "${g}")
file(WRITE ${WORK_DIR}/read_exr.json "${g}")
run_logged("PNG base" log ${GRAPHRUN} ${SOURCE_DIR}/graphs/scratch_default.json ${small}
           --set base=${WORK_DIR}/a/albedo.png --out ${WORK_DIR}/b)
expect_no_oiio("the default graph with a PNG base" "${log}")
run_logged("EXR read" log ${GRAPHRUN} ${WORK_DIR}/read_exr.json --no-cache -q --out ${WORK_DIR}/c)
expect_no_oiio("reading and writing an EXR" "${log}")
# Same pixels, same header: the re-written file is byte-identical.
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/a/counts.exr ${WORK_DIR}/c/again.exr
                RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "counts.exr read and written again differs from the original")
endif()

# A JPEG needs OpenImageIO: the module loads and the graph runs.
string(REPLACE "again.exr" "base.jpg" g "${g}")
file(WRITE ${WORK_DIR}/to_jpeg.json "${g}")
string(REPLACE "${WORK_DIR}/a/counts.exr" "${WORK_DIR}/a/albedo.png" g "${g}")
file(WRITE ${WORK_DIR}/to_jpeg.json "${g}")
run_logged("write a JPEG" log ${GRAPHRUN} ${WORK_DIR}/to_jpeg.json --no-cache -q --out ${WORK_DIR}/d)
string(FIND "${log}" "libtexgraph_oiio.so" at)
if(at EQUAL -1)
  message(FATAL_ERROR "writing a JPEG did not load libtexgraph_oiio.so")
endif()
run_logged("JPEG base" log ${GRAPHRUN} ${SOURCE_DIR}/graphs/scratch_default.json ${small}
           --set base=${WORK_DIR}/d/base.jpg --out ${WORK_DIR}/e)
string(FIND "${log}" "libOpenImageIO" at)
if(at EQUAL -1 OR NOT EXISTS ${WORK_DIR}/e/albedo.png)
  message(FATAL_ERROR "a JPEG base did not go through OpenImageIO to albedo.png")
endif()
message(STATUS "ok: a JPEG goes through the OpenImageIO module")
file(REMOVE_RECURSE ${WORK_DIR})
