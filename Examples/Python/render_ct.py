#!/usr/bin/env python3
"""Render a CT volume to a PNG from VTK's Python with vtkRayMarchVolumeMapper, or side by side
with VTK's vtkGPUVolumeRayCastMapper (same property, step and camera).

    PYTHONPATH=build/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \\
        Examples/Python/render_ct.py [INPUT] [OUTPUT.png] [--side-by-side] [--size N]

INPUT: .mhd/.mha, .nii/.nii.gz or .vti with one scalar component and at least 2 points along
each axis; default build/Data/cranium/cranium.mhd of this repository (the Debian cranium CT
that ./setup.sh converts). OUTPUT: default build/cranium-python.png of this repository.
Exit status: 0 success, 1 runtime error (a file that cannot be read or written), 2 usage error.
"""
import argparse
import gzip
import os
import struct
import sys

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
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

# This script is Examples/Python/render_ct.py: its defaults are in the repository's build/,
# wherever it is run from.
REPOSITORY = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DEFAULT_INPUT = os.path.join(REPOSITORY, "build", "Data", "cranium", "cranium.mhd")
DEFAULT_OUTPUT = os.path.join(REPOSITORY, "build", "cranium-python.png")
MIN_POINTS = 2  # along each axis: a single point or slice has no extent to march through
# The NIfTI datatypes VTK 9.1's reader knows: on any other it reads past its table (a crash).
NIFTI_DATATYPES = {2, 4, 8, 16, 32, 64, 128, 256, 512, 768, 1024, 1280, 1792, 2304}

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


class ReaderErrors:
    """The first error (or warning) a reader reports; observed, VTK does not print it."""

    def __init__(self, reader):
        self.first = None
        reader.AddObserver(vtkCommand.ErrorEvent, self.keep)
        reader.AddObserver(vtkCommand.WarningEvent, self.keep)

    @calldata_type(VTK_STRING)
    def keep(self, caller, event, message):
        if self.first is None:
            # VTK's text is "ERROR: In file.cxx, line N\nvtkClass (0x...): message": the last line.
            lines = [line for line in str(message).splitlines() if line.strip()]
            self.first = lines[-1].split("): ", 1)[-1] if lines else "unknown error"


def metaimage_data_problem(path, expected_bytes):
    """For an uncompressed MetaImage whose voxels are one raw file (or follow its header):
    a message when they hold fewer than expected_bytes, else None (MetaIO only prints it)."""
    fields = {}
    with open(path, "rb") as header:
        for raw in header:
            key, sep, value = raw.decode("latin-1").partition("=")
            if sep:
                fields[key.strip().lower()] = value.strip()
            if key.strip().lower() == "elementdatafile":
                data_start = header.tell()
                break
    data = fields.get("elementdatafile", "")
    if fields.get("compresseddata", "").lower() == "true" or not data or " " in data:
        return None
    skip = int(fields.get("headersize", "0") or 0)
    if data.lower() == "local":
        data, skip = path, (skip if skip > 0 else data_start)
    else:
        data = os.path.join(os.path.dirname(path), data)
    available = max(0, os.path.getsize(data) - skip) if os.path.isfile(data) else 0
    if available < expected_bytes:
        return "the data in %s is short: %d bytes, %d expected" % (data, available, expected_bytes)
    return None


def nifti_datatype_problem(path):
    """A message when the NIfTI-1 or -2 header at path (plain or gzip) is cut short or has a
    datatype VTK's reader does not know, else None."""
    with (gzip.open if path.lower().endswith(".gz") else open)(path, "rb") as nifti:
        header = nifti.read(540)
    version2 = header[4:7] in (b"n+2", b"ni2")
    offset = 12 if version2 else 70  # datatype (int16) in NIfTI-2 and NIfTI-1
    if len(header) < (540 if version2 else 348):
        return "the NIfTI header is cut short: %d bytes" % len(header)
    little = struct.unpack("<i", header[:4])[0] in (348, 540)  # sizeof_hdr
    datatype = struct.unpack("<h" if little else ">h", header[offset:offset + 2])[0]
    if datatype not in NIFTI_DATATYPES:
        return "NIfTI header: datatype = %d is not a data type VTK's NIfTI reader knows" % datatype
    return None


def read(path):
    """The volume at path, or an exception (OSError, ValueError) saying why not."""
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
    where = "cannot read volume %s: " % path
    if hasattr(reader, "CanReadFile") and not reader.CanReadFile(path):
        raise ValueError(where + "not a valid %s file" % reader.GetDescriptiveName())
    if isinstance(reader, vtkNIFTIImageReader):
        try:
            problem = nifti_datatype_problem(path)
        except EOFError as error:  # a gzip stream cut short
            problem = "the gzip stream is damaged (%s)" % error
        if problem:
            raise ValueError(where + problem)
    errors = ReaderErrors(reader)
    reader.SetFileName(path)
    reader.Update()
    if errors.first is not None:
        raise ValueError(where + errors.first)
    image = reader.GetOutput()
    scalars = image.GetPointData().GetScalars()
    if image.GetNumberOfPoints() == 0 or scalars is None:
        raise ValueError(where + "no voxels with point scalars")
    if scalars.GetNumberOfComponents() != 1:
        raise ValueError(where + "%d components, 1 is needed" % scalars.GetNumberOfComponents())
    if isinstance(reader, vtkMetaImageReader):
        short = metaimage_data_problem(path, image.GetNumberOfPoints() * scalars.GetDataTypeSize())
        if short:
            raise ValueError(where + short)
    dims = image.GetDimensions()
    if min(dims) < MIN_POINTS:
        raise ValueError("cannot render volume %s: the volume is %d x %d x %d points: rendering "
                         "needs at least %d along each axis" % ((path,) + dims + (MIN_POINTS,)))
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
    summary, _, details = __doc__.partition("\n\n")
    parser = argparse.ArgumentParser(
        prog="render_ct.py", description=summary, epilog=details,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("input", nargs="?", default=DEFAULT_INPUT,
                        help="the volume (default: %(default)s)")
    parser.add_argument("output", nargs="?", default=DEFAULT_OUTPUT,
                        help="the PNG to write, in an existing folder (default: %(default)s)")
    parser.add_argument("--side-by-side", action="store_true",
                        help="left: vtkRayMarchVolumeMapper, right: vtkGPUVolumeRayCastMapper")
    parser.add_argument("--size", type=int, default=384, help="height in pixels (64..4096)")
    args = parser.parse_args(argv)
    if not 64 <= args.size <= 4096:
        parser.error("--size must be in 64..4096")
    try:
        folder = os.path.dirname(os.path.abspath(args.output))
        if not os.path.isdir(folder):
            raise FileNotFoundError("cannot write %s: no folder %s" % (args.output, folder))
        image = read(args.input)
    except (OSError, ValueError) as error:
        print("render_ct: error: %s" % error, file=sys.stderr)
        return 1

    step = 0.5 * min(abs(s) for s in image.GetSpacing())
    prop = ct_property()
    ours = vtkRayMarchVolumeMapper()
    ours.SetInputData(image)
    ours.SetAutoAdjustSampleDistances(0)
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
