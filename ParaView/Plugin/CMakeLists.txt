# The plugin: the representation module and the mapper's own module (../../Mapper), compiled
# against ParaView's VTK 9.2.
paraview_add_plugin(RayMarch
  VERSION "0.1"
  MODULES RayMarch::Mapper RayMarch::Representation
  MODULE_FILES
    "${CMAKE_CURRENT_SOURCE_DIR}/../../Mapper/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  XML_DOCUMENTATION OFF)
