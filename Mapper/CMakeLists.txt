# The RayMarch::Mapper module: the mapper, the small classes it is made of, and its GLSL.
set(classes
  vtkRayMarchPhantomSource
  vtkRayMarchTissuePreset
  vtkRayMarchVolumeMapper)

set(nowrap_headers
  vtkRayMarchFeatureSet.h)

# Every GLSL file under glsl/ becomes a C string (raymarch_<name>.h / .cxx) at build time.
file(GLOB glsl_files RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS glsl/*.glsl)

set(glsl_sources)
set(glsl_headers)
foreach (glsl_file IN LISTS glsl_files)
  get_filename_component(glsl_name "${glsl_file}" NAME_WE)
  vtk_encode_string(
    INPUT         "${glsl_file}"
    NAME          "raymarch_glsl_${glsl_name}"
    HEADER_OUTPUT glsl_header
    SOURCE_OUTPUT glsl_source)
  list(APPEND glsl_sources "${glsl_source}")
  list(APPEND glsl_headers "${glsl_header}")
endforeach ()

# Plain C++ helpers that VTK's wrappers (Python) cannot and need not reach.
set(nowrap_classes
  vtkRayMarchImageMetrics
  vtkRayMarchNoiseTexture
  vtkRayMarchOccupancyGrid
  vtkRayMarchPreIntegrationTable
  vtkRayMarchRaySetup
  vtkRayMarchReferenceRenderer
  vtkRayMarchShaderComposer
  vtkRayMarchTransferFunctionTable
  vtkRayMarchVolumeTexture)

vtk_module_add_module(RayMarch::Mapper
  CLASSES         ${classes}
  NOWRAP_CLASSES  ${nowrap_classes}
  NOWRAP_HEADERS  ${nowrap_headers}
  SOURCES         ${glsl_sources}
  PRIVATE_HEADERS ${glsl_headers})
