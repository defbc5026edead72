// Every setting that changes vtkGPUVolumeRayCastMapper 9.1's image, of vtkVolumeProperty,
// vtkVolumeMapper (and its bases), the renderer the mapper sees, and the GPU mapper's own
// settings that ours shares (issue #17): for each, both mappers render the same scene in the
// same window (both at the same explicit step, AutoAdjustSampleDistances off, unless the case
// is about it), and the case passes when ours matches VTK (>= 45 dB PSNR and >= 99.5 % of the
// pixels within 2/255, the parity matrix's target) or refuses the scene with an error that
// names the setting; a silently different image fails.
//
// Each case also renders VTK's image of its base scene (the case without the setting): the
// setting must move VTK's image beyond the parity target, so that a mapper ignoring it could
// not pass. Each case prints one line: the setting and "matches VTK at X dB" or "refused:
// <the error>". On failure the two images and their heat map go to the output folder.
#include "RayMarchTestUtilities.h"
#include "TestMapperStage.h" // for LitShare

#include "vtkRayMarchImageMetrics.h"
#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchVolumeMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkOutlineSource.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShortArray.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using raymarch_test::Messages;

// The parity matrix's target (docs/parity.md).
constexpr double MinPSNR = 45.0;
constexpr double MinWithin2 = 0.995;

// The phantom's edge and centre (points 0 .. 63, spacing 1).
constexpr int PhantomSize = 64;
constexpr double Centre = 31.5;

bool MeetsTarget(const vtkRayMarchImageMetrics::Result& m)
{
  return m.Valid && m.PSNR >= MinPSNR && m.Within2 >= MinWithin2;
}

// One scene: the phantom with its CT-like transfer function (unshaded, linear), both mappers
// at the step 0.5 without automatic adjustment or jitter, in one 96 x 96 window without
// multisampling, seen obliquely. A case changes it before the first frame.
struct Scene
{
  vtkSmartPointer<vtkImageData> Image = raymarch_test::Phantom(PhantomSize);
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkRayMarchVolumeMapper> Ours;
  vtkNew<vtkGPUVolumeRayCastMapper> Theirs;
  Messages OursMessages{ Ours };
  Messages TheirMessages{ Theirs };

  Scene()
  {
    this->Window->SetSize(96, 96);
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->AddRenderer(this->Renderer);
    vtkRayMarchPhantomSource::ApplyTransferFunction(this->Property, this->Range());
    this->Property->SetInterpolationTypeToLinear();
    this->Property->ShadeOff();
    this->Ours->SetAutoAdjustSampleDistances(0);
    this->Ours->SetSampleDistance(0.5);
    this->Theirs->SetAutoAdjustSampleDistances(0);
    this->Theirs->SetSampleDistance(0.5);
    this->Theirs->SetUseJittering(0);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
  }

  const double* Range() { return this->Image->GetScalarRange(); }
  // The density fraction d of the phantom's range as a scalar.
  double Scalar(double d) { return this->Range()[0] + d * (this->Range()[1] - this->Range()[0]); }

  void Both(const std::function<void(vtkVolumeMapper*)>& apply)
  {
    apply(this->Ours);
    apply(this->Theirs);
  }

  // After the case: the input, and the camera on the volume's box.
  void Frame()
  {
    this->Both([this](vtkVolumeMapper* mapper) { mapper->SetInputData(this->Image); });
    this->Volume->SetMapper(this->Theirs);
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Azimuth(30);
    this->Renderer->GetActiveCamera()->Elevation(20);
    this->Renderer->ResetCameraClippingRange();
  }

  vtkSmartPointer<vtkImageData> Render(vtkVolumeMapper* mapper)
  {
    this->Volume->SetMapper(mapper);
    return raymarch_test::Capture(this->Window);
  }
};

// A case: what it sets (for its line), the word ours' refusal must contain, the base scene
// (what the case has besides the setting) and the setting.
struct SettingCase
{
  std::string Name;    // the test's name
  std::string Setting; // printed
  std::string Refusal; // a refusal must name it
  std::function<void(Scene&)> Base;
  std::function<void(Scene&)> Apply;
  // Whether the setting changes VTK's image of the base (asserted); false only where VTK
  // ignores it, and then ours must ignore it too.
  bool ChangesVTKImage = true;
};

// gtest prints a case by its name (instead of its raw bytes).
void PrintTo(const SettingCase& setting, std::ostream* os)
{
  *os << setting.Name;
}

void Nothing(Scene&) {}

void Shaded(Scene& s)
{
  s.Property->ShadeOn();
  s.Property->SetAmbient(0.2);
  s.Property->SetDiffuse(0.7);
  s.Property->SetSpecular(0.3);
  s.Property->SetSpecularPower(12);
}

// A float lattice of nx x n x n points, spacing (sx, 1, 1), of f = 10 (x + y) (x, y physical):
// a diagonal ramp whose normal lies in the x-y plane.
vtkSmartPointer<vtkImageData> DiagonalRamp(int nx, int n, double sx)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(nx, n, n);
  image->SetSpacing(sx, 1.0, 1.0);
  image->AllocateScalars(VTK_FLOAT, 1);
  auto* f = static_cast<float*>(image->GetScalarPointer());
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < nx; ++i)
      {
        *f++ = static_cast<float>(10.0 * (i * sx + j));
      }
    }
  }
  return image;
}

// Lighting coefficients that add up to 2.3: lit colours past white where the light faces the
// surface.
void BrightLighting(Scene& s)
{
  s.Property->SetAmbient(0.6);
  s.Property->SetDiffuse(0.9);
  s.Property->SetSpecular(0.8);
}

vtkSmartPointer<vtkPlane> Plane(double ox, double oy, double oz, double nx, double ny, double nz)
{
  auto plane = vtkSmartPointer<vtkPlane>::New();
  plane->SetOrigin(ox, oy, oz);
  plane->SetNormal(nx, ny, nz);
  return plane;
}

// An oblique plane through the phantom keeping the side its normal points to.
vtkSmartPointer<vtkPlane> ObliquePlane()
{
  return Plane(Centre, Centre, 36, 0.2, -0.3, -1);
}

// The points' bounding box as lines, yellow.
void AddOutline(Scene& s)
{
  vtkNew<vtkOutlineSource> box;
  box->SetBounds(0, PhantomSize - 1, 0, PhantomSize - 1, 0, PhantomSize - 1);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(box->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.9, 0.8, 0.1);
  s.Renderer->AddActor(actor);
}

void AddSphere(Scene& s, double radius, double opacity)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(Centre, Centre, 45);
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.2, 0.4, 1.0);
  actor->GetProperty()->SetOpacity(opacity);
  s.Renderer->AddActor(actor);
}

// The phantom's scalars mirrored in its range (air the highest value), as a new array.
vtkSmartPointer<vtkDataArray> Inverted(vtkImageData* image, const char* name)
{
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const double* range = scalars->GetRange();
  vtkSmartPointer<vtkDataArray> inverted;
  inverted.TakeReference(scalars->NewInstance());
  inverted->DeepCopy(scalars);
  inverted->SetName(name);
  for (vtkIdType i = 0; i < inverted->GetNumberOfTuples(); ++i)
  {
    inverted->SetTuple1(i, range[0] + range[1] - scalars->GetTuple1(i));
  }
  return inverted;
}

// A gray colour function from black to white over the range.
vtkSmartPointer<vtkPiecewiseFunction> GrayRamp(Scene& s)
{
  auto gray = vtkSmartPointer<vtkPiecewiseFunction>::New();
  gray->AddPoint(s.Range()[0], 0.0);
  gray->AddPoint(s.Range()[1], 1.0);
  return gray;
}

// Opacity rising from 0 to 1 over the range, as projections are commonly set up.
void ProjectionOpacity(Scene& s)
{
  vtkPiecewiseFunction* opacity = s.Property->GetScalarOpacity();
  opacity->RemoveAllPoints();
  opacity->AddPoint(s.Range()[0], 0.0);
  opacity->AddPoint(s.Range()[1], 1.0);
}

void Blend(Scene& s, int mode)
{
  s.Both([mode](vtkVolumeMapper* m) { m->SetBlendMode(mode); });
}

void IsoValues(Scene& s, const std::vector<double>& fractions)
{
  vtkRayMarchPhantomSource::ApplyTransferFunction(s.Property, s.Range(), true);
  for (size_t i = 0; i < fractions.size(); ++i)
  {
    s.Property->GetIsoSurfaceValues()->SetValue(static_cast<int>(i), s.Scalar(fractions[i]));
  }
  Blend(s, vtkVolumeMapper::ISOSURFACE_BLEND);
}

void Crop(Scene& s, int flags, double low = 0.25, double high = 0.75)
{
  const double a = low * (PhantomSize - 1), b = high * (PhantomSize - 1);
  s.Both(
    [=](vtkVolumeMapper* m)
    {
      m->CroppingOn();
      m->SetCroppingRegionPlanes(a, b, a, b, a, b);
      m->SetCroppingRegionFlags(flags);
    });
}

void GradientOpacity(Scene& s)
{
  // Flat regions fade, edges stay; over VTK's magnitude scale 0 .. (max - min) / 4.
  const double top = 0.25 * (s.Range()[1] - s.Range()[0]);
  vtkNew<vtkPiecewiseFunction> gradient;
  gradient->AddPoint(0.0, 0.05);
  gradient->AddPoint(0.02 * top, 0.3);
  gradient->AddPoint(0.1 * top, 1.0);
  s.Property->SetGradientOpacity(gradient);
}

vtkSmartPointer<vtkLight> Light(int type, double x, double y, double z)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetLightType(type);
  light->SetPosition(x, y, z);
  // A camera light's coordinates are the camera's (it sits at 0, looking down -z).
  const double focal = type == VTK_LIGHT_TYPE_CAMERA_LIGHT ? 0.0 : Centre;
  light->SetFocalPoint(focal, focal, focal);
  return light;
}

// What the second of two components holds.
enum class Second
{
  Mirrored, // the phantom mirrored in its range
  HalfBody  // the phantom where x < the centre, the minimum (air) elsewhere
};

// The phantom as the first component and `second` as the second (and third), of
// `components` (2 or 3; or 4: RGBA in unsigned char, r = d, g = 1 - d, b = d / 2, a = d of
// the density d).
vtkSmartPointer<vtkImageData> MultiComponent(vtkImageData* phantom,
  int components,
  Second second = Second::Mirrored)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(phantom);
  vtkDataArray* scalars = phantom->GetPointData()->GetScalars();
  const double* range = scalars->GetRange();
  const vtkIdType n = scalars->GetNumberOfTuples();
  vtkSmartPointer<vtkDataArray> out;
  if (components < 4)
  {
    out = vtkSmartPointer<vtkShortArray>::New();
  }
  else
  {
    out = vtkSmartPointer<vtkUnsignedCharArray>::New();
  }
  out->SetNumberOfComponents(components);
  out->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double v = scalars->GetTuple1(i);
    if (components < 4)
    {
      out->SetComponent(i, 0, v);
      const bool half = i % PhantomSize < PhantomSize / 2;
      for (int c = 1; c < components; ++c)
      {
        out->SetComponent(
          i, c, second == Second::Mirrored ? range[0] + range[1] - v : (half ? v : range[0]));
      }
    }
    else
    {
      const double d = (v - range[0]) / (range[1] - range[0]);
      const double rgba[4] = { 255 * d, 255 * (1 - d), 127 * d, 255 * d };
      for (int c = 0; c < 4; ++c)
      {
        out->SetComponent(i, c, rgba[c]);
      }
    }
  }
  image->GetPointData()->SetScalars(out);
  return image;
}

// The phantom's values as cell scalars of an image one point larger along each axis (cell
// centres on the phantom's points); `keepPoints`: the points keep a mirrored array too.
vtkSmartPointer<vtkImageData> CellImage(vtkImageData* phantom, bool keepPoints)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(PhantomSize + 1, PhantomSize + 1, PhantomSize + 1);
  image->SetOrigin(-0.5, -0.5, -0.5);
  vtkSmartPointer<vtkDataArray> cells;
  cells.TakeReference(phantom->GetPointData()->GetScalars()->NewInstance());
  cells->DeepCopy(phantom->GetPointData()->GetScalars());
  cells->SetName("cells");
  image->GetCellData()->SetScalars(cells);
  if (keepPoints)
  {
    vtkNew<vtkFloatArray> points;
    points->SetName("points");
    points->SetNumberOfTuples(image->GetNumberOfPoints());
    points->FillValue(static_cast<float>(phantom->GetScalarRange()[0]));
    image->GetPointData()->SetScalars(points);
  }
  return image;
}

// The phantom in `components` components (MultiComponent), each after the first with its own
// functions: colour black to (0.2, 0.9, 0.3) (component 1) or (0.9, 0.9, 0.1) (component 2)
// over the range, opacity 0 up to 60 % of it, then rising to 0.05 (0.02) at the top.
void OwnFunctions(Scene& s, int components)
{
  const double low = s.Range()[0], middle = s.Scalar(0.6), high = s.Range()[1];
  s.Image = MultiComponent(s.Image, components);
  for (int c = 1; c < components; ++c)
  {
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(low, 0, 0, 0);
    color->AddRGBPoint(high, c == 1 ? 0.2 : 0.9, 0.9, c == 1 ? 0.3 : 0.1);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(middle, 0.0);
    opacity->AddPoint(high, c == 1 ? 0.05 : 0.02);
    s.Property->SetColor(c, color);
    s.Property->SetScalarOpacity(c, opacity);
  }
}

// An unsigned char mask of the image's points: 1 inside the ball of radius 20 about the
// centre, 0 outside.
vtkSmartPointer<vtkImageData> BallMask(vtkImageData* image)
{
  auto mask = vtkSmartPointer<vtkImageData>::New();
  mask->CopyStructure(image);
  mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* m = static_cast<unsigned char*>(mask->GetScalarPointer());
  for (vtkIdType id = 0; id < mask->GetNumberOfPoints(); ++id)
  {
    double p[3];
    mask->GetPoint(id, p);
    const double d[3] = { p[0] - Centre, p[1] - Centre, p[2] - Centre };
    m[id] = d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < 400.0 ? 1 : 0;
  }
  return mask;
}

// The ball of BallMask as label 1 of a label-map mask, with its own colour and opacity.
void LabelMapBall(Scene& s)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(s.Range()[0], 1.0, 0.2, 0.1);
  color->AddRGBPoint(s.Range()[1], 1.0, 0.9, 0.2);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(s.Range()[0], 0.0);
  opacity->AddPoint(s.Range()[1], 0.3);
  s.Property->SetLabelColor(1, color);
  s.Property->SetLabelScalarOpacity(1, opacity);
  auto mask = BallMask(s.Image);
  s.Ours->SetMaskInput(mask);
  s.Theirs->SetMaskInput(mask);
}

std::vector<SettingCase> Cases()
{
  using M = vtkVolumeMapper;
  std::vector<SettingCase> c;
  auto add = [&c](const std::string& name,
               const std::string& setting,
               const std::string& refusal,
               std::function<void(Scene&)> base,
               std::function<void(Scene&)> apply,
               bool changesVTKImage = true) {
    c.push_back({ name, setting, refusal, std::move(base), std::move(apply), changesVTKImage });
  };

  // vtkVolumeProperty, component 0.
  add("ColorFunction",
    "vtkVolumeProperty colour (RGB function)",
    "colo",
    Nothing,
    [](Scene& s)
    {
      vtkNew<vtkColorTransferFunction> color;
      color->AddRGBPoint(s.Range()[0], 0.1, 0.0, 0.4);
      color->AddRGBPoint(s.Scalar(0.4), 0.9, 0.2, 0.1);
      color->AddRGBPoint(s.Range()[1], 0.2, 1.0, 0.6);
      s.Property->SetColor(color);
    });
  add("GrayFunction",
    "vtkVolumeProperty colour (a gray function, no RGB function)",
    "gray",
    Nothing,
    [](Scene& s)
    {
      // A new property: the phantom's opacity, the colour a gray ramp over the range.
      auto property = vtkSmartPointer<vtkVolumeProperty>::New();
      property->SetScalarOpacity(s.Property->GetScalarOpacity());
      property->SetInterpolationTypeToLinear();
      property->SetColor(GrayRamp(s));
      s.Volume->SetProperty(property);
    });
  // VTK 9.1 keeps rendering with the RGB function a gray one replaces (its image does not
  // change at all): ours must not change either, or refuse.
  add(
    "GrayFunctionAfterRGB",
    "vtkVolumeProperty colour (a gray function after an RGB one)",
    "gray",
    Nothing,
    [](Scene& s) { s.Property->SetColor(GrayRamp(s)); },
    false);
  add("ScalarOpacity",
    "vtkVolumeProperty scalar opacity",
    "opacity",
    Nothing,
    [](Scene& s)
    {
      vtkPiecewiseFunction* opacity = s.Property->GetScalarOpacity();
      opacity->RemoveAllPoints();
      opacity->AddPoint(s.Scalar(0.1), 0.0);
      opacity->AddPoint(s.Scalar(0.5), 0.02);
      opacity->AddPoint(s.Range()[1], 0.3);
    });
  add("ScalarOpacityUnitDistance",
    "ScalarOpacityUnitDistance 3",
    "UnitDistance",
    Nothing,
    [](Scene& s) { s.Property->SetScalarOpacityUnitDistance(3.0); });
  add("InterpolationNearest",
    "InterpolationType nearest",
    "nterpolation",
    Nothing,
    [](Scene& s) { s.Property->SetInterpolationTypeToNearest(); });
  add("Shade",
    "Shade on (the default headlight, default coefficients)",
    "hade",
    Nothing,
    [](Scene& s) { s.Property->ShadeOn(); });
  add("Ambient",
    "Ambient 0.6 (shaded)",
    "mbient",
    Shaded,
    [](Scene& s) { s.Property->SetAmbient(0.6); });
  add("Diffuse",
    "Diffuse 0.3 (shaded)",
    "iffuse",
    Shaded,
    [](Scene& s) { s.Property->SetDiffuse(0.3); });
  add("Specular",
    "Specular 0.8 (shaded)",
    "pecular",
    Shaded,
    [](Scene& s) { s.Property->SetSpecular(0.8); });
  add("SpecularPower",
    "SpecularPower 50 (shaded)",
    "pecular",
    Shaded,
    [](Scene& s) { s.Property->SetSpecularPower(50); });
  // VTK 9.1 divides each axis's tap difference (1 / (N - 1) of the texture apart) by the
  // spacing: its normal takes N / (N - 1) on each axis, which tilts it on a lattice of
  // unequal axes (none on the phantom's cube).
  add("ShadeUnequalAxes",
    "Shade on, a 4 x 48 x 48 lattice (spacing 15.7, 1, 1) of a diagonal ramp",
    "hade",
    Shaded,
    [](Scene& s)
    {
      s.Image = DiagonalRamp(4, 48, 47.0 / 3.0);
      vtkRayMarchPhantomSource::ApplyTransferFunction(s.Property, s.Range());
    });
  add("GradientOpacity", "gradient opacity (unshaded)", "gradient", Nothing, GradientOpacity);
  add("GradientOpacityShaded", "gradient opacity (shaded)", "gradient", Shaded, GradientOpacity);
  add("DisableGradientOpacity",
    "DisableGradientOpacity on (a gradient function set)",
    "gradient",
    GradientOpacity,
    [](Scene& s) { s.Property->DisableGradientOpacityOn(); });
  add("IsoSurfaceValues",
    "IsoSurfaceValues: two values, shaded",
    "iso",
    Shaded,
    [](Scene& s) {
      IsoValues(s, { 0.2, 0.45 });
    });
  add(
    "UseClippedVoxelIntensity",
    "UseClippedVoxelIntensity on (shaded, one plane)",
    "ClippedVoxelIntensity",
    [](Scene& s)
    {
      Shaded(s);
      s.Both([](M* m) { m->AddClippingPlane(ObliquePlane()); });
    },
    [](Scene& s) { s.Property->UseClippedVoxelIntensityOn(); });
  add(
    "ClippedVoxelIntensity",
    "ClippedVoxelIntensity at 60 % of the range (shaded, one plane)",
    "ClippedVoxelIntensity",
    [](Scene& s)
    {
      Shaded(s);
      s.Property->UseClippedVoxelIntensityOn();
      s.Both([](M* m) { m->AddClippingPlane(ObliquePlane()); });
    },
    [](Scene& s) { s.Property->SetClippedVoxelIntensity(s.Scalar(0.6)); });
  add("TransferFunction2D",
    "TransferFunctionMode TF_2D with a 2D function",
    "2D",
    Nothing,
    [](Scene& s) { vtkRayMarchPhantomSource::ApplyTransferFunction2D(s.Property); });
  add(
    "TransferFunction2DDisableGradientOpacity",
    "DisableGradientOpacity on with TF_2D (VTK reads the 2D function at gradient magnitude 0)",
    "2D",
    [](Scene& s) { vtkRayMarchPhantomSource::ApplyTransferFunction2D(s.Property); },
    [](Scene& s) { s.Property->DisableGradientOpacityOn(); });
  add(
    "GradientOpacityClippedVoxelIntensity",
    "UseClippedVoxelIntensity with gradient opacity, unshaded (one plane)",
    "ClippedVoxelIntensity",
    [](Scene& s)
    {
      GradientOpacity(s);
      s.Both([](M* m) { m->AddClippingPlane(ObliquePlane()); });
    },
    [](Scene& s)
    {
      s.Property->UseClippedVoxelIntensityOn();
      s.Property->SetClippedVoxelIntensity(s.Scalar(0.6));
    });
  add(
    "TransferFunction2DClippedVoxelIntensity",
    "UseClippedVoxelIntensity with TF_2D (one plane; its gradient magnitude)",
    "ClippedVoxelIntensity",
    [](Scene& s)
    {
      vtkRayMarchPhantomSource::ApplyTransferFunction2D(s.Property);
      s.Both([](M* m) { m->AddClippingPlane(ObliquePlane()); });
    },
    [](Scene& s)
    {
      s.Property->UseClippedVoxelIntensityOn();
      s.Property->SetClippedVoxelIntensity(s.Scalar(0.6));
    });
  add("IndependentComponents3",
    "IndependentComponents on, 3 components (own functions)",
    "component",
    Nothing,
    [](Scene& s)
    {
      // Components 1 and 2 are the mirrored phantom, with their own colours and opacities.
      OwnFunctions(s, 3);
    });
  add("IndependentComponents2",
    "IndependentComponents on, 2 components (own functions)",
    "component",
    Nothing,
    [](Scene& s)
    {
      // Component 1 is the mirrored phantom, over the same range.
      OwnFunctions(s, 2);
    });
  add(
    "ComponentWeight",
    "ComponentWeight 0.3 of component 1 (independent, 2 components)",
    "component",
    [](Scene& s)
    {
      s.Image = MultiComponent(s.Image, 2);
      s.Property->SetColor(1, s.Property->GetRGBTransferFunction(0));
      s.Property->SetScalarOpacity(1, s.Property->GetScalarOpacity(0));
    },
    [](Scene& s) { s.Property->SetComponentWeight(1, 0.3); });
  add("DependentComponents2",
    "IndependentComponents off, 2 components (colour, opacity)",
    "component",
    Nothing,
    [](Scene& s)
    {
      s.Image = MultiComponent(s.Image, 2, Second::HalfBody);
      s.Property->IndependentComponentsOff();
    });
  add("DependentComponents4",
    "IndependentComponents off, 4 components (RGBA)",
    "component",
    Nothing,
    [](Scene& s)
    {
      s.Image = MultiComponent(s.Image, 4);
      s.Property->IndependentComponentsOff();
      vtkPiecewiseFunction* opacity = s.Property->GetScalarOpacity();
      opacity->RemoveAllPoints();
      opacity->AddPoint(0, 0.0);
      opacity->AddPoint(255, 0.1);
    });

  // vtkGPUVolumeRayCastMapper's mask (ours has the same settings).
  add("MaskBinary",
    "SetMaskInput, MaskType binary (a ball about the centre)",
    "mask",
    Nothing,
    [](Scene& s)
    {
      auto mask = BallMask(s.Image);
      s.Ours->SetMaskInput(mask);
      s.Ours->SetMaskTypeToBinary();
      s.Theirs->SetMaskInput(mask);
      s.Theirs->SetMaskTypeToBinary();
    });
  add("MaskLabelMap",
    "SetMaskInput, MaskType label map (VTK's default; the ball as label 1, its own functions)",
    "label-map",
    Nothing,
    LabelMapBall);
  // VTK 9.1 composites the lit colour of TF_2D and of a label unclamped (computeLighting),
  // the 1D table's clamped (computeColor): lighting whose terms add up past 1 shows it.
  add(
    "TransferFunction2DShadedBright",
    "Ambient 0.6, Diffuse 0.9, Specular 0.8 under TF_2D, shaded",
    "2D",
    [](Scene& s)
    {
      vtkRayMarchPhantomSource::ApplyTransferFunction2D(s.Property);
      Shaded(s);
    },
    BrightLighting);
  add(
    "MaskLabelMapShadedBright",
    "Ambient 0.6, Diffuse 0.9, Specular 0.8 through a label map, shaded",
    "label-map",
    [](Scene& s)
    {
      LabelMapBall(s);
      Shaded(s);
    },
    BrightLighting);

  // vtkVolumeMapper, vtkAbstractVolumeMapper, vtkAbstractMapper.
  add("BlendMaximumIntensity",
    "BlendMode MAXIMUM_INTENSITY",
    "blend",
    ProjectionOpacity,
    [](Scene& s) { Blend(s, M::MAXIMUM_INTENSITY_BLEND); });
  add(
    "BlendMinimumIntensity",
    "BlendMode MINIMUM_INTENSITY (the phantom inverted)",
    "blend",
    [](Scene& s)
    {
      s.Image->GetPointData()->SetScalars(Inverted(s.Image, "inverted"));
      ProjectionOpacity(s);
    },
    [](Scene& s) { Blend(s, M::MINIMUM_INTENSITY_BLEND); });
  add("BlendAverageIntensity",
    "BlendMode AVERAGE_INTENSITY",
    "blend",
    ProjectionOpacity,
    [](Scene& s) { Blend(s, M::AVERAGE_INTENSITY_BLEND); });
  add(
    "AverageIPScalarRange",
    "AverageIPScalarRange above 10 % of the range (average blend)",
    "AverageIPScalarRange",
    [](Scene& s)
    {
      ProjectionOpacity(s);
      Blend(s, M::AVERAGE_INTENSITY_BLEND);
    },
    [](Scene& s)
    {
      const double low = s.Scalar(0.1), high = s.Range()[1];
      s.Both([=](M* m) { m->SetAverageIPScalarRange(low, high); });
    });
  add("BlendAdditive",
    "BlendMode ADDITIVE",
    "blend",
    ProjectionOpacity,
    [](Scene& s) { Blend(s, M::ADDITIVE_BLEND); });
  add("BlendIsoSurface",
    "BlendMode ISOSURFACE (one iso value)",
    "iso",
    Nothing,
    [](Scene& s) { IsoValues(s, { 0.45 }); });
  add("BlendSlice",
    "BlendMode SLICE (vtkVolumeProperty::SliceFunction, a plane)",
    "blend",
    Nothing,
    [](Scene& s)
    {
      s.Property->SetSliceFunction(Plane(Centre, Centre, Centre, 0.3, 0.2, 1));
      Blend(s, M::SLICE_BLEND);
    });
  add(
    "GradientOpacityMaximumIntensity",
    "gradient opacity with MAXIMUM_INTENSITY",
    "gradient",
    [](Scene& s)
    {
      ProjectionOpacity(s);
      Blend(s, M::MAXIMUM_INTENSITY_BLEND);
    },
    GradientOpacity);
  add("CroppingSubVolume",
    "Cropping on, CroppingRegionFlags subvolume",
    "ropping",
    Nothing,
    [](Scene& s) { Crop(s, VTK_CROP_SUBVOLUME); });
  add("CroppingFence",
    "CroppingRegionFlags fence",
    "ropping",
    Nothing,
    [](Scene& s) { Crop(s, VTK_CROP_FENCE, 0.4, 0.6); }); // at 0.25, 0.75 it removes only air
  add("CroppingInvertedFence",
    "CroppingRegionFlags inverted fence",
    "ropping",
    Nothing,
    [](Scene& s) { Crop(s, VTK_CROP_INVERTED_FENCE, 0.45, 0.55); });
  add("CroppingCross",
    "CroppingRegionFlags cross",
    "ropping",
    Nothing,
    [](Scene& s) { Crop(s, VTK_CROP_CROSS); });
  add("CroppingInvertedCross",
    "CroppingRegionFlags inverted cross",
    "ropping",
    Nothing,
    [](Scene& s) { Crop(s, VTK_CROP_INVERTED_CROSS); });
  add("CroppingArbitraryFlags",
    "CroppingRegionFlags 0x5a3c96f",
    "ropping",
    Nothing,
    [](Scene& s) { Crop(s, 0x5a3c96f); });
  add(
    "CroppingRegionPlanes",
    "CroppingRegionPlanes off-centre (inverted cross)",
    "ropping",
    [](Scene& s) { Crop(s, VTK_CROP_INVERTED_CROSS); },
    [](Scene& s) { Crop(s, VTK_CROP_INVERTED_CROSS, 0.1, 0.6); });
  add("ClippingPlane",
    "a clipping plane",
    "clip",
    Nothing,
    [](Scene& s) { s.Both([](M* m) { m->AddClippingPlane(ObliquePlane()); }); });
  add("ClippingPlanes",
    "three clipping planes",
    "clip",
    Nothing,
    [](Scene& s)
    {
      s.Both(
        [](M* m)
        {
          m->AddClippingPlane(ObliquePlane());
          m->AddClippingPlane(Plane(25, Centre, Centre, 1, 0.4, 0));
          m->AddClippingPlane(Plane(Centre, 10, Centre, 0, 1, 0.1));
        });
    });
  add(
    "SelectScalarArrayByName",
    "ScalarMode point field data, SelectScalarArray(name)",
    "scalar",
    [](Scene& s) { s.Image->GetPointData()->AddArray(Inverted(s.Image, "inverted")); },
    [](Scene& s)
    {
      s.Both(
        [](M* m)
        {
          m->SetScalarModeToUsePointFieldData();
          m->SelectScalarArray("inverted");
        });
    });
  add(
    "SelectScalarArrayById",
    "ScalarMode point field data, SelectScalarArray(id)",
    "scalar",
    [](Scene& s) { s.Image->GetPointData()->AddArray(Inverted(s.Image, "inverted")); },
    [](Scene& s)
    {
      int id = -1;
      s.Image->GetPointData()->GetAbstractArray("inverted", id);
      s.Both(
        [id](M* m)
        {
          m->SetScalarModeToUsePointFieldData();
          m->SelectScalarArray(id);
        });
    });
  add("CellScalars",
    "cell scalars (an image with cell data only)",
    "cell",
    Nothing,
    [](Scene& s) { s.Image = CellImage(s.Image, false); });
  add("ScalarModeCellData",
    "ScalarMode cell data (point and cell scalars)",
    "cell",
    Nothing,
    [](Scene& s)
    {
      s.Image = CellImage(s.Image, true);
      s.Both([](M* m) { m->SetScalarModeToUseCellData(); });
    });

  // The renderer the mapper sees.
  add("SceneLight",
    "a scene light instead of the headlight (shaded)",
    "light",
    Shaded,
    [](Scene& s) { s.Renderer->AddLight(Light(VTK_LIGHT_TYPE_SCENE_LIGHT, 120, -40, 90)); });
  add("CameraLight",
    "a camera light instead of the headlight (shaded)",
    "light",
    Shaded,
    [](Scene& s) { s.Renderer->AddLight(Light(VTK_LIGHT_TYPE_CAMERA_LIGHT, 1, 1, 1)); });
  add("HeadlightColour",
    "a headlight of colour (1, 0.6, 0.3) and intensity 0.7 (shaded)",
    "light",
    Shaded,
    [](Scene& s)
    {
      auto light = Light(VTK_LIGHT_TYPE_HEADLIGHT, 0, 0, 1);
      light->SetColor(1.0, 0.6, 0.3);
      light->SetIntensity(0.7);
      s.Renderer->AddLight(light);
    });
  add("TwoLights",
    "two lights: a headlight and a scene light (shaded)",
    "light",
    Shaded,
    [](Scene& s)
    {
      s.Renderer->AddLight(Light(VTK_LIGHT_TYPE_HEADLIGHT, 0, 0, 1));
      auto scene = Light(VTK_LIGHT_TYPE_SCENE_LIGHT, -60, 100, 40);
      scene->SetIntensity(0.5);
      s.Renderer->AddLight(scene);
    });
  add(
    "NoLights",
    "no light in the renderer (AutomaticLightCreation off; shaded, on a blue background)",
    "light",
    [](Scene& s)
    {
      Shaded(s);
      s.Renderer->SetBackground(0.2, 0.3, 0.6); // so that a black volume shows
    },
    [](Scene& s) { s.Renderer->AutomaticLightCreationOff(); });
  add("PositionalLight",
    "a positional scene light, cone angle 25, attenuation (shaded)",
    "light",
    Shaded,
    [](Scene& s)
    {
      auto light = Light(VTK_LIGHT_TYPE_SCENE_LIGHT, 80, -30, 90);
      light->PositionalOn();
      light->SetConeAngle(25);
      light->SetAttenuationValues(1, 0.005, 0);
      s.Renderer->AddLight(light);
    });
  add("TwoSidedLightingOff",
    "TwoSidedLighting off (shaded)",
    "TwoSided",
    Shaded,
    [](Scene& s) { s.Renderer->TwoSidedLightingOff(); });
  add("OpaqueActor",
    "an opaque actor through the volume",
    "actor",
    Nothing,
    [](Scene& s) { AddSphere(s, 14, 1.0); });
  add("TranslucentActor",
    "a translucent actor (no depth peeling)",
    "actor",
    Nothing,
    [](Scene& s) { AddSphere(s, 14, 0.4); });
  add("DepthPeeling",
    "UseDepthPeeling on, translucent actor (volumes not peeled)",
    "peel",
    Nothing,
    [](Scene& s)
    {
      AddSphere(s, 14, 0.4);
      s.Window->SetAlphaBitPlanes(1);
      s.Renderer->UseDepthPeelingOn();
    });
  add("DepthPeelingForVolumes",
    "UseDepthPeeling and UseDepthPeelingForVolumes, translucent actor",
    "UseDepthPeelingForVolumes",
    Nothing,
    [](Scene& s)
    {
      AddSphere(s, 14, 0.4);
      s.Window->SetAlphaBitPlanes(1);
      s.Renderer->UseDepthPeelingOn();
      s.Renderer->UseDepthPeelingForVolumesOn();
    });
  // Without other props VTK's multisampled image is its image without (89.5 dB): with them.
  add("MultiSamplesOutline",
    "a multisampled window (8 samples), the box's outline",
    "sampl",
    AddOutline,
    [](Scene& s) { s.Window->SetMultiSamples(8); });
  add(
    "MultiSamplesOpaqueActor",
    "a multisampled window (8 samples), an opaque actor",
    "sampl",
    [](Scene& s) { AddSphere(s, 14, 1.0); },
    [](Scene& s) { s.Window->SetMultiSamples(8); });

  // vtkGPUVolumeRayCastMapper's settings that ours shares.
  add("SampleDistance",
    "SampleDistance 1.3 (AutoAdjustSampleDistances off)",
    "SampleDistance",
    Nothing,
    [](Scene& s)
    {
      s.Ours->SetSampleDistance(1.3);
      s.Theirs->SetSampleDistance(1.3);
    });
  add("AutoAdjustSampleDistances",
    "AutoAdjustSampleDistances on",
    "AutoAdjust",
    Nothing,
    [](Scene& s)
    {
      s.Ours->AutoAdjustSampleDistancesOn();
      s.Theirs->AutoAdjustSampleDistancesOn();
    });
  // At the step 0.5 VTK's jitter moves its image only to 64.7 dB: at 2, visibly.
  add(
    "UseJittering",
    "UseJittering on (SampleDistance 2)",
    "itter",
    [](Scene& s)
    {
      s.Ours->SetSampleDistance(2.0);
      s.Theirs->SetSampleDistance(2.0);
    },
    [](Scene& s)
    {
      s.Ours->UseJitteringOn();
      s.Theirs->UseJitteringOn();
    });
  return c;
}

// VTK's image of the case's base scene, to show that the setting changes it.
vtkSmartPointer<vtkImageData> BaseImageOfVTK(const SettingCase& setting)
{
  Scene scene;
  setting.Base(scene);
  scene.Frame();
  return scene.Render(scene.Theirs);
}

void WriteImages(const std::string& name, vtkImageData* ours, vtkImageData* theirs)
{
  const std::string prefix = raymarch_test::OutputDirectory() + "/TestVTKSettings-" + name;
  raymarch_test::WritePNG(ours, prefix + "-raymarch.png");
  raymarch_test::WritePNG(theirs, prefix + "-vtk.png");
  if (auto heat = vtkRayMarchImageMetrics::HeatMap(ours, theirs))
  {
    raymarch_test::WritePNG(heat, prefix + "-diff.png");
  }
}

std::string Decibels(double psnr)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(2) << psnr << " dB";
  return text.str();
}

// The text of the first vtkErrorMacro in `errors` ("ERROR: In <file>, line <n>\n<class>
// (<address>): <text>\n\n").
std::string FirstError(const std::string& errors)
{
  const size_t start = errors.find("): ");
  if (start == std::string::npos)
  {
    return errors.substr(0, errors.find('\n'));
  }
  return errors.substr(start + 3, errors.find('\n', start) - start - 3);
}

class VTKSettings : public testing::TestWithParam<SettingCase>
{
};

TEST_P(VTKSettings, RendersAsVTKOrIsRefused)
{
  const SettingCase& setting = GetParam();
  Scene scene;
  setting.Base(scene);
  setting.Apply(scene);
  scene.Frame();
  auto theirs = scene.Render(scene.Theirs);
  ASSERT_EQ(scene.TheirMessages.Errors, "")
    << "vtkGPUVolumeRayCastMapper refuses the scene of '" << setting.Setting << "'";
  ASSERT_GT(mapper_stage::LitShare(theirs), 0.02)
    << "VTK's image of '" << setting.Setting << "' is (nearly) black: the case shows nothing";
  auto ours = scene.Render(scene.Ours);

  const auto change = vtkRayMarchImageMetrics::Compare(theirs, BaseImageOfVTK(setting));
  const std::string moves =
    "; the setting moves VTK's image to " + Decibels(change.PSNR) + " from its base";
  if (setting.ChangesVTKImage)
  {
    EXPECT_FALSE(MeetsTarget(change))
      << "'" << setting.Setting << "' changes VTK's image too little to be tested: "
      << vtkRayMarchImageMetrics::Format(change);
  }
  else
  {
    EXPECT_TRUE(MeetsTarget(change)) << "VTK's image changes after all with '" << setting.Setting
                                     << "': " << vtkRayMarchImageMetrics::Format(change);
  }

  if (!scene.OursMessages.Errors.empty())
  {
    std::cout << "VTKSettings " << setting.Setting
              << ": refused: " << FirstError(scene.OursMessages.Errors) << moves << "\n";
    EXPECT_NE(scene.OursMessages.Errors.find(setting.Refusal), std::string::npos)
      << "the refusal does not name the setting ('" << setting.Refusal << "')";
    return;
  }
  const auto m = vtkRayMarchImageMetrics::Compare(ours, theirs);
  const bool matches = MeetsTarget(m);
  std::cout << "VTKSettings " << setting.Setting << ": "
            << (matches ? "matches VTK at " + Decibels(m.PSNR)
                        : std::string("FAILS, silently different from VTK"))
            << " (" << vtkRayMarchImageMetrics::Format(m) << ")" << moves << "\n";
  if (!matches || std::getenv("RAYMARCH_KEEP_IMAGES"))
  {
    WriteImages(setting.Name, ours, theirs);
  }
  EXPECT_TRUE(matches) << "ours neither matches VTK (needs >= " << MinPSNR
                       << " dB and >= " << 100 * MinWithin2 << " % within 2/255) nor refuses '"
                       << setting.Setting << "'; images in " << raymarch_test::OutputDirectory();
}

INSTANTIATE_TEST_SUITE_P(Walk,
  VTKSettings,
  testing::ValuesIn(Cases()),
  [](const testing::TestParamInfo<SettingCase>& info) { return info.param.Name; });
}
