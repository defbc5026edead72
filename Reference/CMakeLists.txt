# The RayMarch::Reference module: what checks and demonstrates RayMarch::Mapper without being
# part of it. None of it uses the mapper's code (the reference renderer is independent of it
# on purpose), so the module depends on VTK only.
#   vtkRayMarchReferenceRenderer  the CPU reference renderer, double precision
#   vtkRayMarchPhantomSource      an analytic CT-like phantom (exact answers for tests)
#   vtkRayMarchTissuePreset       the lab's tissue table, and the same preset as a property
#   vtkRayMarchImageMetrics       PSNR, RMSE, max difference, SSIM, heat map (C++ only: a
#                                 plain class with a result struct, nothing to wrap)
set(classes
  vtkRayMarchPhantomSource
  vtkRayMarchReferenceRenderer
  vtkRayMarchTissuePreset)

set(nowrap_classes
  vtkRayMarchImageMetrics)

# The reference renderer's own parts (vtkRayMarchReferenceInternals.h lists them).
set(reference_sources
  vtkRayMarchReferenceInternals.cxx
  vtkRayMarchReferenceTrace.cxx)

vtk_module_add_module(RayMarch::Reference
  CLASSES         ${classes}
  NOWRAP_CLASSES  ${nowrap_classes}
  SOURCES         ${reference_sources}
  PRIVATE_HEADERS vtkRayMarchReferenceInternals.h)
