# raymarch-render: one volume -> one PNG, with vtkRayMarchVolumeMapper or VTK's GPU mapper.
add_executable(raymarch-render raymarch-render.cxx)
target_link_libraries(raymarch-render
  PRIVATE
    raymarch_examples_common
    RayMarch::Mapper
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::IOImage
    VTK::RenderingCore
    VTK::RenderingOpenGL2
    VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2
    VTK::InteractionStyle)
vtk_module_autoinit(
  TARGETS raymarch-render
  MODULES
    VTK::RenderingOpenGL2
    VTK::RenderingVolumeOpenGL2
    VTK::InteractionStyle)
install(TARGETS raymarch-render RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
