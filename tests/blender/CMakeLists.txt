# The Blender add-on in Debian's Blender 3.4, headless: installs the zip, bakes a scene built in the
# test, compares with Dynamic Paint, checks the material and a Cycles render. About 10-25 s on two
# busy cores. Skipped (exit 77) when blender is not installed; tools/install-test-deps.sh installs it.
if(TARGET texgraph_blender_zip)
  add_test(NAME blender_addon
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_blender.py addon_test.py)
  set_tests_properties(blender_addon PROPERTIES
    ENVIRONMENT "TEXGRAPH_BLENDER_ZIP=${TEXGRAPH_BLENDER_ZIP};TEXGRAPH_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/addon_test"
    TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS "blender")
endif()
# What the add-on takes from the scene: the settings' defaults, a driver and a shape key (counts
# against a brute-force distance), a Base Color image, the scratch looks, one Evaluator per .blend,
# Suggest Threshold. About 5 s.
if(TARGET texgraph_blender_zip)
  add_test(NAME blender_addon_inputs
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_blender.py addon_inputs_test.py)
  set_tests_properties(blender_addon_inputs PROPERTIES
    ENVIRONMENT "TEXGRAPH_BLENDER_ZIP=${TEXGRAPH_BLENDER_ZIP};TEXGRAPH_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/addon_inputs_test"
    TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS "blender")
endif()
if(TARGET texgraph_blender_zip)
  add_test(NAME blender_addon_installed
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
            -DPYTHON=${Python3_EXECUTABLE} -DRUNNER=${CMAKE_CURRENT_SOURCE_DIR}/run_blender.py
            -P ${CMAKE_CURRENT_SOURCE_DIR}/install_addon.cmake)
  set_tests_properties(blender_addon_installed PROPERTIES TIMEOUT 300 SKIP_REGULAR_EXPRESSION "SKIPPED: blender"
    LABELS "blender;install")
endif()
# With a window under Xvfb: the modal bake (timer, worker thread, progress), Esc, and the README's
# screenshot and render (left in build/<preset>/tests/blender/ui_test/). About 50 s.
if(TARGET texgraph_blender_zip)
  add_test(NAME blender_addon_ui COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_ui.py)
  set_tests_properties(blender_addon_ui PROPERTIES
    ENVIRONMENT "TEXGRAPH_BLENDER_ZIP=${TEXGRAPH_BLENDER_ZIP};TEXGRAPH_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/ui_test"
    TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS "blender")
endif()
# Units: a cm FBX and an m glTF of one motion, written by Blender, give the same maps with thresholds
# "2cm" and 0.02. About 5 s.
# Needs graphrun, Blender and Debian's Python with its OpenImageIO module (python3-openimageio), not the
# texgraph module, so it runs in presets that do not build the module too.
find_program(TEXGRAPH_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME blender_units COMMAND ${TEXGRAPH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/units_test.py)
set_tests_properties(blender_units PROPERTIES ENVIRONMENT "TEXGRAPH_GRAPHRUN=$<TARGET_FILE:graphrun>"
  TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS "blender")
# Fidelity: the thesis' settings (vertices, min_speed 0, side both, nearest splat) on the add-on test's
# scene exported by Blender give the histogram of Blender's own brute-force contacts. 27 s at load 13,
# mostly Blender starting and exporting.
add_test(NAME blender_fidelity COMMAND ${TEXGRAPH_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/fidelity_test.py)
set_tests_properties(blender_fidelity PROPERTIES ENVIRONMENT "TEXGRAPH_GRAPHRUN=$<TARGET_FILE:graphrun>"
  TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS "blender")
