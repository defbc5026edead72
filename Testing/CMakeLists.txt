# Tests: GoogleTest unit tests (label "unit") and rendering tests under Xvfb ("render").
find_package(GTest REQUIRED)

# The trunk CT, committed in Data/ (CC BY 4.0, see Data/README.md).
set(RAYMARCH_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/Data" CACHE PATH
  "Folder holding ct-trunk-totalsegmentator.nii.gz (tests needing it skip without it)")

add_library(raymarch_test_utilities STATIC Cxx/RayMarchTestUtilities.cxx)
target_link_libraries(raymarch_test_utilities PUBLIC RayMarch::Reference
  VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2
  VTK::vtksys VTK::glew VTK::opengl)
target_compile_definitions(raymarch_test_utilities PRIVATE
  RAYMARCH_SHARED_DATA_DIR="${RAYMARCH_SHARED_DATA_DIR}")
target_include_directories(raymarch_test_utilities PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/Cxx")

set(raymarch_test_output "${CMAKE_CURRENT_BINARY_DIR}/Temporary")

# Parity with vtkGPUVolumeRayCastMapper, one ctest per scene.
add_executable(TestParity Cxx/TestParity.cxx)
target_link_libraries(TestParity PRIVATE RayMarch::Mapper RayMarch::Reference
  raymarch_test_utilities
  VTK::FiltersSources VTK::IOImage VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS TestParity MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
foreach (scene IN ITEMS phantom trunk-ct inside parallel transformed opaque-actor msaa-outline msaa-plane clip-shaded-intensity
    mip minip average additive mip-inside-clip gradient-opacity gradient-opacity-shaded
    crop-subvolume crop-fence crop-inverted-fence crop-cross crop-inverted-cross crop-arbitrary
    crop-opaque-actor lights-scene lights-camera lights-two lights-positional image-sample-2
    image-sample-3-actor
    transfer-function-nearest shaded-composite isosurface isosurface-multi clip-1 clip-2 clip-6)
  add_test(NAME Parity.${scene} COMMAND TestParity ${scene})
  set_tests_properties(Parity.${scene} PROPERTIES
    LABELS "render;parity" TIMEOUT 120 SKIP_RETURN_CODE 77
    ENVIRONMENT "RAYMARCH_TEST_OUTPUT=${raymarch_test_output}")
endforeach ()
set_property(TEST Parity.trunk-ct APPEND PROPERTY LABELS realdata)

# Unit tests of what runs on the CPU. GoogleTests get their labels from
# raymarch_discover_tests (DiscoverTests.cmake).
include(GoogleTest)
include(DiscoverTests.cmake)
add_executable(RayMarchUnitTests
  Cxx/TestBrickLayout.cxx
  Cxx/TestFeatureSelector.cxx
  Cxx/TestGradientTexture.cxx
  Cxx/TestImageMetrics.cxx
  Cxx/TestLabelMapTables.cxx
  Cxx/TestNoiseTexture.cxx
  Cxx/TestOccupancyGrid.cxx
  Cxx/TestPhantomSource.cxx
  Cxx/TestPreIntegrationTable.cxx
  Cxx/TestProgressiveSchedule.cxx
  Cxx/TestRaySetup.cxx
  Cxx/TestShaderComposer.cxx
  Cxx/TestTransferFunctionTable.cxx
  Cxx/TestVolumeTexture.cxx)
target_link_libraries(RayMarchUnitTests PRIVATE RayMarch::Mapper RayMarch::Reference
  GTest::gtest GTest::gtest_main
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::RenderingVolume
  VTK::glew)
raymarch_discover_tests(RayMarchUnitTests unit PROPERTIES TIMEOUT 60)

# The mapper's behaviour in a real window (needs a display: ctest runs under xvfb-run).
add_executable(RayMarchRenderTests Cxx/TestBricks.cxx Cxx/TestMapperBehaviour.cxx
  Cxx/TestMapperFaults.cxx Cxx/TestPieces.cxx Cxx/TestProgressiveRefinement.cxx)
target_link_libraries(RayMarchRenderTests PRIVATE RayMarch::Mapper RayMarch::Reference
  raymarch_test_utilities
  GTest::gtest GTest::gtest_main VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::FiltersSources VTK::glew VTK::opengl)
vtk_module_autoinit(TARGETS RayMarchRenderTests MODULES VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)
raymarch_discover_tests(RayMarchRenderTests render TEST_PREFIX "Render." PROPERTIES TIMEOUT 120)

# Every setting that changes vtkGPUVolumeRayCastMapper's image: ours renders it as VTK or
# refuses it with an error (one case per setting, issue #17).
add_executable(TestVTKSettings Cxx/TestVTKSettings.cxx)
target_link_libraries(TestVTKSettings PRIVATE RayMarch::Mapper RayMarch::Reference
  raymarch_test_utilities
  GTest::gtest GTest::gtest_main VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
  VTK::FiltersSources)
vtk_module_autoinit(TARGETS TestVTKSettings MODULES VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)
raymarch_discover_tests(TestVTKSettings render TEST_PREFIX "Render." PROPERTIES TIMEOUT 60
  ENVIRONMENT "RAYMARCH_TEST_OUTPUT=${raymarch_test_output}")

# Style: every C++ file as clang-format (with .clang-format) would write it.
find_program(CLANG_FORMAT_EXECUTABLE NAMES clang-format clang-format-14)
if (CLANG_FORMAT_EXECUTABLE)
  file(GLOB_RECURSE raymarch_cxx_files CONFIGURE_DEPENDS
    "${PROJECT_SOURCE_DIR}/Mapper/*.h" "${PROJECT_SOURCE_DIR}/Mapper/*.cxx"
    "${PROJECT_SOURCE_DIR}/Reference/*.h" "${PROJECT_SOURCE_DIR}/Reference/*.cxx"
    "${PROJECT_SOURCE_DIR}/Testing/*.h" "${PROJECT_SOURCE_DIR}/Testing/*.cxx"
    "${PROJECT_SOURCE_DIR}/Examples/*.h" "${PROJECT_SOURCE_DIR}/Examples/*.cxx"
    "${PROJECT_SOURCE_DIR}/ParaView/*.h" "${PROJECT_SOURCE_DIR}/ParaView/*.cxx")
  add_test(NAME Style.clang-format
    COMMAND "${CLANG_FORMAT_EXECUTABLE}" --dry-run -Werror ${raymarch_cxx_files})
  set_tests_properties(Style.clang-format PROPERTIES LABELS style TIMEOUT 60)
endif ()
include(Consumer/ConsumerTest.cmake)

# The lab's features: properties that must hold, and comparisons with VTK where it has them.
add_executable(RayMarchLabTests Cxx/TestLabFeatures.cxx)
target_link_libraries(RayMarchLabTests PRIVATE RayMarch::Mapper RayMarch::Reference
  raymarch_test_utilities
  GTest::gtest GTest::gtest_main VTK::RenderingVolumeOpenGL2 VTK::CommonDataModel)
vtk_module_autoinit(TARGETS RayMarchLabTests MODULES VTK::RenderingOpenGL2
  VTK::RenderingVolumeOpenGL2)
raymarch_discover_tests(RayMarchLabTests "render;lab" TEST_PREFIX "Lab." PROPERTIES
  TIMEOUT 180 ENVIRONMENT "RAYMARCH_TEST_OUTPUT=${raymarch_test_output}")

# Regression images of the lab's feature combinations on the trunk CT (baselines looked at).
add_executable(TestLabGallery Cxx/TestLabGallery.cxx)
target_link_libraries(TestLabGallery PRIVATE RayMarch::Mapper RayMarch::Reference
  raymarch_test_utilities
  VTK::IOImage)
target_compile_definitions(TestLabGallery PRIVATE
  RAYMARCH_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Baselines")
vtk_module_autoinit(TARGETS TestLabGallery MODULES VTK::RenderingOpenGL2)
foreach (scene IN ITEMS jitter-clip-tf-iso jitter-clip-iso jitter-clip-tf clip-tf-iso)
  add_test(NAME Gallery.${scene} COMMAND TestLabGallery ${scene})
  set_tests_properties(Gallery.${scene} PROPERTIES
    LABELS "render;lab;realdata;regression" TIMEOUT 120 SKIP_RETURN_CODE 77
    ENVIRONMENT "RAYMARCH_TEST_OUTPUT=${raymarch_test_output}")
endforeach ()

# Python: the wrapped module from Debian's /usr/bin/python3 with pytest.
if (RAYMARCH_WRAP_PYTHON)
  add_executable(RenderPythonScene Cxx/RenderPythonScene.cxx)
  target_link_libraries(RenderPythonScene PRIVATE RayMarch::Mapper RayMarch::Reference
    raymarch_test_utilities)
  vtk_module_autoinit(TARGETS RenderPythonScene MODULES VTK::RenderingOpenGL2)
  add_test(NAME Python.raymarch
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
      "${CMAKE_CURRENT_SOURCE_DIR}/Python")
  set_tests_properties(Python.raymarch PROPERTIES LABELS "python;render" TIMEOUT 120
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/${RAYMARCH_PYTHON_SITE};RAYMARCH_CPP_SCENE=$<TARGET_FILE:RenderPythonScene>")
endif ()
include(Reference.cmake)
include(ParityMatrix.cmake)
include(ExitTests.cmake)
include(RenderCommand.cmake)
include(BenchmarkCommand.cmake)
include(Stability.cmake)
include(Viewer.cmake)
