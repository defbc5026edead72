#!/usr/bin/env python3
"""Render a CT volume to a PNG from VTK's Python with vtkRayMarchVolumeMapper, or side by
side with VTK's vtkGPUVolumeRayCastMapper (same property, step and camera).

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \
        Examples/Python/render_ct.py build/Data/cranium/cranium.mhd cranium.png [--side-by-side]

Input: .mhd/.mha, .nii/.nii.gz, .vti (the default is the converted Debian cranium CT).
Exit status: 0 success, 1 runtime error, 2 usage error.
"""
import argparse
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkIOImage import vtkMetaImageReader, vtkNIFTIImageReader, vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.vtkRenderingCore import (
    vtkColorTransferFunction,
    vtkRenderer,
    vtkRenderWindow,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401 (VTK's GPU mapper factory)
from vtkmodules.vtkRenderingVolume import vtkGPUVolumeRayCastMapper

from raymarch import vtkRayMarchVolumeMapper

# Bone and skin in Hounsfield units: air transparent, soft tissue faint, bone opaque.
# (HU, r, g, b, opacity per mm)
CT_BONE_SKIN = [
    (-1000, 0.00, 0.00, 0.00, 0.000),
    (-500, 0.00, 0.00, 0.00, 0.000),
    (-300, 0.55, 0.25, 0.15, 0.000),
    (-100, 0.88, 0.60, 0.48, 0.004),
    (60, 0.80, 0.35, 0.30, 0.008),
    (180, 0.90, 0.80, 0.65, 0.020),
    (300, 1.00, 0.95, 0.85, 0.600),
    (700, 1.00, 1.00, 0.95, 0.850),
    (1500, 1.00, 1.00, 1.00, 0.950),
]


def read(path):
    lower = path.lower()
    if lower.endswith((".mhd", ".mha")):
        reader = vtkMetaImageReader()
    elif lower.endswith((".nii", ".nii.gz")):
        reader = vtkNIFTIImageReader()
    elif lower.endswith(".vti"):
        reader = vtkXMLImageDataReader()
    else:
        raise ValueError("unknown volume format: %s (.mhd .mha .nii .nii.gz .vti)" % path)
    if not os.path.isfile(path):
        raise FileNotFoundError("no such file: %s (run ./setup.sh for the default CT)" % path)
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    if image.GetNumberOfPoints() == 0 or image.GetPointData().GetScalars() is None:
        raise ValueError("could not read a volume from %s" % path)
    return image


def ct_property():
    color, opacity = vtkColorTransferFunction(), vtkPiecewiseFunction()
    for hu, r, g, b, a in CT_BONE_SKIN:
        color.AddRGBPoint(hu, r, g, b)
        opacity.AddPoint(hu, a)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    return prop


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("input", nargs="?", default="build/Data/cranium/cranium.mhd")
    parser.add_argument("output", nargs="?", default="cranium-python.png")
    parser.add_argument("--side-by-side", action="store_true",
                        help="left: vtkRayMarchVolumeMapper, right: vtkGPUVolumeRayCastMapper")
    parser.add_argument("--size", type=int, default=384, help="height in pixels (64..4096)")
    args = parser.parse_args(argv)
    if not 64 <= args.size <= 4096:
        parser.error("--size must be in 64..4096")
    try:
        image = read(args.input)
    except (OSError, ValueError) as error:
        print("render_ct: error: %s" % error, file=sys.stderr)
        return 1

    step = 0.5 * min(abs(s) for s in image.GetSpacing())
    prop = ct_property()
    ours = vtkRayMarchVolumeMapper()
    ours.SetInputData(image)
    ours.SetSampleDistance(step)
    ours.SetMaximumNumberOfSamples(0)
    mappers = [ours]
    if args.side_by_side:
        theirs = vtkGPUVolumeRayCastMapper()
        theirs.SetInputData(image)
        theirs.SetAutoAdjustSampleDistances(0)
        theirs.SetSampleDistance(step)
        mappers.append(theirs)

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(0)
    window.SetSize(args.size * len(mappers), args.size)
    renderers = []
    for i, mapper in enumerate(mappers):
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        renderer = vtkRenderer()
        renderer.SetViewport(i / len(mappers), 0, (i + 1) / len(mappers), 1)
        renderer.AddVolume(volume)
        renderer.ResetCamera()
        camera = renderer.GetActiveCamera()
        camera.Elevation(-90)  # look at the face (+y is the front in these CTs)
        camera.OrthogonalizeViewUp()
        camera.Azimuth(180)
        camera.Azimuth(-30)
        renderer.ResetCameraClippingRange()
        if renderers:  # the same camera in every viewport
            renderer.SetActiveCamera(renderers[0].GetActiveCamera())
        renderers.append(renderer)
        window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputData(grab.GetOutput())
    writer.Write()
    if writer.GetErrorCode() != 0:
        print("render_ct: error: cannot write %s" % args.output, file=sys.stderr)
        return 1
    print("output: %s" % os.path.abspath(args.output))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
