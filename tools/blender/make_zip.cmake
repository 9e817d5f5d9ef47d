# Builds the installable add-on zip: texgraph_blender/ plus a generated _site.py naming the folders
# the texgraph Python module is looked for in (the build tree's, or the install prefix's).
#   cmake -DSOURCE=<dir with texgraph_blender/> -DOUTPUT=<zip> -DMODULE_DIRS=<dir;dir> -P make_zip.cmake
set(stage ${OUTPUT}.stage)
file(REMOVE_RECURSE ${stage})
file(COPY ${SOURCE}/texgraph_blender DESTINATION ${stage} PATTERN __pycache__ EXCLUDE PATTERN "*.pyc" EXCLUDE)
set(lines "")
foreach(d ${MODULE_DIRS})
  string(APPEND lines "    r\"${d}\",\n")
endforeach()
file(WRITE ${stage}/texgraph_blender/_site.py
  "# Generated when the add-on zip was made: where the texgraph Python module is installed.\nMODULE_DIRS = [\n${lines}]\n")
get_filename_component(out_dir ${OUTPUT} DIRECTORY)
file(MAKE_DIRECTORY ${out_dir})
file(REMOVE ${OUTPUT})
execute_process(COMMAND ${CMAKE_COMMAND} -E tar cf ${OUTPUT} --format=zip texgraph_blender
                WORKING_DIRECTORY ${stage} RESULT_VARIABLE rc)
file(REMOVE_RECURSE ${stage})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "could not write ${OUTPUT}")
endif()
