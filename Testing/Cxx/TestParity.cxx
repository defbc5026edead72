// Parity with vtkGPUVolumeRayCastMapper: the same vtkVolume and vtkVolumeProperty, rendered
// in the same window by both mappers (auto-adjust off, same SampleDistance, no jitter),
// compared pixel by pixel.
//
// Usage: TestParity <scene>   (phantom, trunk-ct, inside, parallel, transformed,
//                              opaque-actor, ...; "list" prints them)
//
// Tolerance (foundation issue): PSNR >= 40 dB and >= 99% of pixels within 2/255. Both
// mappers take the same samples at the same positions from the same kind of texture and
// table, so what remains is float rounding and the GPU's 8-bit filtering weights; on a
// GPU the same holds since the comparison is made in the same run on the same driver.
// On failure the two images and a difference heat map are written to the output folder.
#include "RayMarchTestUtilities.h"

#include "vtkRayMarchContextResources.h"
#include "vtkRayMarchImageMetrics.h"
#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchVolumeMapper.h"

#include "vtkActor.h"
#include "vtkAlgorithm.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkCubeSource.h"
#include "vtkDataArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkOutlineSource.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace
{
struct Scene
{
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkVolumeProperty> Property;
  double SampleDistance = 0.5;
  int Size = 192;
  int BlendMode = vtkVolumeMapper::COMPOSITE_BLEND;
  // vtkVolumeMapper's AverageIPScalarRange (AVERAGE_INTENSITY_BLEND), VTK's default.
  double AverageRange[2] = { VTK_DOUBLE_MIN, VTK_DOUBLE_MAX };
  // vtkVolumeMapper's cropping: planes at CroppingFraction and 1 - CroppingFraction of each
  // axis of the points' bounds.
  bool Cropping = false;
  int CroppingFlags = VTK_CROP_SUBVOLUME;
  // vtkGPUVolumeRayCastMapper's ImageSampleDistance, on both mappers.
  double ImageSampleDistance = 1.0;
  double CroppingFraction = 0.25;
  std::vector<vtkSmartPointer<vtkPlane>> Planes;
  // The render window's default multisampling (VTK's default window) instead of none.
  bool MultiSampled = false;
  // Called after ResetCamera, to place the camera and the volume, and add other props.
  std::function<void(vtkRenderer*, vtkVolume*)> Arrange;
};

using raymarch_test::Phantom;

// The phantom's smooth CT-like transfer function (vtkRayMarchPhantomSource), linear.
vtkSmartPointer<vtkVolumeProperty> PhantomProperty(const double range[2])
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  vtkRayMarchPhantomSource::ApplyTransferFunction(property, range);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

// A CT preset in Hounsfield units: air transparent, soft tissue faint, bone opaque.
vtkSmartPointer<vtkVolumeProperty> CTProperty()
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-1000, 0.0, 0.0, 0.0);
  color->AddRGBPoint(-200, 0.55, 0.25, 0.15);
  color->AddRGBPoint(40, 0.9, 0.45, 0.35);
  color->AddRGBPoint(300, 1.0, 0.95, 0.85);
  color->AddRGBPoint(1500, 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(-1000, 0.0);
  opacity->AddPoint(-300, 0.0);
  opacity->AddPoint(-100, 0.01);
  opacity->AddPoint(60, 0.03);
  opacity->AddPoint(250, 0.2);
  opacity->AddPoint(1500, 0.8);
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();
  return property;
}

// The shaded scene's lighting coefficients (ambient, diffuse, specular, power), shading on.
void ShadeLikeTheShadedScene(vtkVolumeProperty* property)
{
  property->ShadeOn();
  property->SetAmbient(0.2);
  property->SetDiffuse(0.7);
  property->SetSpecular(0.3);
  property->SetSpecularPower(12);
}

// The phantom scenes' camera: ResetCamera's view turned by azimuth 30 and elevation 20.
void TurnCamera(vtkRenderer* ren)
{
  ren->GetActiveCamera()->Azimuth(30);
  ren->GetActiveCamera()->Elevation(20);
  ren->ResetCameraClippingRange();
}

// Inside the phantom's body, between the muscle shell and the skin, looking at the centre.
void PlaceCameraInside(vtkRenderer* ren)
{
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetPosition(31.5, 31.5 - 22.0, 31.5 + 4.0);
  cam->SetFocalPoint(31.5, 31.5, 31.5);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(60);
  cam->SetClippingRange(0.5, 200);
}

// An opaque actor of `source`'s output, of colour (r, g, b).
void AddOpaqueActor(vtkRenderer* ren, vtkAlgorithm* source, double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  ren->AddActor(actor);
}

// An opaque yellow slab through the phantom, across y = 20 .. 24.
void AddSlab(vtkRenderer* ren)
{
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(-10, 75, 20, 24, -10, 75);
  AddOpaqueActor(ren, cube, 0.9, 0.8, 0.1);
}

// An opaque blue ball of `radius` around `center`.
void AddBall(vtkRenderer* ren, double cx, double cy, double cz, double radius)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(cx, cy, cz);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  AddOpaqueActor(ren, sphere, 0.2, 0.4, 1.0);
}

// A scene about a setting: ours without it (`without`) must miss the parity bar against ours
// with it, or a mapper that ignored the setting would pass. Prints both figures.
bool SettingChangesTheImage(const std::string& name,
  const std::string& setting,
  vtkImageData* without,
  vtkImageData* with)
{
  const auto change = vtkRayMarchImageMetrics::Compare(without, with);
  std::cout << "parity " << name << " (ours without " << setting
            << ", for comparison): " << vtkRayMarchImageMetrics::Format(change) << "\n";
  if (change.PSNR >= 45.0 && change.Within2 >= 0.995)
  {
    std::cerr << "FAILED: " << setting << " changes our image too little (PSNR " << change.PSNR
              << " dB, " << 100.0 * change.Within2 << " % within 2/255 without it)\n";
    return false;
  }
  return true;
}

Scene PhantomScene()
{
  Scene scene;
  scene.Image = Phantom(64, VTK_SHORT);
  scene.Property = PhantomProperty(scene.Image->GetScalarRange());
  scene.SampleDistance = 0.5;
  scene.Arrange = [](vtkRenderer* ren, vtkVolume*) { TurnCamera(ren); };
  return scene;
}

bool MakeScene(const std::string& name, Scene& scene, bool& skip)
{
  skip = false;
  if (name == "phantom")
  {
    scene = PhantomScene();
    return true;
  }
  if (name == "trunk-ct")
  {
    const std::string path = raymarch_test::SharedTrunkCT();
    if (path.empty())
    {
      std::cout << "skipped: the trunk CT (Data/ct-trunk-totalsegmentator.nii.gz) is not there\n";
      skip = true;
      return false;
    }
    vtkNew<vtkNIFTIImageReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    scene.Image = reader->GetOutput();
    scene.Property = CTProperty();
    scene.SampleDistance = 1.5; // half of the 3 mm spacing
    scene.Arrange = [](vtkRenderer* ren, vtkVolume*)
    {
      ren->GetActiveCamera()->Elevation(-80);
      ren->GetActiveCamera()->OrthogonalizeViewUp();
      ren->GetActiveCamera()->Azimuth(20);
      ren->ResetCameraClippingRange();
    };
    return true;
  }
  if (name == "inside")
  {
    scene = PhantomScene();
    scene.Arrange = [](vtkRenderer* ren, vtkVolume*) { PlaceCameraInside(ren); };
    return true;
  }
  if (name == "parallel")
  {
    scene = PhantomScene();
    scene.Arrange = [](vtkRenderer* ren, vtkVolume*)
    {
      ren->GetActiveCamera()->ParallelProjectionOn();
      ren->GetActiveCamera()->Azimuth(-35);
      ren->GetActiveCamera()->Elevation(25);
      ren->ResetCamera();
    };
    return true;
  }
  if (name == "transformed")
  {
    scene = PhantomScene();
    scene.Arrange = [](vtkRenderer* ren, vtkVolume* vol)
    {
      vol->SetOrigin(31.5, 31.5, 31.5);
      vol->RotateX(25);
      vol->RotateZ(-40);
      vol->SetPosition(100, -50, 20);
      ren->ResetCamera();
      ren->GetActiveCamera()->Azimuth(15);
      ren->ResetCameraClippingRange();
    };
    return true;
  }
  if (name == "opaque-actor")
  {
    scene = PhantomScene();
    scene.Arrange = [](vtkRenderer* ren, vtkVolume*)
    {
      AddBall(ren, 31.5, 31.5, 45, 14);
      AddSlab(ren);
      TurnCamera(ren);
    };
    return true;
  }
  if (name == "msaa-outline" || name == "msaa-plane")
  {
    // VTK's default window (multisampled) with another actor beside the volume: its outline,
    // or a plane through it. Our opaque depth was once copied with glCopyTexSubImage2D,
    // which reads nothing from a multisampled framebuffer: the volume vanished.
    scene = PhantomScene();
    scene.MultiSampled = true;
    const bool outline = name == "msaa-outline";
    scene.Arrange = [outline](vtkRenderer* ren, vtkVolume*)
    {
      if (outline)
      {
        vtkNew<vtkOutlineSource> box;
        box->SetBounds(0, 63, 0, 63, 0, 63);
        AddOpaqueActor(ren, box, 0.9, 0.8, 0.1);
      }
      else
      {
        vtkNew<vtkPlaneSource> plane;
        plane->SetOrigin(-8, -8, 30);
        plane->SetPoint1(72, -8, 30);
        plane->SetPoint2(-8, 72, 30);
        AddOpaqueActor(ren, plane, 0.9, 0.8, 0.1);
      }
      TurnCamera(ren);
    };
    return true;
  }
  if (name == "transfer-function-nearest")
  {
    // Nearest interpolation of volume and tables (VTK's default).
    scene = PhantomScene();
    scene.Property->SetInterpolationTypeToNearest();
    return true;
  }
  if (name == "shaded-composite")
  {
    scene = PhantomScene();
    ShadeLikeTheShadedScene(scene.Property);
    return true;
  }
  if (name == "isosurface" || name == "isosurface-multi")
  {
    // Bone and muscle surfaces of the phantom, shaded (ambient, diffuse, specular, power).
    scene = PhantomScene();
    const double* range = scene.Image->GetScalarRange();
    auto s = [&](double d) { return range[0] + d * (range[1] - range[0]); };
    scene.Property->ShadeOn();
    scene.Property->SetAmbient(0.15);
    scene.Property->SetDiffuse(0.75);
    scene.Property->SetSpecular(0.25);
    scene.Property->SetSpecularPower(16);
    vtkRayMarchPhantomSource::ApplyTransferFunction(scene.Property, range, true);
    scene.Property->GetIsoSurfaceValues()->SetValue(0, s(0.45));
    if (name == "isosurface-multi")
    {
      scene.Property->GetIsoSurfaceValues()->SetValue(1, s(0.2));
    }
    scene.BlendMode = vtkVolumeMapper::ISOSURFACE_BLEND;
    return true;
  }
  if (name == "mip" || name == "minip" || name == "average" || name == "additive")
  {
    // VTK's projections on the phantom: maximum and minimum intensity (the extreme density
    // classified once), the average of a(d) d over AverageIPScalarRange (here everything but
    // the air: above a tenth of the range) and the additive sum.
    scene = PhantomScene();
    scene.BlendMode = name == "mip" ? vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND
      : name == "minip"             ? vtkVolumeMapper::MINIMUM_INTENSITY_BLEND
      : name == "average"           ? vtkVolumeMapper::AVERAGE_INTENSITY_BLEND
                                    : vtkVolumeMapper::ADDITIVE_BLEND;
    const double* range = scene.Image->GetScalarRange();
    if (name == "minip")
    {
      // The phantom inverted (air the highest value): the ray's minimum is the densest
      // tissue it crosses, not the air around the body.
      vtkDataArray* scalars = scene.Image->GetPointData()->GetScalars();
      for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
      {
        scalars->SetTuple1(i, range[0] + range[1] - scalars->GetTuple1(i));
      }
      scalars->Modified();
    }
    // Opacity rising from 0 to 1 over the range, as projections are commonly set up.
    vtkPiecewiseFunction* opacity = scene.Property->GetScalarOpacity();
    opacity->RemoveAllPoints();
    opacity->AddPoint(range[0], 0.0);
    opacity->AddPoint(range[1], 1.0);
    scene.AverageRange[0] = range[0] + 0.1 * (range[1] - range[0]); // all but the air
    scene.AverageRange[1] = range[1];
    return true;
  }
  if (name == "mip-inside-clip")
  {
    // Maximum intensity with two clipping planes and the camera inside the volume.
    scene = PhantomScene();
    scene.BlendMode = vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND;
    vtkNew<vtkPlane> a;
    a->SetOrigin(31.5, 31.5, 36);
    a->SetNormal(0.2, -0.3, -1);
    vtkNew<vtkPlane> b;
    b->SetOrigin(25, 31.5, 31.5);
    b->SetNormal(1, 0.4, 0);
    scene.Planes = { a, b };
    scene.Arrange = [](vtkRenderer* ren, vtkVolume*) { PlaceCameraInside(ren); };
    return true;
  }
  if (name == "gradient-opacity" || name == "gradient-opacity-shaded")
  {
    // The property's gradient-opacity function: flat regions (small gradient magnitude)
    // fade, edges stay; over VTK's magnitude scale, 0 .. (max - min) / 4.
    scene = PhantomScene();
    const double* range = scene.Image->GetScalarRange();
    const double top = 0.25 * (range[1] - range[0]);
    vtkNew<vtkPiecewiseFunction> gradient;
    gradient->AddPoint(0.0, 0.05);
    gradient->AddPoint(0.02 * top, 0.3);
    gradient->AddPoint(0.1 * top, 1.0);
    scene.Property->SetGradientOpacity(gradient);
    if (name == "gradient-opacity-shaded")
    {
      ShadeLikeTheShadedScene(scene.Property);
    }
    return true;
  }
  if (name.rfind("crop-", 0) == 0)
  {
    // vtkVolumeMapper's cropping: planes at a quarter and three quarters of each axis (the
    // phantom's points span 0 .. 63) unless said otherwise, and the region flags of each kind.
    scene = PhantomScene();
    const std::map<std::string, int> flags = { { "crop-subvolume", VTK_CROP_SUBVOLUME },
      { "crop-fence", VTK_CROP_FENCE },
      { "crop-inverted-fence", VTK_CROP_INVERTED_FENCE },
      { "crop-cross", VTK_CROP_CROSS },
      { "crop-inverted-cross", VTK_CROP_INVERTED_CROSS },
      { "crop-arbitrary", 0x5a3c96f },
      { "crop-opaque-actor", VTK_CROP_INVERTED_CROSS } };
    const auto it = flags.find(name);
    if (it == flags.end())
    {
      return false;
    }
    scene.Cropping = true;
    scene.CroppingFlags = it->second;
    // The inverted fence keeps the eight corner columns: planes near the middle, so that
    // they hold the body.
    scene.CroppingFraction = name == "crop-inverted-fence" ? 0.45 : 0.25;
    if (name == "crop-opaque-actor")
    {
      scene.Arrange = [](vtkRenderer* ren, vtkVolume*)
      {
        AddBall(ren, 31.5, 31.5, 31.5, 12);
        TurnCamera(ren);
      };
    }
    return true;
  }
  if (name.rfind("lights-", 0) == 0)
  {
    // The renderer's lights instead of its headlight (VTK's LightComplexity 2 and 3), on the
    // shaded phantom: a scene light, a camera light, two lights, a positional spot light.
    scene = PhantomScene();
    ShadeLikeTheShadedScene(scene.Property);
    const std::string kind = name.substr(7);
    if (kind != "scene" && kind != "camera" && kind != "two" && kind != "positional")
    {
      return false;
    }
    scene.Arrange = [kind](vtkRenderer* ren, vtkVolume*)
    {
      TurnCamera(ren);
      vtkNew<vtkLight> light;
      if (kind == "camera")
      {
        light->SetLightTypeToCameraLight();
        light->SetPosition(1, 1, 1);
        light->SetFocalPoint(0, 0, 0);
      }
      else
      {
        light->SetLightTypeToSceneLight();
        light->SetPosition(120, 90, 140);
        light->SetFocalPoint(31.5, 31.5, 31.5);
      }
      light->SetColor(1.0, 0.95, 0.85);
      light->SetAmbientColor(0.3, 0.3, 0.3);
      light->SetIntensity(0.9);
      if (kind == "positional")
      {
        light->PositionalOn();
        light->SetConeAngle(25);
        light->SetExponent(2);
        light->SetAttenuationValues(1.0, 0.002, 0.0);
      }
      ren->AddLight(light);
      if (kind == "two")
      {
        vtkNew<vtkLight> second;
        second->SetLightTypeToSceneLight();
        second->SetPosition(-80, 20, -60);
        second->SetFocalPoint(31.5, 31.5, 31.5);
        second->SetColor(0.4, 0.5, 1.0);
        ren->AddLight(second);
      }
    };
    return true;
  }
  if (name == "image-sample-2" || name == "image-sample-3-actor")
  {
    // ImageSampleDistance: rays for a viewport of its size / d, drawn back bilinearly; with
    // an opaque actor, each ray still stops at its full-resolution depth.
    scene = PhantomScene();
    scene.ImageSampleDistance = name == "image-sample-2" ? 2.0 : 3.0;
    if (name == "image-sample-3-actor")
    {
      scene.Arrange = [](vtkRenderer* ren, vtkVolume*)
      {
        AddSlab(ren);
        TurnCamera(ren);
      };
    }
    return true;
  }
  if (name == "clip-shaded-intensity")
  {
    // vtkVolumeProperty::UseClippedVoxelIntensity: the gradient's taps on the removed side of
    // the plane read ClippedVoxelIntensity (its default, -VTK_FLOAT_MAX), so the cut face of
    // the shaded phantom is lit as a surface.
    scene = PhantomScene();
    ShadeLikeTheShadedScene(scene.Property);
    scene.Property->UseClippedVoxelIntensityOn();
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(31.5, 31.5, 36);
    plane->SetNormal(0.2, -0.3, -1);
    scene.Planes.push_back(plane);
    return true;
  }
  if (name == "clip-1" || name == "clip-2" || name == "clip-6")
  {
    scene = PhantomScene();
    const int count = name == "clip-1" ? 1 : (name == "clip-2" ? 2 : 6);
    // Oblique planes through the phantom (64 voxels, centre 31.5); each keeps the side its
    // normal points to.
    const double planes[6][6] = { { 31.5, 31.5, 36, 0.2, -0.3, -1 },
      { 25, 31.5, 31.5, 1, 0.4, 0 },
      { 31.5, 10, 31.5, 0, 1, 0.1 },
      { 31.5, 55, 31.5, 0, -1, 0.2 },
      { 52, 31.5, 31.5, -1, 0, 0 },
      { 31.5, 31.5, 8, 0, 0, 1 } };
    for (int i = 0; i < count; ++i)
    {
      vtkNew<vtkPlane> plane;
      plane->SetOrigin(planes[i][0], planes[i][1], planes[i][2]);
      plane->SetNormal(planes[i][3], planes[i][4], planes[i][5]);
      scene.Planes.push_back(plane);
    }
    return true;
  }
  return false;
}

const char* const SceneNames[] = { "phantom",
  "trunk-ct",
  "inside",
  "parallel",
  "transformed",
  "opaque-actor",
  "clip-shaded-intensity",
  "image-sample-2",
  "image-sample-3-actor",
  "lights-scene",
  "lights-camera",
  "lights-two",
  "lights-positional",
  "crop-subvolume",
  "crop-fence",
  "crop-inverted-fence",
  "crop-cross",
  "crop-inverted-cross",
  "crop-arbitrary",
  "crop-opaque-actor",
  "gradient-opacity",
  "gradient-opacity-shaded",
  "mip",
  "minip",
  "average",
  "additive",
  "mip-inside-clip",
  "msaa-outline",
  "msaa-plane",
  "transfer-function-nearest",
  "shaded-composite",
  "isosurface",
  "isosurface-multi",
  "clip-1",
  "clip-2",
  "clip-6" };
}

int main(int argc, char* argv[])
{
  if (argc < 2 || std::string(argv[1]) == "list")
  {
    for (const char* name : SceneNames)
    {
      std::cout << name << "\n";
    }
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  Scene scene;
  bool skip = false;
  if (!MakeScene(name, scene, skip))
  {
    if (skip)
    {
      return raymarch_test::SkipCode;
    }
    std::cerr << "unknown scene '" << name << "' (TestParity list)\n";
    return 2;
  }

  vtkNew<vtkRenderWindow> window;
  window->SetSize(scene.Size, scene.Size);
  if (!scene.MultiSampled)
  {
    window->SetMultiSamples(0);
  }
  window->SetOffScreenRendering(1);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(0, 0, 0);
  window->AddRenderer(ren);

  vtkNew<vtkRayMarchVolumeMapper> ours;
  ours->SetInputData(scene.Image);
  ours->SetAutoAdjustSampleDistances(0);
  ours->SetSampleDistance(scene.SampleDistance);
  ours->SetImageSampleDistance(scene.ImageSampleDistance);
  vtkNew<vtkGPUVolumeRayCastMapper> theirs;
  theirs->SetInputData(scene.Image);
  theirs->SetAutoAdjustSampleDistances(0);
  theirs->SetSampleDistance(scene.SampleDistance);
  theirs->SetImageSampleDistance(static_cast<float>(scene.ImageSampleDistance));
  theirs->SetUseJittering(0);

  for (vtkVolumeMapper* mapper :
    { static_cast<vtkVolumeMapper*>(ours), static_cast<vtkVolumeMapper*>(theirs) })
  {
    mapper->SetBlendMode(scene.BlendMode);
    mapper->SetAverageIPScalarRange(scene.AverageRange);
    if (scene.Cropping)
    {
      double bounds[6];
      scene.Image->GetBounds(bounds);
      double planes[6];
      for (int a = 0; a < 3; ++a)
      {
        const double f = scene.CroppingFraction, length = bounds[2 * a + 1] - bounds[2 * a];
        planes[2 * a] = bounds[2 * a] + f * length;
        planes[2 * a + 1] = bounds[2 * a] + (1.0 - f) * length;
      }
      mapper->CroppingOn();
      mapper->SetCroppingRegionPlanes(planes);
      mapper->SetCroppingRegionFlags(scene.CroppingFlags);
    }
    for (const auto& plane : scene.Planes)
    {
      mapper->AddClippingPlane(plane);
    }
  }

  vtkNew<vtkVolume> volume;
  volume->SetMapper(ours);
  volume->SetProperty(scene.Property);
  ren->AddVolume(volume);
  ren->ResetCamera();
  scene.Arrange(ren, volume);

  auto imageOurs = raymarch_test::Capture(window);
  const bool coverage =
    std::string(ours->GetLastFragmentShaderSource()).find("gl_SampleMask") != std::string::npos;
  if (scene.MultiSampled != coverage)
  {
    std::cerr << "FAILED: the frame is " << (scene.MultiSampled ? "" : "not ")
              << "multisampled but the shader " << (coverage ? "writes" : "does not write")
              << " per-sample coverage\n";
    return 1;
  }
  const bool clippedIntensity =
    std::string(ours->GetLastFragmentShaderSource())
      .find("#define RAYMARCH_CLIPPED_VOXEL_INTENSITY") != std::string::npos;
  if ((scene.Property->GetUseClippedVoxelIntensity() != 0) != clippedIntensity)
  {
    std::cerr << "FAILED: UseClippedVoxelIntensity is " << (clippedIntensity ? "off" : "on")
              << " but the shader " << (clippedIntensity ? "reads" : "does not read")
              << " the clipped intensity\n";
    return 1;
  }
  if (scene.ImageSampleDistance != 1.0)
  {
    // The reduced resolution must show: the full-resolution image must miss the parity
    // bar, or a mapper that ignored the setting would pass.
    ours->SetImageSampleDistance(1.0);
    auto full = raymarch_test::Capture(window);
    ours->SetImageSampleDistance(scene.ImageSampleDistance);
    if (!SettingChangesTheImage(name, "ImageSampleDistance", full, imageOurs))
    {
      return 1;
    }
  }
  if (name.rfind("lights-", 0) == 0)
  {
    // The lights must change the image (only the headlight was once modelled: 31.8 dB).
    vtkNew<vtkLightCollection> lights;
    vtkCollectionSimpleIterator it;
    ren->GetLights()->InitTraversal(it);
    while (vtkLight* light = ren->GetLights()->GetNextLight(it))
    {
      lights->AddItem(light);
    }
    ren->RemoveAllLights(); // the renderer makes its default headlight again
    auto headlight = raymarch_test::Capture(window);
    ren->RemoveAllLights();
    lights->InitTraversal(it);
    while (vtkLight* light = lights->GetNextLight(it))
    {
      ren->AddLight(light);
    }
    if (!SettingChangesTheImage(name, "the scene's lights", headlight, imageOurs))
    {
      return 1;
    }
  }
  if (scene.Property->HasGradientOpacity(0))
  {
    // The gradient opacity must change the image (it once rendered as if absent: 23 dB).
    scene.Property->DisableGradientOpacityOn();
    auto without = raymarch_test::Capture(window);
    scene.Property->DisableGradientOpacityOff();
    if (!SettingChangesTheImage(name, "the gradient opacity", without, imageOurs))
    {
      return 1;
    }
  }
  volume->SetMapper(theirs);
  auto imageVTK = raymarch_test::Capture(window);
  // Ours at its defaults is VTK-compatible; the exact model's figure is printed too.
  volume->SetMapper(ours);
  ours->VTKCompatibleOff();
  auto exact = raymarch_test::Capture(window);
  std::cout << "parity " << name << " (VTKCompatible off, not asserted): "
            << vtkRayMarchImageMetrics::Format(vtkRayMarchImageMetrics::Compare(exact, imageVTK))
            << "\n";
  ours->VTKCompatibleOn();

  // Empty-space skipping (on by default: the ray's bounds) must not change our image
  // (within 1/255 everywhere): with interior leaps, and without skipping at all.
  if (!ours->GetEmptySpaceSkipping())
  {
    std::cerr << "FAILED: EmptySpaceSkipping is not on by default\n";
    return 1;
  }
  auto drewSkippingShader = [&ours]
  {
    return std::string(ours->GetLastFragmentShaderSource()).find("in_occupancy") !=
      std::string::npos;
  };
  ours->InteriorEmptySpaceSkippingOn();
  auto imageSkipping = raymarch_test::Capture(window);
  const bool skipped = drewSkippingShader();
  // (Where no block is empty, or where AutomaticEmptySpaceSkipping finds that the leaps
  // cannot pay, the shader without skipping draws; the mapper says which it drew.)
  if (skipped != ours->GetLastFrameSkippedEmptySpace())
  {
    std::cerr << "FAILED: GetLastFrameSkippedEmptySpace says the opposite of the shader\n";
    return 1;
  }
  ours->AutomaticEmptySpaceSkippingOff();
  auto imageLeaping = raymarch_test::Capture(window);
  const bool leaping = drewSkippingShader();
  ours->AutomaticEmptySpaceSkippingOn();
  if (scene.BlendMode == vtkVolumeMapper::COMPOSITE_BLEND && !leaping &&
    ours->GetEmptyBlockShare() > 0.0)
  {
    std::cerr << "FAILED: empty-space skipping was asked for but the shader has none\n";
    return 1;
  }
  const auto leaps = vtkRayMarchImageMetrics::Compare(imageLeaping, imageOurs);
  std::cout << "empty-space skipping " << name
            << " (leaping wherever a block is empty, interior too): "
            << vtkRayMarchImageMetrics::Format(leaps) << "\n";
  const auto skipping = vtkRayMarchImageMetrics::Compare(imageSkipping, imageOurs);
  std::cout << "empty-space skipping " << name << " (" << 100 * ours->GetEmptyBlockShare()
            << "% of blocks empty): " << vtkRayMarchImageMetrics::Format(skipping) << "\n";
  // ... nor does marching every sample of the box (skipping off) differ from the default's
  // ray bounds.
  ours->InteriorEmptySpaceSkippingOff();
  ours->EmptySpaceSkippingOff();
  const auto bounds = vtkRayMarchImageMetrics::Compare(raymarch_test::Capture(window), imageOurs);
  std::cout << "empty-space skipping off against the ray's bounds (the default) " << name << ": "
            << vtkRayMarchImageMetrics::Format(bounds) << "\n";
  ours->EmptySpaceSkippingOn();

  // The table lookups: refined (TABLE_LOOKUP_AUTOMATIC's choice on a software rasterizer)
  // and filtered (its choice on a GPU, VTK's own) must give the same image within 2/255 at
  // every pixel and within 1/255 at 99.9 % of them (not bit for bit: the refined read is the
  // filter's function within 1/32 of a table step, and one of msaa-plane's 36 864 pixels
  // differs by 2/255), and each of them VTK's (the filtered one printed, the default
  // asserted).
  if (ours->GetTableLookup() != vtkRayMarchVolumeMapper::TABLE_LOOKUP_AUTOMATIC)
  {
    std::cerr << "FAILED: TableLookup is not TABLE_LOOKUP_AUTOMATIC by default\n";
    return 1;
  }
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const bool software = vtkRayMarchContextResources::NamesSoftwareRasterizer(renderer);
  std::cout << "table lookup " << name << ": the default chose "
            << (ours->GetLastTableLookupRefined() ? "refined" : "filtered") << " on "
            << (renderer ? renderer : "(no renderer string)") << "\n";
  if (ours->GetLastTableLookupRefined() != software)
  {
    std::cerr << "FAILED: TABLE_LOOKUP_AUTOMATIC must read refined on a software rasterizer "
                 "and filtered on a GPU\n";
    return 1;
  }
  ours->SetTableLookup(vtkRayMarchVolumeMapper::TABLE_LOOKUP_FILTERED);
  auto imageFiltered = raymarch_test::Capture(window);
  const bool filteredChosen = !ours->GetLastTableLookupRefined();
  ours->SetTableLookup(vtkRayMarchVolumeMapper::TABLE_LOOKUP_REFINED);
  auto imageRefined = raymarch_test::Capture(window);
  const bool refinedChosen = ours->GetLastTableLookupRefined();
  ours->SetTableLookup(vtkRayMarchVolumeMapper::TABLE_LOOKUP_AUTOMATIC);
  const auto lookups = vtkRayMarchImageMetrics::Compare(imageRefined, imageFiltered);
  std::cout << "table lookup refined against filtered " << name << ": "
            << vtkRayMarchImageMetrics::Format(lookups) << "\n";
  std::cout << "parity " << name << " (TABLE_LOOKUP_FILTERED, not asserted): "
            << vtkRayMarchImageMetrics::Format(
                 vtkRayMarchImageMetrics::Compare(imageFiltered, imageVTK))
            << "\n";
  if (!filteredChosen || !refinedChosen)
  {
    std::cerr << "FAILED: SetTableLookup's FILTERED or REFINED was not the one read\n";
    return 1;
  }

  const auto m = vtkRayMarchImageMetrics::Compare(imageOurs, imageVTK);
  std::cout << "parity " << name << ": " << vtkRayMarchImageMetrics::Format(m) << "\n";
  const double minPSNR = 40.0, minWithin2 = 0.99;
  const bool pass = m.Valid && m.PSNR >= minPSNR && m.Within2 >= minWithin2 && m.Coverage > 0.05 &&
    skipping.Valid && skipping.MaxDifference <= 1 && bounds.Valid && bounds.MaxDifference <= 1 &&
    leaps.Valid && leaps.MaxDifference <= 1 && lookups.Valid && lookups.MaxDifference <= 2 &&
    lookups.Within1 >= 0.999;
  const std::string dir = raymarch_test::OutputDirectory();
  if (!pass || std::getenv("RAYMARCH_KEEP_IMAGES"))
  {
    raymarch_test::WritePNG(imageOurs, dir + "/TestParity-" + name + "-raymarch.png");
    raymarch_test::WritePNG(imageVTK, dir + "/TestParity-" + name + "-vtk.png");
    if (auto heat = vtkRayMarchImageMetrics::HeatMap(imageOurs, imageVTK))
    {
      raymarch_test::WritePNG(heat, dir + "/TestParity-" + name + "-diff.png");
    }
  }
  if (!pass)
  {
    std::cerr << "FAILED: needs PSNR >= " << minPSNR << " dB, >= " << 100 * minWithin2
              << "% within 2/255, the volume on more than 5% of the image, and the same image "
                 "(within 1/255) with empty-space skipping, within 2/255 with either table "
                 "lookup; "
                 "images in "
              << dir << "\n";
    return 1;
  }
  return 0;
}
