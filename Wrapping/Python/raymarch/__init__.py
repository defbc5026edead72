"""vtkRayMarch for VTK's Python: a GPU ray-marching volume mapper.

    from vtkmodules.vtkRenderingVolume import vtkVolume
    from raymarch import vtkRayMarchVolumeMapper

    mapper = vtkRayMarchVolumeMapper()       # instead of vtkGPUVolumeRayCastMapper
    mapper.SetSampleDistance(0.5)

The classes come from the compiled module raymarch.vtkRayMarchMapper, made by VTK's own
wrapping (vtk_module_wrap_python); it needs Debian's VTK bindings (python3-vtk9).
"""
# The VTK modules the mapper's classes derive from must be imported first.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window factory)
import vtkmodules.vtkRenderingVolume  # noqa: F401

from .vtkRayMarchMapper import (  # noqa: F401
    vtkRayMarchPhantomSource,
    vtkRayMarchTissuePreset,
    vtkRayMarchVolumeMapper,
)

__all__ = ["vtkRayMarchPhantomSource", "vtkRayMarchTissuePreset", "vtkRayMarchVolumeMapper"]
