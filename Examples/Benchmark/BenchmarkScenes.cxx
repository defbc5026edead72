// raymarch-benchmark's scenes: the analytic phantom (phantom, phantom-lab, iso) and the
// trunk CT (trunk-lab, trunk-ct) and the head CT (head-ct), each with its volume property and
// camera.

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

namespace
{
// The CT at @p path as scene @p name, its size "X x Y x Z" in @p size; false, with the reason
// in @p message, when it is absent or cannot be read.
bool ReadCT(const std::string& name,
  const std::string& what,
  const std::string& path,
  const std::string& option,
  Scene& scene,
  std::string& size,
  std::string& message)
{
  if (!fs::exists(path))
  {
    message =
      "skipped " + name + ": the " + what + " is not at " + path + " (use " + option + " PATH)";
    return false;
  }
  std::string error;
  auto image = ReadVolume(path, error);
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
  size = std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]);
  return true;
}

// ct-bone-skin; a scene whose name ends in "-shaded" has the property's Shade on (VTK's
// default ambient 0.1, diffuse 0.7, specular 0.2, power 10).
bool BoneSkin(Scene& scene, std::string& message)
{
  std::string error;
  if (!ApplyTransferFunctionPreset("ct-bone-skin", scene.Image, scene.Property, error))
  {
    message = "skipped " + scene.Name + ": " + error;
    return false;
  }
  const std::string suffix = "-shaded";
  const bool shaded = scene.Name.size() > suffix.size() &&
    scene.Name.compare(scene.Name.size() - suffix.size(), suffix.size(), suffix) == 0;
  scene.Property->SetShade(shaded ? 1 : 0);
  if (shaded)
  {
    scene.Description += ", shaded";
  }
  return true;
}
} // namespace

bool TrunkScene(const std::string& name, const Options& o, Scene& scene, std::string& message)
{
  std::string size;
  if (!ReadCT(name, "trunk CT", o.CT, "--ct", scene, size, message))
  {
    return false;
  }
  if (name == "trunk-lab")
  {
    vtkRayMarchTissuePreset::ApplyToProperty(scene.Property, scene.Image->GetScalarRange());
    // Opacity per 150 mm, as the lab uses its table (docs/gallery.md); per 1 mm the skin
    // band (air included) would be an opaque red fog at the box's faces.
    scene.Property->SetScalarOpacityUnitDistance(150.0);
    scene.Description =
      "trunk CT " + size + ", the lab's tissue preset (skin/muscle/bone steps, opacity per 150 mm)";
    return true;
  }
  scene.Description = "trunk CT " + size + ", ct-bone-skin (air transparent)";
  return BoneSkin(scene, message); // trunk-ct, trunk-ct-shaded
}

bool HeadScene(const std::string& name, const Options& o, Scene& scene, std::string& message)
{
  std::string size;
  if (!ReadCT(name, "head CT", o.HeadCT, "--head-ct", scene, size, message))
  {
    return false;
  }
  scene.Description = "head CT " + size + ", ct-bone-skin (air transparent)";
  return BoneSkin(scene, message);
}

bool CTScene(const std::string& name, const Options& o, Scene& scene, std::string& message)
{
  if (name == "trunk-lab" || name == "trunk-ct" || name == "trunk-ct-shaded")
  {
    return TrunkScene(name, o, scene, message);
  }
  if (name == "head-ct" || name == "head-ct-shaded")
  {
    return HeadScene(name, o, scene, message);
  }
  message = "skipped " + name + ": not a CT scene of this benchmark";
  return false;
}
} // namespace raymarchBenchmark
