// raymarch-compare's run: both mappers set up as the parity tests set them up, one window, one
// camera, both renders read back, and their figures (vtkRayMarchImageMetrics, VTK's own
// vtkImageDifference) against the thresholds.

#include "CompareCommon.h"

#include "raymarchCommandLine.h"

#include "vtkRayMarchTissuePreset.h"
#include "vtkRayMarchVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkGPUVolumeRayCastMapper.h>
#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVersion.h>
#include <vtkVolume.h>
#include <vtk_glew.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace raymarchCompare
{
namespace
{

/** Render, then read the frame back. */
vtkSmartPointer<vtkImageData> Capture(vtkRenderWindow* window)
{
  window->Render();
  return CaptureImage(window);
}

/** vtkImageDifference as vtkTesting::RegressionTest (VTK 9.1) runs it: its defaults. */
VTKDifference ImageDifference(vtkImageData* test, vtkImageData* baseline)
{
  vtkNew<vtkImageDifference> difference;
  difference->SetInputData(test);
  difference->SetImageData(baseline);
  difference->Update();
  VTKDifference d;
  d.Threshold = difference->GetThreshold();
  d.ThresholdedError = difference->GetThresholdedError();
  d.Error = difference->GetError();
  return d;
}

/**
 * Ours, with VTK's behaviour unless the scene asks for the lab's; in the defaults mode only
 * the input (and VTKCompatible where the scene gives it).
 */
void SetUpOurs(const Options& o, const Scene& scene, vtkRayMarchVolumeMapper* ours)
{
  ours->SetInputData(scene.Image);
  if (o.Defaults)
  {
    if (o.VTKCompatibleGiven)
    {
      ours->SetVTKCompatible(o.VTKCompatible ? 1 : 0);
    }
    return;
  }
  ours->SetAutoAdjustSampleDistances(0);
  ours->SetSampleDistance(scene.SampleDistance);
  ours->SetMaximumNumberOfSamples(0);
  ours->SetUseJittering(o.Jitter ? 1 : 0);
  ours->SetVTKCompatible(o.VTKCompatible ? 1 : 0);
  ours->SetCompositing(o.Compositing == "first-order" ? vtkRayMarchVolumeMapper::FIRST_ORDER
                                                      : vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
  ours->SetClipMode(o.ClipMode == "wedge" ? vtkRayMarchVolumeMapper::CLIP_WEDGE
                                          : vtkRayMarchVolumeMapper::CLIP_ALL_PLANES);
  ours->SetIsoSurfaceModel(o.IsoModel == "lab" ? vtkRayMarchVolumeMapper::LAB_ISOSURFACE
                                               : vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
  ours->SetGradientStep(o.GradientStepInVoxels);
  if (o.Classification == "lookup-table")
  {
    ours->SetClassificationToLookupTable();
    ours->SetLookupTable(vtkRayMarchTissuePreset::CreateLookupTable());
    ours->SetLookupTableInterpolation(
      o.Interpolation == "linear" ? VTK_LINEAR_INTERPOLATION : VTK_NEAREST_INTERPOLATION);
  }
  else if (o.Classification == "grayscale")
  {
    ours->SetClassificationToGrayscale();
  }
}

/** VTK's, as its GPU tests set it up; in the defaults mode only the input. */
void SetUpTheirs(const Options& o, const Scene& scene, vtkGPUVolumeRayCastMapper* theirs)
{
  theirs->SetInputData(scene.Image);
  if (o.Defaults)
  {
    return;
  }
  theirs->SetAutoAdjustSampleDistances(0);
  theirs->SetLockSampleDistanceToInputSpacing(0);
  theirs->SetSampleDistance(static_cast<float>(scene.SampleDistance));
  theirs->SetUseJittering(o.Jitter ? 1 : 0);
}

/** vtkVolumeMapper's blend mode of a `blend` key's value. */
int BlendMode(const std::string& blend)
{
  static const std::map<std::string, int> modes = {
    { "composite", vtkVolumeMapper::COMPOSITE_BLEND },
    { "isosurface", vtkVolumeMapper::ISOSURFACE_BLEND },
    { "maximum", vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND },
    { "minimum", vtkVolumeMapper::MINIMUM_INTENSITY_BLEND },
    { "average", vtkVolumeMapper::AVERAGE_INTENSITY_BLEND },
    { "additive", vtkVolumeMapper::ADDITIVE_BLEND },
  };
  return modes.at(blend);
}

std::string CameraText(vtkCamera* camera)
{
  std::ostringstream os;
  os << (camera->GetParallelProjection() ? "parallel" : "perspective") << ", position "
     << Join3(camera->GetPosition()) << ", focal point " << Join3(camera->GetFocalPoint())
     << ", view up " << Join3(camera->GetViewUp()) << ", view angle " << camera->GetViewAngle()
     << ", clipping range " << camera->GetClippingRange()[0] << " "
     << camera->GetClippingRange()[1];
  return os.str();
}

/** The thresholds' verdicts on c.Metrics. */
void CheckThresholds(const Options& o, Comparison& c)
{
  const vtkRayMarchImageMetrics::Result& m = c.Metrics;
  c.HavePSNR = !std::isnan(o.MinPSNR);
  c.HaveWithin2 = !std::isnan(o.MinWithin2);
  c.Checked = c.HavePSNR || c.HaveWithin2;
  c.PSNROK = !c.HavePSNR || m.PSNR >= o.MinPSNR;
  c.Within2OK = !c.HaveWithin2 || m.Within2 >= o.MinWithin2;
  c.CoverageOK = !c.Checked || m.Coverage >= o.MinCoverage;
  c.Pass = c.PSNROK && c.Within2OK && c.CoverageOK;
}

} // namespace

GLInfo QueryGLInfo(vtkRenderWindow* window)
{
  GLInfo info;
  window->MakeCurrent();
  auto text = [](GLenum name)
  {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("unknown");
  };
  info.Vendor = text(GL_VENDOR);
  info.Renderer = text(GL_RENDERER);
  info.Version = text(GL_VERSION);
  return info;
}

Comparison Compare(const Options& o, const Scene& scene)
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  if (!o.Defaults || o.MultiSamplesGiven)
  {
    window->SetMultiSamples(o.MultiSamples);
  }
  window->SetSize(o.Width, o.Height);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  if (o.DepthPeeling)
  {
    renderer->SetUseDepthPeeling(1);
    renderer->SetUseDepthPeelingForVolumes(1);
  }
  window->AddRenderer(renderer);
  CheckDisplay(window);

  vtkNew<vtkRayMarchVolumeMapper> ours;
  SetUpOurs(o, scene, ours);
  vtkNew<vtkGPUVolumeRayCastMapper> theirs;
  SetUpTheirs(o, scene, theirs);
  if (scene.Mask)
  {
    const bool binary = o.MaskType == "binary";
    ours->SetMaskInput(scene.Mask);
    ours->SetMaskType(
      binary ? vtkRayMarchVolumeMapper::BinaryMaskType : vtkRayMarchVolumeMapper::LabelMapMaskType);
    theirs->SetMaskInput(scene.Mask);
    theirs->SetMaskType(binary ? vtkGPUVolumeRayCastMapper::BinaryMaskType
                               : vtkGPUVolumeRayCastMapper::LabelMapMaskType);
    ours->SetMaskBlendFactor(static_cast<float>(o.MaskBlendFactor));
    theirs->SetMaskBlendFactor(static_cast<float>(o.MaskBlendFactor));
  }
  for (vtkVolumeMapper* mapper :
    { static_cast<vtkVolumeMapper*>(ours), static_cast<vtkVolumeMapper*>(theirs) })
  {
    mapper->SetBlendMode(BlendMode(o.Blend));
    if (o.AverageRangeGiven)
    {
      mapper->SetAverageIPScalarRange(o.AverageRange[0], o.AverageRange[1]);
    }
    if (o.Cropping)
    {
      mapper->CroppingOn();
      mapper->SetCroppingRegionPlanes(scene.CroppingPlanes);
      mapper->SetCroppingRegionFlags(o.CroppingFlags);
    }
    for (const auto& plane : scene.Planes)
    {
      mapper->AddClippingPlane(plane);
    }
  }

  vtkNew<vtkVolume> volume;
  volume->SetMapper(ours);
  volume->SetProperty(scene.Property);
  renderer->AddVolume(volume);
  double bounds[6];
  volume->GetBounds(bounds);
  AddSceneActor(o, renderer, bounds);
  AddSceneLights(o, renderer, bounds);
  ArrangeCamera(o, renderer, bounds);

  Comparison c;
  c.MultiSamples = window->GetMultiSamples();
  c.OursVTKCompatible = ours->GetVTKCompatible() != 0;
  vtkNew<RenderErrors> oursErrors;
  oursErrors->Start();
  c.Ours = Capture(window);
  oursErrors->Stop();
  c.GL = QueryGLInfo(window);
  if (!oursErrors->First.empty())
  {
    // A scene ours cannot render is refused with an error (vtkErrorMacro), never drawn wrong.
    throw RuntimeError("vtkRayMarchVolumeMapper refused to render the scene: " + oursErrors->First);
  }
  if (!o.ExpectError.empty())
  {
    throw ExpectationMissed("vtkRayMarchVolumeMapper rendered the scene without an error: "
                            "the scene expects it to refuse it (expect-error)");
  }
  volume->SetMapper(theirs);
  vtkNew<RenderErrors> theirErrors;
  theirErrors->Start();
  c.Theirs = Capture(window);
  theirErrors->Stop();
  if (!theirErrors->First.empty())
  {
    throw RuntimeError("vtkGPUVolumeRayCastMapper failed to render: " + theirErrors->First);
  }

  c.Metrics = vtkRayMarchImageMetrics::Compare(c.Ours, c.Theirs);
  if (!c.Metrics.Valid)
  {
    throw RuntimeError("cannot compare the images: " + c.Metrics.Error);
  }
  c.Difference = ImageDifference(c.Ours, c.Theirs);
  c.CameraText = CameraText(renderer->GetActiveCamera());
  CheckThresholds(o, c);
  return c;
}

int PrintGLInfo()
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(16, 16);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  CheckDisplay(window);
  window->Render();
  const GLInfo gl = QueryGLInfo(window);
  std::cout << "GL_VENDOR: " << gl.Vendor << "\n"
            << "GL_RENDERER: " << gl.Renderer << "\n"
            << "GL_VERSION: " << gl.Version << "\n"
            << "VTK: " << vtkVersion::GetVTKVersion() << "\n";
  return 0;
}

} // namespace raymarchCompare
