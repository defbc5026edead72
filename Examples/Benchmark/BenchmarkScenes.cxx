// raymarch-benchmark's scenes: the analytic phantom (phantom, phantom-lab, iso) and the
// trunk CT (trunk-lab, trunk-ct), each with its volume property and camera.

#include "BenchmarkScenes.h"

#include "raymarchPresets.h"
#include "raymarchVolumeIO.h"

#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchTissuePreset.h"

#include <vtkCamera.h>
#include <vtkContourValues.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkType.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace raymarchBenchmark
{
namespace
{
// The phantom's smooth CT-like transfer function (vtkRayMarchPhantomSource, as the parity
// scene), linear: air transparent.
vtkSmartPointer<vtkVolumeProperty> PhantomProperty(const double range[2])
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkRayMarchPhantomSource::ApplyTransferFunction(property, range);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

void ObliqueCamera(vtkRenderer* ren)
{
  ren->GetActiveCamera()->Azimuth(30);
  ren->GetActiveCamera()->Elevation(20);
  ren->GetActiveCamera()->OrthogonalizeViewUp();
}

void TrunkCamera(vtkRenderer* ren)
{
  ren->GetActiveCamera()->Elevation(-80);
  ren->GetActiveCamera()->OrthogonalizeViewUp();
  ren->GetActiveCamera()->Azimuth(20);
}
} // namespace

vtkSmartPointer<vtkImageData> Phantom(int n, int type)
{
  vtkNew<vtkRayMarchPhantomSource> source;
  source->SetDimensions(n, n, n);
  source->SetOutputScalarType(type);
  source->Update();
  return source->GetOutput();
}

double SmallestSpacing(vtkImageData* image)
{
  const double* s = image->GetSpacing();
  return std::min({ std::abs(s[0]), std::abs(s[1]), std::abs(s[2]) });
}

int LargestDimension(vtkImageData* image)
{
  int d[3];
  image->GetDimensions(d);
  return std::max({ d[0], d[1], d[2] });
}

Scene PhantomScene(int n)
{
  Scene scene;
  scene.Name = "phantom";
  scene.Image = Phantom(n, VTK_SHORT);
  scene.Description = "analytic phantom " + std::to_string(n) + "^3 (int16), smooth CT-like TF";
  scene.Property = PhantomProperty(scene.Image->GetScalarRange());
  scene.Camera = ObliqueCamera;
  return scene;
}

// The lab's tissue preset on the phantom, whose densities fall in the preset's bands (air and
// tissue skin, the shell muscle, the rest bone), opacity per 50 voxels as trunk-lab's 150 mm.
Scene PhantomLabScene(int n)
{
  Scene scene = PhantomScene(n);
  scene.Name = "phantom-lab";
  scene.Description = "analytic phantom " + std::to_string(n) +
    "^3 (int16), the lab's tissue preset (opacity per 50 voxels)";
  scene.Property = vtkSmartPointer<vtkVolumeProperty>::New();
  scene.Property->SetInterpolationTypeToLinear();
  vtkRayMarchTissuePreset::ApplyToProperty(scene.Property, scene.Image->GetScalarRange());
  scene.Property->SetScalarOpacityUnitDistance(50.0 * SmallestSpacing(scene.Image));
  return scene;
}

Scene IsoScene(int n)
{
  // The parity isosurface scene: bone surface of the phantom, shaded (VTK's model).
  Scene scene = PhantomScene(n);
  scene.Name = "iso";
  scene.Description = "phantom " + std::to_string(n) +
    "^3, isosurface d = 0.45 (bone), Phong ka 0.15 kd 0.75 ks 0.25 p 16";
  scene.Iso = true;
  const double* range = scene.Image->GetScalarRange();
  auto s = [&](double d) { return range[0] + d * (range[1] - range[0]); };
  scene.Property->ShadeOn();
  scene.Property->SetAmbient(0.15);
  scene.Property->SetDiffuse(0.75);
  scene.Property->SetSpecular(0.25);
  scene.Property->SetSpecularPower(16);
  vtkRayMarchPhantomSource::ApplyTransferFunction(scene.Property, range, true);
  scene.Property->GetIsoSurfaceValues()->SetValue(0, s(0.45));
  return scene;
}

bool TrunkScene(const std::string& name, const Options& o, Scene& scene, std::string& message)
{
  if (!fs::exists(o.CT))
  {
    message = "skipped " + name + ": the trunk CT is not at " + o.CT + " (use --ct PATH)";
    return false;
  }
  std::string error;
  auto image = ReadVolume(o.CT, error);
  if (!image)
  {
    message = "skipped " + name + ": " + error;
    return false;
  }
  scene.Name = name;
  scene.Image = image;
  scene.Camera = TrunkCamera;
  scene.Property = vtkSmartPointer<vtkVolumeProperty>::New();
  scene.Property->SetInterpolationTypeToLinear();
  int dims[3];
  image->GetDimensions(dims);
  const std::string size =
    std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]);
  if (name == "trunk-lab")
  {
    vtkRayMarchTissuePreset::ApplyToProperty(scene.Property, image->GetScalarRange());
    // Opacity per 150 mm, as the lab uses its table (docs/gallery.md); per 1 mm the skin
    // band (air included) would be an opaque red fog at the box's faces.
    scene.Property->SetScalarOpacityUnitDistance(150.0);
    scene.Description =
      "trunk CT " + size + ", the lab's tissue preset (skin/muscle/bone steps, opacity per 150 mm)";
  }
  else
  {
    if (!ApplyTransferFunctionPreset("ct-bone-skin", image, scene.Property, error))
    {
      message = "skipped " + name + ": " + error;
      return false;
    }
    scene.Description = "trunk CT " + size + ", ct-bone-skin (air transparent)";
  }
  return true;
}

bool CTScene(const std::string& name, const Options& o, Scene& scene, std::string& message)
{
  if (name == "trunk-lab" || name == "trunk-ct")
  {
    return TrunkScene(name, o, scene, message);
  }
  message = "skipped " + name + ": not a CT scene of this benchmark";
  return false;
}
} // namespace raymarchBenchmark
