# Included by the top-level CMakeLists.txt: the ParaView plugin (ParaView/), built in a tree
# of its own (build/ParaView/plugin) against Debian's ParaView 5.11 and its VTK 9.2 when
# both ParaView's CMake package and python3-paraview unpacked by setup.sh are there, and its
# ctests (label "paraview"), which skip with a message when the plugin is not built.
option(RAYMARCH_PARAVIEW_PLUGIN "Build the ParaView plugin when ParaView 5.11 is there" ON)
set(RAYMARCH_PARAVIEW_PYTHON_DIR "${PROJECT_SOURCE_DIR}/build/ParaView/python3-paraview"
  CACHE PATH "python3-paraview unpacked by setup.sh (apt-get download + dpkg -x)")
set(raymarch_paraview_config "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11/paraview-config.cmake")
set(raymarch_paraview_plugin_dir "${CMAKE_BINARY_DIR}/ParaView/plugin")
set(raymarch_paraview_plugin
  "${raymarch_paraview_plugin_dir}/lib/paraview-5.11/plugins/RayMarch/RayMarch.so")

set(raymarch_paraview_missing "")
if (NOT RAYMARCH_PARAVIEW_PLUGIN)
  set(raymarch_paraview_missing "RAYMARCH_PARAVIEW_PLUGIN is off")
elseif (NOT EXISTS "${raymarch_paraview_config}")
  set(raymarch_paraview_missing "ParaView 5.11 is not installed (${raymarch_paraview_config}; ./setup.sh installs paraview-dev)")
elseif (NOT EXISTS "${RAYMARCH_PARAVIEW_PYTHON_DIR}/usr/bin/pvpython")
  set(raymarch_paraview_missing "python3-paraview is not unpacked in ${RAYMARCH_PARAVIEW_PYTHON_DIR} (./setup.sh does it)")
endif ()

if (raymarch_paraview_missing)
  message(STATUS "ParaView plugin: not built: ${raymarch_paraview_missing}")
else ()
  message(STATUS "ParaView plugin: built in ${raymarch_paraview_plugin_dir}")
  include(ExternalProject)
  ExternalProject_Add(raymarch-paraview-plugin
    SOURCE_DIR "${PROJECT_SOURCE_DIR}/ParaView"
    BINARY_DIR "${raymarch_paraview_plugin_dir}"
    CMAKE_ARGS
      -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
      -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}
      -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
      -DRAYMARCH_PARAVIEW_PYTHON_DIR=${RAYMARCH_PARAVIEW_PYTHON_DIR}
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON # its own build decides what changed (the mapper's sources too)
    USES_TERMINAL_BUILD OFF)
endif ()

if (NOT BUILD_TESTING)
  return ()
endif ()

# The project's image metrics on two PNG files, for the tests' figures.
add_executable(raymarch-image-compare "${PROJECT_SOURCE_DIR}/ParaView/Testing/RayMarchImageCompare.cxx")
target_link_libraries(raymarch-image-compare PRIVATE RayMarch::Reference VTK::IOImage)

set(raymarch_paraview_test_output "${CMAKE_BINARY_DIR}/Testing/Temporary/paraview")
foreach (paraview_test IN ITEMS load pvbatch-2 pvbatch-2-bricks pvserver-2)
  add_test(NAME ParaView.${paraview_test}
    COMMAND "${PROJECT_SOURCE_DIR}/ParaView/Testing/run-paraview-test.sh" ${paraview_test})
  set_tests_properties(ParaView.${paraview_test} PROPERTIES
    LABELS "paraview" TIMEOUT 120 SKIP_REGULAR_EXPRESSION "SKIP:"
    # Each test runs two ranks or two processes: two cores.
    PROCESSORS 2
    ENVIRONMENT "RAYMARCH_PARAVIEW_MISSING=${raymarch_paraview_missing};RAYMARCH_PARAVIEW_PLUGIN=${raymarch_paraview_plugin};RAYMARCH_PARAVIEW_PYTHON_DIR=${RAYMARCH_PARAVIEW_PYTHON_DIR};RAYMARCH_IMAGE_COMPARE=$<TARGET_FILE:raymarch-image-compare>;RAYMARCH_TEST_OUTPUT=${raymarch_paraview_test_output}")
endforeach ()
