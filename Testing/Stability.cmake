# Numerical stability at the extremes (docs/stability.md): one GoogleTest executable per
# family, each case its own ctest, named Stability.<Family>.<Case>, labels "render;stability".
# Included from Testing/CMakeLists.txt (after raymarch_test_utilities and DiscoverTests.cmake).

# What every family shares (frames, scenes, the invariants every case checks), compiled once.
add_library(raymarch_stability_common STATIC Cxx/TestStabilityCommon.cxx)
target_link_libraries(raymarch_stability_common PUBLIC RayMarch::Mapper RayMarch::Reference
  raymarch_test_utilities GTest::gtest VTK::CommonCore VTK::CommonDataModel
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  VTK::glew VTK::opengl)

# Family -> per-case timeout (seconds). Each family's file includes Cxx/TestStabilityCommon.h.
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

list(LENGTH raymarch_stability_families raymarch_stability_length)
math(EXPR raymarch_stability_last "${raymarch_stability_length} - 1")
foreach (index RANGE 0 ${raymarch_stability_last} 2)
  math(EXPR timeout_index "${index} + 1")
  list(GET raymarch_stability_families ${index} family)
  list(GET raymarch_stability_families ${timeout_index} timeout)
  set(target RayMarchStability${family})
  add_executable(${target} Cxx/TestStability${family}.cxx)
  target_link_libraries(${target} PRIVATE raymarch_stability_common GTest::gtest_main)
  vtk_module_autoinit(TARGETS ${target} MODULES VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2)
  raymarch_discover_tests(${target} "render;stability" TEST_PREFIX "Stability."
    PROPERTIES TIMEOUT ${timeout}
    ENVIRONMENT "RAYMARCH_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}/Temporary")
endforeach ()
