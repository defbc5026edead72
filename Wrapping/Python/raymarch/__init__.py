"""vtkRayMarch for VTK's Python: a GPU ray-marching volume mapper, and what validates it.

    from vtkmodules.vtkRenderingVolume import vtkVolume
    from raymarch import vtkRayMarchVolumeMapper

    mapper = vtkRayMarchVolumeMapper()       # instead of vtkGPUVolumeRayCastMapper
    mapper.SetAutoAdjustSampleDistances(0)   # as VTK: on means a step of one voxel
    mapper.SetSampleDistance(0.5)

The classes come from two compiled modules made by VTK's own wrapping
(vtk_module_wrap_python), one per VTK module: raymarch.vtkRayMarchMapper (the mapper) and
raymarch.vtkRayMarchReference (the CPU reference renderer, the analytic phantom, the lab's
tissue preset). They need Debian's VTK bindings (python3-vtk9).
"""
# The VTK modules the classes derive from, or take as arguments, must be imported first.
import vtkmodules.vtkCommonCore  # noqa: F401
import vtkmodules.vtkCommonDataModel  # noqa: F401
import vtkmodules.vtkCommonExecutionModel  # noqa: F401
import vtkmodules.vtkCommonMath  # noqa: F401
import vtkmodules.vtkRenderingCore  # noqa: F401
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window factory)
import vtkmodules.vtkRenderingVolume  # noqa: F401

from .vtkRayMarchMapper import vtkRayMarchVolumeMapper  # noqa: F401
from .vtkRayMarchReference import (  # noqa: F401
    vtkRayMarchPhantomSource,
    vtkRayMarchReferenceRenderer,
    vtkRayMarchTissuePreset,
)

__all__ = [
    "vtkRayMarchPhantomSource",
    "vtkRayMarchReferenceRenderer",
    "vtkRayMarchTissuePreset",
    "vtkRayMarchVolumeMapper",
]
