# Numerical stability at the extremes (docs/stability.md): one GoogleTest executable per
# family, each case its own ctest, named Stability.<Family>.<Case>, labels "render;stability".
# Included from Testing/CMakeLists.txt (after raymarch_test_utilities and GoogleTest).
include(GoogleTest)

# Family -> per-case timeout (seconds). Each family's file includes Cxx/TestStabilityCommon.cxx.
set(raymarch_stability_families
  StepLength 90
  Opacity 60
  GradientStep 60
  IsoSurface 60
  Volumes 90
  Data 60
  Clipping 60
  Camera 60
  Skipping 60
  Soak 150)

# gtest_discover_tests flattens a list-valued PROPERTIES entry ("render;stability" would set
# LABELS to "render" and a property named "stability"), so the labels are set by a ctest
# include file read after the discovered tests.
set(raymarch_stability_labels "${CMAKE_CURRENT_BINARY_DIR}/RayMarchStabilityLabels.cmake")
set(raymarch_stability_labels_script "")

list(LENGTH raymarch_stability_families raymarch_stability_length)
math(EXPR raymarch_stability_last "${raymarch_stability_length} - 1")
foreach (index RANGE 0 ${raymarch_stability_last} 2)
  math(EXPR timeout_index "${index} + 1")
  list(GET raymarch_stability_families ${index} family)
  list(GET raymarch_stability_families ${timeout_index} timeout)
  set(target RayMarchStability${family})
  add_executable(${target} Cxx/TestStability${family}.cxx)
  target_link_libraries(${target} PRIVATE RayMarch::Mapper RayMarch::Reference
    raymarch_test_utilities
    GTest::gtest GTest::gtest_main VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2 VTK::glew
    VTK::opengl)
  vtk_module_autoinit(TARGETS ${target} MODULES VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2)
  gtest_discover_tests(${target} TEST_PREFIX "Stability." TEST_LIST ${target}_TESTS
    PROPERTIES TIMEOUT ${timeout}
    ENVIRONMENT "RAYMARCH_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/Temporary")
  string(APPEND raymarch_stability_labels_script
    "foreach (test IN LISTS ${target}_TESTS)\n"
    "  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"render;stability\")\n"
    "endforeach ()\n")
endforeach ()
file(WRITE "${raymarch_stability_labels}" "${raymarch_stability_labels_script}")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${raymarch_stability_labels}")
