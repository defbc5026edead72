# raymarch-compare: one scene rendered by vtkRayMarchVolumeMapper and by VTK's
# vtkGPUVolumeRayCastMapper in the same window, compared pixel by pixel (PNGs, a heat map,
# the figures as text and JSON). The parity matrix (Testing/ParityMatrix.cmake) and the
# report (Testing/generate-parity-report.sh) run it.
# raymarch-compare.cxx holds main() and lists which file holds what.
add_executable(raymarch-compare
  raymarch-compare.cxx
  CompareActors.cxx
  CompareCommon.h
  CompareComponents.cxx
  CompareOptions.cxx
  CompareOutput.cxx
  CompareRun.cxx
  CompareScene.cxx
  CompareSettings.cxx)
target_link_libraries(raymarch-compare
  PRIVATE
    raymarch_examples_common
    RayMarch::Mapper
    RayMarch::Reference
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::FiltersSources
    VTK::IOImage
    VTK::ImagingCore
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2
    VTK::glew
    VTK::opengl)
vtk_module_autoinit(
  TARGETS raymarch-compare
  MODULES
    VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2)
install(TARGETS raymarch-compare RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
