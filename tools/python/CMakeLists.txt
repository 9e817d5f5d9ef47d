# The Python module `texgraph` (pybind11), built against Debian's /usr/bin/python3 by default so the
# same module imports in the system Python and in Debian's Blender (both Python 3.11). Links the
# shared libtexgraph, so node types registered from C++ and from Python share one registry.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the texgraph module is built for")
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(WARNING "texgraph: Python module not built (needs python3-dev and pybind11-dev; see tools/install-deps.sh)")
  return()
endif()

# NO_EXTRAS: no LTO (the module is a thin layer over libtexgraph; LTO only slows the link).
pybind11_add_module(texgraph_python MODULE NO_EXTRAS module.cpp convert.cpp errors.cpp evaluate.cpp nodes.cpp scene.cpp builder.cpp)
target_link_libraries(texgraph_python PRIVATE texgraph)
target_compile_options(texgraph_python PRIVATE ${TEXGRAPH_WARNINGS})
set_target_properties(texgraph_python PROPERTIES
  OUTPUT_NAME texgraph
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
set(TEXGRAPH_PYTHON_MODULE_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "where the built module is (PYTHONPATH)")

# <prefix>/lib/python3.11/dist-packages is on the system Python's path for /usr/local; the module finds
# libtexgraph two folders up.
set(TEXGRAPH_INSTALL_PYTHONDIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the Python module goes, relative to the prefix")
file(RELATIVE_PATH _texgraph_py_to_lib "/prefix/${TEXGRAPH_INSTALL_PYTHONDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(texgraph_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_texgraph_py_to_lib}")
install(TARGETS texgraph_python LIBRARY DESTINATION ${TEXGRAPH_INSTALL_PYTHONDIR})
