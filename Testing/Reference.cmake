# Unit tests of vtkRayMarchReferenceRenderer, the CPU reference the benchmark measures the GPU
# mappers against (analytic answers on the phantom, a ramp and a uniform block). CPU only, no
# window; each case its own ctest, labels "unit;reference". Included from
# Testing/CMakeLists.txt (after DiscoverTests.cmake).
add_executable(RayMarchReferenceTests Cxx/TestReferenceRenderer.cxx)
target_link_libraries(RayMarchReferenceTests PRIVATE RayMarch::Reference GTest::gtest
  GTest::gtest_main VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::RenderingCore
  VTK::RenderingVolume)
raymarch_discover_tests(RayMarchReferenceTests "unit;reference" PROPERTIES TIMEOUT 60)
