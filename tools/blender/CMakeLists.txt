# The Blender add-on texgraph_blender as an installable zip (Preferences > Add-ons > Install):
# build/<preset>/blender/texgraph_blender.zip finds the module in the build tree; the installed
# <prefix>/share/texgraph/blender/texgraph_blender.zip finds the one installed in the same prefix.
file(GLOB _addon_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/texgraph_blender/*.py)
set(TEXGRAPH_BLENDER_ZIP ${PROJECT_BINARY_DIR}/blender/texgraph_blender.zip CACHE INTERNAL "the add-on zip (build tree)")
add_custom_command(OUTPUT ${TEXGRAPH_BLENDER_ZIP}
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR} -DOUTPUT=${TEXGRAPH_BLENDER_ZIP}
          -DMODULE_DIRS=${TEXGRAPH_PYTHON_MODULE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/make_zip.cmake
  DEPENDS ${_addon_sources} ${CMAKE_CURRENT_SOURCE_DIR}/make_zip.cmake
  COMMENT "Blender add-on zip")
add_custom_target(texgraph_blender_zip ALL DEPENDS ${TEXGRAPH_BLENDER_ZIP})

install(CODE "
  execute_process(COMMAND \${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}
    -DOUTPUT=\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/texgraph/blender/texgraph_blender.zip
    -DMODULE_DIRS=\${CMAKE_INSTALL_PREFIX}/${TEXGRAPH_INSTALL_PYTHONDIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/make_zip.cmake RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR \"texgraph: the Blender add-on zip was not written\")
  endif()
  message(STATUS \"Installing: \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/texgraph/blender/texgraph_blender.zip\")
")
