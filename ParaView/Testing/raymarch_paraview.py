"""Render image data with the RayMarch plugin's representation in ParaView, save a PNG.

Run by pvpython or pvbatch (under mpiexec: the data is split across the ranks), or by
pvpython connected to a pvserver (--server host:port). Used by the ctests of the label
"paraview" (run-paraview-test.sh) and for the README's screenshot.

  raymarch_paraview.py --plugin RayMarch.so --output out.png
      [--representation "Ray March Volume" | Volume] [--ct cranium.mhd] [--size 256]
      [--server localhost:11111] [--check-ranks N] [--jitter] [--shade] [--step S] [--front]
      [--bricks N]
"""
import sys

# pvpython puts //lib/python3/dist-packages (where Debian's python3-vtk9 sits, found beside
# ParaView's libraries) before PYTHONPATH: ParaView's own vtkmodules must come first.
sys.path = [p for p in sys.path if p != "//lib/python3/dist-packages"]

import argparse  # noqa: E402

from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F401,F403

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--output", required=True)
parser.add_argument("--representation", default="Ray March Volume")
parser.add_argument("--ct", help="a MetaImage CT (default: a 41^3 wavelet)")
parser.add_argument("--size", type=int, default=256)
parser.add_argument("--server", help="host:port of a pvserver to render on")
parser.add_argument("--check-ranks", type=int, default=0,
                    help="fail unless the data is split across this many ranks")
parser.add_argument("--jitter", action="store_true", help="the representation's jittering on")
parser.add_argument("--shade", action="store_true", help="shaded (the volume property's Shade)")
parser.add_argument("--front", action="store_true",
                    help="look at the data's +y side, z up (the CT's face), not obliquely")
parser.add_argument("--bricks", type=int, default=0,
                    help="the representation's RayMarchMaximumBrickSize (each rank's piece "
                    "in bricks of at most that many points a side)")
parser.add_argument("--step", type=float, default=0.0,
                    help="a fixed sample distance (AutoAdjustSampleDistances off): the step "
                    "then does not follow each rank's own frame time")
args = parser.parse_args()

if args.server:
    host, port = args.server.rsplit(":", 1)
    Connect(host, int(port))
# The representation's proxy lives on the client and on the server: load it on both.
LoadPlugin(args.plugin, remote=False, ns=globals())
if args.server:
    LoadPlugin(args.plugin, remote=True, ns=globals())

if args.ct:
    source = OpenDataFile(args.ct)
    array = "MetaImage"
else:
    source = Wavelet(WholeExtent=[-20, 20, -20, 20, -20, 20])
    array = "RTData"

view = CreateView("RenderView")
view.ViewSize = [args.size, args.size]
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
# FXAA (on in ParaView's default settings) is applied to volumes only across ranks: in one
# process VTK 9.2's vtkOpenGLRenderer runs it before the volumes, across ranks
# vtkSynchronizedRenderers::PushImageToScreen runs it on the composited image, so it would
# blur the volume's silhouette at 2 ranks and not at 1 (52.1 dB instead of 63.9, README).
view.UseFXAA = 0
display = Show(source, view)
available = display.GetProperty("Representation").Available
if args.representation not in available:
    sys.exit("FAIL: no representation '%s' among %s" % (args.representation, available))
display.SetRepresentationType(args.representation)
if args.representation == "Ray March Volume":
    # The mapper's settings as the representation's properties (the README lists them).
    for name in ("RayMarchSampleDistance", "RayMarchAutoAdjustSampleDistances",
                 "RayMarchJittering", "RayMarchJitterNoise", "RayMarchPreIntegration",
                 "RayMarchEmptySpaceSkipping", "RayMarchInteriorEmptySpaceSkipping",
                 "RayMarchAutomaticEmptySpaceSkipping", "RayMarchTableLookup",
                 "RayMarchMaximumBrickSize", "RayMarchGPUMemoryBudget",
                 "RayMarchProgressiveRefinement",
                 "RayMarchProgressiveFrames", "RayMarchProgressiveHalvings"):
        if display.GetProperty(name) is None:
            sys.exit("FAIL: the representation has no property %s" % name)
ColorBy(display, ("POINTS", array))
display.RescaleTransferFunctionToDataRange(False, True)
if args.ct:
    # Soft tissue faint, bone opaque (Hounsfield units).
    color = GetColorTransferFunction(array)
    color.ApplyPreset("Grayscale", True)
    color.RescaleTransferFunction(-1000.0, 2000.0)
    opacity = GetOpacityTransferFunction(array)
    opacity.Points = [-1000.0, 0.0, 0.5, 0.0, 150.0, 0.0, 0.5, 0.0,
                      400.0, 0.15, 0.5, 0.0, 2000.0, 0.8, 0.5, 0.0]
if args.jitter:
    display.RayMarchJittering = 1
if args.shade:
    display.Shade = 1
if args.bricks:
    display.RayMarchMaximumBrickSize = args.bricks
if args.step > 0.0:
    display.RayMarchAutoAdjustSampleDistances = 0
    display.RayMarchSampleDistance = args.step

if args.check_ranks:
    info = source.GetDataInformation()
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    if args.server:
        ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    if ranks != args.check_ranks:
        sys.exit("FAIL: %d ranks hold the data, %d expected" % (ranks, args.check_ranks))

view.ResetCamera()
camera = view.GetActiveCamera()
if args.front:
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetPosition(0.0, 1.0, 0.0)
    camera.SetViewUp(0.0, 0.0, 1.0)
    camera.Azimuth(-25.0)
    camera.Elevation(10.0)
else:
    camera.Azimuth(30.0)
    camera.Elevation(20.0)
view.ResetCamera()
Render(view)
SaveScreenshot(args.output, view, ImageResolution=[args.size, args.size])
if args.bricks:
    # The root rank's mapper drew its piece in bricks.
    display.UpdatePropertyInformation()
    bricks = display.GetProperty("RayMarchNumberOfBricks").GetElement(0)
    if bricks < 2:
        sys.exit("FAIL: %d brick(s) drawn, bricks of %d points asked" % (bricks, args.bricks))
    print("%d bricks on the root rank" % bricks)
print("wrote %s (%s)" % (args.output, args.representation))
