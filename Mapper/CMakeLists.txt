# The RayMarch::Mapper module: the mapper, the small classes it is made of, and its GLSL.
# Only vtkRayMarchVolumeMapper is public (installed, wrapped for Python): it is all a mapper
# user needs.
set(classes
  vtkRayMarchVolumeMapper)

# The classes the mapper is made of: private, neither installed nor wrapped. The project's
# own unit tests and benchmark include their headers from this folder, which
# vtk_module_add_module puts on the module's build-tree include path (BUILD_INTERFACE only;
# the installed package's include path has only the public headers), and link their symbols
# from the module's library (each keeps VTKRAYMARCHMAPPER_EXPORT). No second compilation
# of them, no object library: the tests check the very code the mapper runs.
set(private_classes
  vtkRayMarchBrickImages
  vtkRayMarchBrickResolve
  vtkRayMarchBrickLayout
  vtkRayMarchCellLattice
  vtkRayMarchComponentTables
  vtkRayMarchContextResources
  vtkRayMarchFeatureSelector
  vtkRayMarchFrameSignature
  vtkRayMarchGradientOpacityTable
  vtkRayMarchGradientTexture
  vtkRayMarchLabelMapTables
  vtkRayMarchLighting
  vtkRayMarchNoiseTexture
  vtkRayMarchOccupancyGrid
  vtkRayMarchOpaqueDepth
  vtkRayMarchPreIntegrationTable
  vtkRayMarchProgressiveRefinement
  vtkRayMarchProxyQuad
  vtkRayMarchRaySetup
  vtkRayMarchReducedImage
  vtkRayMarchShaderComposer
  vtkRayMarchTransferFunction2DTable
  vtkRayMarchTransferFunctionTable
  vtkRayMarchVolumeTexture)

set(private_headers
  vtkRayMarchColumnMajor.h
  vtkRayMarchFeatureSet.h
  vtkRayMarchTableTexture.h
  vtkRayMarchTexture3D.h)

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

vtk_module_add_module(RayMarch::Mapper
  CLASSES         ${classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES         ${glsl_sources}
  PRIVATE_HEADERS ${private_headers} ${glsl_headers})
