# Install rules: `cmake --install <build> --prefix <dir>` lays out a relocatable runtime
#
#   <dir>/lib/libtexgraph.so*              the runtime (framework + every node family)
#   <dir>/include/texgraph/*.h             the public API (needs only glm; json.h also nlohmann-json)
#   <dir>/include/texgraph/domain/*.h      the domain value types (contacts, UV layouts, samples, meshes)
#   <dir>/bin/graphrun                     finds libtexgraph through RPATH $ORIGIN/../lib
#   <dir>/share/texgraph/graphs/*.json     the shipped graphs (`graphrun scratch_default.json`)
#   <dir>/lib/cmake/texgraph/              find_package(texgraph CONFIG) -> texgraph::texgraph, texgraph::graphrun
#   <dir>/lib/pkgconfig/texgraph.pc        pkg-config --cflags --libs texgraph
#   <dir>/lib/python3.X/dist-packages/     the Python module (tools/python), if built
#   <dir>/share/texgraph/examples/         embedding examples (tools/examples)
#
# The CMake and pkg-config files name no absolute path and the binaries find each other through
# relative RPATHs; the library finds share/texgraph from its own location. So the prefix can be moved.
include(CMakePackageConfigHelpers)

set(TEXGRAPH_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/texgraph" CACHE STRING
    "Where the CMake package files go, relative to the prefix")
set(TEXGRAPH_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/texgraph" CACHE STRING
    "Where shipped graphs and resources go, relative to the prefix")

# libtexgraph is linked from OBJECT libraries (texgraph_framework, texgraph_nodes_*) whose usage
# requirements name build-tree folders and private third-party targets (Embree, Assimp, OIIO, TBB).
# An exported target cannot name them, and an embedding app needs none of them: the public headers
# depend on nlohmann-json and glm only. So the interface is split: everything the tree linked
# publicly stays in the build interface (graphrun and tests here keep seeing it), and the install
# interface is the installed include folder plus those two header-only libraries.
get_target_property(_texgraph_iface texgraph INTERFACE_LINK_LIBRARIES)
if(NOT _texgraph_iface)
  set(_texgraph_iface "")
endif()
set(_texgraph_build_iface "")
foreach(_lib IN LISTS _texgraph_iface)
  list(APPEND _texgraph_build_iface "$<BUILD_INTERFACE:${_lib}>")
endforeach()
set_property(TARGET texgraph PROPERTY INTERFACE_LINK_LIBRARIES
  ${_texgraph_build_iface}
  "$<INSTALL_INTERFACE:nlohmann_json::nlohmann_json>"
  "$<INSTALL_INTERFACE:glm::glm>")
target_include_directories(texgraph INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(texgraph INTERFACE cxx_std_20)  # the headers use C++20

# Installed executables find the library relative to themselves, so a moved prefix still runs.
file(RELATIVE_PATH _texgraph_bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(graphrun PROPERTIES INSTALL_RPATH "$ORIGIN/${_texgraph_bin_to_lib}")

install(TARGETS texgraph graphrun EXPORT texgraphTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# texgraph-slurm next to graphrun (it finds graphrun beside itself), with its plan module.
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/slurm/texgraph-slurm DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/tools/slurm/texgraph_slurm_plan.py DESTINATION ${CMAKE_INSTALL_BINDIR})
# The public headers: framework/include/texgraph/ holds those only (the internal ones texgraph's own
# code shares, cache.h, hash.h, atomic_file.h, ..., are in framework/internal/texgraph/).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/framework/include/texgraph
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/domain/include/texgraph/domain
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/texgraph FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/texgraph/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/texgraph)

# Shipped graphs (resources such as the built-in scenes and textures are compiled into the library).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/graphs/
  DESTINATION ${TEXGRAPH_INSTALL_DATADIR}/graphs FILES_MATCHING PATTERN "*.json")

install(EXPORT texgraphTargets NAMESPACE texgraph:: DESTINATION ${TEXGRAPH_INSTALL_CMAKEDIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/texgraphConfig.cmake.in
  ${PROJECT_BINARY_DIR}/texgraphConfig.cmake
  INSTALL_DESTINATION ${TEXGRAPH_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR TEXGRAPH_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/texgraphConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/texgraphConfig.cmake ${PROJECT_BINARY_DIR}/texgraphConfigVersion.cmake
  DESTINATION ${TEXGRAPH_INSTALL_CMAKEDIR})

# pkg-config: paths relative to the .pc file's own folder (${pcfiledir}), so it survives a move.
file(RELATIVE_PATH _texgraph_pc_to_prefix "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" _texgraph_pc_to_prefix "${_texgraph_pc_to_prefix}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/texgraph.pc.in ${PROJECT_BINARY_DIR}/texgraph.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/texgraph.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The report's 3D viewer, copied into share/texgraph/report so an installed graphrun finds it there.
if(TEXGRAPH_MODEL_VIEWER_DIR)
  install(FILES ${TEXGRAPH_MODEL_VIEWER_DIR}/model-viewer-umd.min.js DESTINATION ${TEXGRAPH_INSTALL_DATADIR}/report)
  if(EXISTS ${TEXGRAPH_MODEL_VIEWER_DIR}/../LICENSE)
    install(FILES ${TEXGRAPH_MODEL_VIEWER_DIR}/../LICENSE DESTINATION ${TEXGRAPH_INSTALL_DATADIR}/report)
  endif()
endif()
