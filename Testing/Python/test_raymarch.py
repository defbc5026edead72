"""vtkRayMarch from VTK's Python: import, every public setting, a rendered frame that equals
the C++ render of the same scene, wrong argument types raising TypeError, and the reference
renderer's result against the analytic answer.

Run by ctest (label "python") with Debian's /usr/bin/python3 and PYTHONPATH set to the build
tree's lib/python3/dist-packages; RAYMARCH_CPP_SCENE names the C++ renderer of the scene.
"""
import os
import subprocess
import sys
import tempfile

import pytest

from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPlane
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkRenderingCore import (
    vtkCamera,
    vtkColorTransferFunction,
    vtkRenderer,
    vtkRenderWindow,
    vtkVolume,
    vtkVolumeProperty,
    vtkWindowToImageFilter,
)
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

import raymarch
from raymarch import (
    vtkRayMarchPhantomSource,
    vtkRayMarchReferenceRenderer,
    vtkRayMarchTissuePreset,
    vtkRayMarchVolumeMapper,
)


def test_import_and_class_names():
    assert vtkRayMarchVolumeMapper().GetClassName() == "vtkRayMarchVolumeMapper"
    assert vtkRayMarchVolumeMapper().IsA("vtkVolumeMapper")
    assert vtkRayMarchPhantomSource().IsA("vtkImageAlgorithm")
    assert vtkRayMarchReferenceRenderer().IsA("vtkObject")
    assert set(raymarch.__all__) >= {
        "vtkRayMarchVolumeMapper",
        "vtkRayMarchPhantomSource",
        "vtkRayMarchReferenceRenderer",
        "vtkRayMarchTissuePreset",
    }
    # Two compiled modules: the mapper's and the validation module's.
    assert vtkRayMarchVolumeMapper.__module__ == "raymarch.vtkRayMarchMapper"
    assert vtkRayMarchReferenceRenderer.__module__ == "raymarch.vtkRayMarchReference"


# Every public setting of the mapper with a value to set and the value to read back.
SETTINGS = [
    ("SampleDistance", 0.25, 0.25),
    ("MaximumNumberOfSamples", 1000, 1000),
    ("AutoAdjustSampleDistances", 0, 0),
    ("Classification", vtkRayMarchVolumeMapper.LOOKUP_TABLE, 2),
    ("LookupTableInterpolation", 1, 1),
    ("Compositing", vtkRayMarchVolumeMapper.FIRST_ORDER, 1),
    ("UseJittering", 1, 1),
    ("JitterNoise", vtkRayMarchVolumeMapper.WHITE_NOISE, 1),
    ("JitterRotation", 0.5, 0.5),
    ("IsoSurfaceModel", vtkRayMarchVolumeMapper.LAB_ISOSURFACE, 1),
    ("GradientStep", 0.5, 0.5),
    ("ClipMode", vtkRayMarchVolumeMapper.CLIP_WEDGE, 1),
    ("VTKCompatible", 0, 0),
    ("BlendMode", vtkRayMarchVolumeMapper.ISOSURFACE_BLEND, 5),
    ("ProgressiveRefinement", 1, 1),
    ("ProgressiveFrames", 32, 32),
    ("ProgressiveFirstStep", 2.0, 2.0),
    ("MaskType", vtkRayMarchVolumeMapper.BinaryMaskType, 0),
    ("MaskBlendFactor", 0.25, 0.25),
    ("MaximumBrickSize", 256, 256),
    ("GPUMemoryBudget", 1 << 30, 1 << 30),
]


@pytest.mark.parametrize("name,value,expected", SETTINGS)
def test_every_setting_round_trips(name, value, expected):
    mapper = vtkRayMarchVolumeMapper()
    getattr(mapper, "Set" + name)(value)
    assert getattr(mapper, "Get" + name)() == pytest.approx(expected)


def test_clamped_settings_stay_in_range():
    mapper = vtkRayMarchVolumeMapper()
    mapper.SetGradientStep(0.0)  # clamped, documented: [1e-6, 1000]
    assert mapper.GetGradientStep() == pytest.approx(1e-6)
    mapper.SetClassification(99)
    assert mapper.GetClassification() == vtkRayMarchVolumeMapper.LOOKUP_TABLE
    mapper.SetSampleDistance(-1.0)
    assert mapper.GetSampleDistance() > 0.0
    mapper.SetProgressiveFrames(0)  # at least one frame
    assert mapper.GetProgressiveFrames() == 1
    mapper.SetProgressiveFirstStep(-1.0)  # refused with an error: stays 0 (no preview)
    assert mapper.GetProgressiveFirstStep() == 0.0
    assert mapper.GetProgressiveFrameCount() == 0
    assert vtkRayMarchVolumeMapper.ProgressiveRefinementConvergedEvent > 1000  # UserEvent + n


def test_object_settings():
    mapper = vtkRayMarchVolumeMapper()
    table = vtkFloatArray()
    vtkRayMarchTissuePreset.FillLookupTable(table, 100)
    assert table.GetNumberOfTuples() == 100
    assert table.GetTuple4(0) == (1.0, 0.0, 0.0, 0.5)
    mapper.SetLookupTable(table)
    assert mapper.GetLookupTable() is table
    noise = vtkImageData()
    noise.SetDimensions(4, 4, 1)
    mapper.SetJitterNoiseImage(noise)
    assert mapper.GetJitterNoiseImage() is noise
    assert mapper.GetMaskType() == vtkRayMarchVolumeMapper.LabelMapMaskType  # VTK's default
    mapper.SetMaskTypeToBinary()
    assert mapper.GetMaskType() == vtkRayMarchVolumeMapper.BinaryMaskType
    mask = vtkImageData()
    mapper.SetMaskInput(mask)
    assert mapper.GetMaskInput() is mask
    mapper.SetMaskBlendFactor(2.0)  # clamped to [0, 1], as VTK's
    assert mapper.GetMaskBlendFactor() == pytest.approx(1.0)
    plane = vtkPlane()
    mapper.AddClippingPlane(plane)
    assert mapper.GetNumberOfClippingPlanes() == 1
    prop = vtkVolumeProperty()
    vtkRayMarchTissuePreset.ApplyToProperty(prop, (0.0, 100.0))
    assert prop.GetScalarOpacity().GetValue(10.0) == pytest.approx(0.5)


@pytest.mark.parametrize(
    "call",
    [
        lambda m: m.SetSampleDistance("far"),
        lambda m: m.SetLookupTable("table"),
        lambda m: m.SetJitterNoiseImage(vtkPlane()),
        lambda m: m.SetClassification(None),
    ],
)
def test_wrong_argument_types_raise_type_error(call):
    with pytest.raises(TypeError):
        call(vtkRayMarchVolumeMapper())


def render_scene():
    """The scene of Testing/Cxx/RenderPythonScene.cxx, built from Python."""
    phantom = vtkRayMarchPhantomSource()
    phantom.SetDimensions(40, 40, 40)
    color = vtkColorTransferFunction()
    color.AddRGBPoint(-1024, 0.0, 0.0, 0.0)
    color.AddRGBPoint(3071, 1.0, 0.9, 0.8)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(-1024, 0.0)
    opacity.AddPoint(3071, 0.4)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    mapper = vtkRayMarchVolumeMapper()
    mapper.SetInputConnection(phantom.GetOutputPort())
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(0.5)
    volume = vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(volume)
    window = vtkRenderWindow()
    window.SetSize(96, 96)
    window.SetMultiSamples(0)
    window.SetOffScreenRendering(1)
    window.AddRenderer(renderer)
    renderer.ResetCamera()
    renderer.GetActiveCamera().Azimuth(30)
    renderer.GetActiveCamera().Elevation(20)
    renderer.ResetCameraClippingRange()
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.Update()
    return pixels(grab.GetOutput())


def pixels(image):
    """The image's 8-bit values as a list (no numpy needed)."""
    scalars = image.GetPointData().GetScalars()
    return [int(scalars.GetValue(i)) for i in range(scalars.GetNumberOfValues())]


def test_python_render_equals_cpp_render():
    renderer = os.environ.get("RAYMARCH_CPP_SCENE")
    if not renderer:
        pytest.skip("RAYMARCH_CPP_SCENE is not set (run through ctest)")
    ours = render_scene()
    assert sum(1 for v in ours if v > 0) > 0.05 * len(ours), "the Python render is empty"
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "cpp.png")
        subprocess.run([renderer, path], check=True)
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        cpp = pixels(reader.GetOutput())
    assert len(cpp) == len(ours)
    largest = max(abs(a - b) for a, b in zip(cpp, ours))
    assert largest == 0, "largest difference %d" % largest


def test_reference_renderer_result_is_the_analytic_answer():
    """A constant medium of opacity a per unit distance, seen through 8 units of it (a 9^3
    block, spacing 1, parallel camera along z): every pixel's alpha is 1 - (1 - a)^8 and its
    premultiplied white colour the same; the 8-bit image rounds that over black."""
    a = 0.1
    block = vtkImageData()
    block.SetDimensions(9, 9, 9)
    values = vtkFloatArray()
    values.SetNumberOfTuples(9 * 9 * 9)
    values.Fill(100.0)
    block.GetPointData().SetScalars(values)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(0.0, a)
    opacity.AddPoint(200.0, a)
    color = vtkColorTransferFunction()
    color.AddRGBPoint(0.0, 1.0, 1.0, 1.0)
    color.AddRGBPoint(200.0, 1.0, 1.0, 1.0)
    prop = vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    camera = vtkCamera()
    camera.ParallelProjectionOn()
    camera.SetPosition(4.0, 4.0, 100.0)
    camera.SetFocalPoint(4.0, 4.0, 4.0)
    camera.SetViewUp(0.0, 1.0, 0.0)
    camera.SetParallelScale(2.0)  # the view spans x, y in [2, 6]: every ray crosses the block
    camera.SetClippingRange(1.0, 200.0)

    reference = vtkRayMarchReferenceRenderer()
    reference.SetInputData(block)
    reference.SetProperty(prop)
    reference.SetCamera(camera)
    reference.SetImageSize(8, 8)
    assert reference.Render()

    expected = 1.0 - (1.0 - a) ** 8
    rgba = reference.GetRGBAImage()
    assert rgba.GetDimensions() == (8, 8, 1)
    scalars = rgba.GetPointData().GetScalars()
    assert scalars.GetNumberOfComponents() == 4
    for pixel in range(64):
        for c in range(4):
            assert abs(scalars.GetComponent(pixel, c) - expected) < 1e-6
    rgb = pixels(reference.GetRGBImage())
    assert rgb == [int(expected * 255.0 + 0.5)] * (3 * 64)


EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "Examples", "Python", "render_ct.py")


def test_example_script_renders_side_by_side_and_refuses_missing_input():
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

    with tempfile.TemporaryDirectory() as folder:
        phantom = vtkRayMarchPhantomSource()
        phantom.SetDimensions(32, 32, 32)
        writer = vtkXMLImageDataWriter()
        writer.SetFileName(os.path.join(folder, "phantom.vti"))
        writer.SetInputConnection(phantom.GetOutputPort())
        writer.Write()
        out = os.path.join(folder, "out.png")
        done = subprocess.run(
            [sys.executable, EXAMPLE, os.path.join(folder, "phantom.vti"), out,
             "--side-by-side", "--size", "64"], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        reader = vtkPNGReader()
        reader.SetFileName(out)
        reader.Update()
        assert reader.GetOutput().GetDimensions()[:2] == (128, 64)
        missing = subprocess.run([sys.executable, EXAMPLE, os.path.join(folder, "none.mhd")],
                                 capture_output=True, text=True)
        assert missing.returncode == 1
        assert "no such file" in missing.stderr
