// raymarch-compare's scene: the volume (the phantom or a file), the sample distance, the
// property both mappers share, the clipping planes, and the camera.

#include "CompareCommon.h"

#include "raymarchCommandLine.h"
#include "raymarchPresets.h"
#include "raymarchVolumeIO.h"

#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchTissuePreset.h"
#include "vtkRayMarchVolumeMapper.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourValues.h>
#include <vtkDataArray.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace fs = std::filesystem;

namespace raymarchCompare
{
namespace
{

int PhantomScalarType(const std::string& name)
{
  static const std::map<std::string, int> types = { { "uchar", VTK_UNSIGNED_CHAR },
    { "short", VTK_SHORT },
    { "ushort", VTK_UNSIGNED_SHORT },
    { "int", VTK_INT },
    { "float", VTK_FLOAT },
    { "double", VTK_DOUBLE } };
  return types.at(name);
}

/**
 * Opacities at or below 1e-4 (which VTK 9.1 leaves uncorrected): soft tissue faint and
 * white at 8e-5 per unit, bone (d >= 0.5) at 0.05.
 */
void FaintTransferFunction(vtkVolumeProperty* property, const double range[2])
{
  auto s = [&](double d) { return range[0] + d * (range[1] - range[0]); };
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(s(0.0), 1.0, 1.0, 1.0);
  color->AddRGBPoint(s(1.0), 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(s(0.0), 0.0);
  opacity->AddPoint(s(0.1), 0.0);
  opacity->AddPoint(s(0.12), 8e-5);
  opacity->AddPoint(s(0.45), 8e-5);
  opacity->AddPoint(s(0.5), 0.05);
  opacity->AddPoint(s(1.0), 0.05);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
}

/**
 * Two narrow CT windows, in HU, whose opacity steps are one unit wide as in common CT
 * presets: lung 0 at -600 HU, 0.1 from -599 to -401, 0 from -400; fat 0 at -100 HU, 0.15
 * from -99 to -31, 0 from -30; everything else transparent. Lung pink, fat yellow.
 */
void FatLungTransferFunction(vtkVolumeProperty* property)
{
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(-400.0, 0.9, 0.55, 0.5);
  color->AddRGBPoint(-100.0, 0.95, 0.85, 0.4);
  vtkNew<vtkPiecewiseFunction> opacity;
  const double steps[][2] = { { -600.0, 0.0 },
    { -599.0, 0.1 },
    { -401.0, 0.1 },
    { -400.0, 0.0 },
    { -100.0, 0.0 },
    { -99.0, 0.15 },
    { -31.0, 0.15 },
    { -30.0, 0.0 } };
  for (const auto& point : steps)
  {
    opacity->AddPoint(point[0], point[1]);
  }
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
}

/** The phantom or the volume file, and its description for the report. */
void LoadVolume(const Options& o, Scene& scene)
{
  std::string error;
  if (o.Volume == "phantom")
  {
    vtkNew<vtkRayMarchPhantomSource> source;
    source->SetDimensions(o.PhantomSize[0], o.PhantomSize[1], o.PhantomSize[2]);
    source->SetSpacing(o.Spacing[0], o.Spacing[1], o.Spacing[2]);
    source->SetOutputScalarType(PhantomScalarType(o.PhantomType));
    source->Update();
    scene.Image = source->GetOutput();
    std::ostringstream os;
    os << "phantom " << o.PhantomSize[0] << "x" << o.PhantomSize[1] << "x" << o.PhantomSize[2]
       << " " << o.PhantomType << ", spacing " << Join3(o.Spacing);
    scene.VolumeText = os.str();
    return;
  }
  std::error_code ec;
  if (!fs::exists(o.Volume, ec))
  {
    if (o.SkipIfMissing)
    {
      throw Skipped("the volume '" + o.Volume + "' is not on this machine");
    }
    throw RuntimeError("the volume '" + o.Volume + "' does not exist");
  }
  scene.Image = ReadVolume(o.Volume, error);
  if (!scene.Image)
  {
    throw RuntimeError(error);
  }
  int dims[3];
  scene.Image->GetDimensions(dims);
  std::ostringstream os;
  os << fs::path(o.Volume).filename().string() << " " << dims[0] << "x" << dims[1] << "x" << dims[2]
     << " " << scene.Image->GetPointData()->GetScalars()->GetDataTypeAsString() << ", spacing "
     << Join3(scene.Image->GetSpacing());
  scene.VolumeText = os.str();
}

/** The sample distance (physical units), refused when VTK's unbounded loop could not finish. */
void ChooseSampleDistance(const Options& o, Scene& scene, const double bounds[6])
{
  const double* spacing = scene.Image->GetSpacing();
  const double smallest =
    std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  scene.SampleDistance =
    o.SampleDistance > 0.0 ? o.SampleDistance : o.SampleDistanceInVoxels * smallest;
  if (!(scene.SampleDistance > 0.0) || !std::isfinite(scene.SampleDistance))
  {
    throw RuntimeError("the volume's spacing gives no sample distance: give sample-distance");
  }
  const double diagonal = std::sqrt(
    vtkMath::Distance2BetweenPoints(std::array<double, 3>{ bounds[0], bounds[2], bounds[4] }.data(),
      std::array<double, 3>{ bounds[1], bounds[3], bounds[5] }.data()));
  if (diagonal / scene.SampleDistance > vtkRayMarchVolumeMapper::HardSampleLimit)
  {
    std::ostringstream os;
    os << "sample distance " << scene.SampleDistance
       << " is too small for this volume: a ray would take up to "
       << static_cast<long long>(diagonal / scene.SampleDistance) << " samples (at most "
       << vtkRayMarchVolumeMapper::HardSampleLimit << ")";
    throw RuntimeError(os.str());
  }
}

/** The property both mappers share: transfer function, interpolation, lighting, iso values. */
vtkSmartPointer<vtkVolumeProperty> MakeProperty(const Options& o, const double range[2])
{
  auto property = vtkSmartPointer<vtkVolumeProperty>::New();
  std::string error;
  if (o.TransferFunction == "phantom" || o.TransferFunction == "phantom-iso")
  {
    vtkRayMarchPhantomSource::ApplyTransferFunction(
      property, range, o.TransferFunction == "phantom-iso");
  }
  else if (o.TransferFunction == "faint")
  {
    FaintTransferFunction(property, range);
  }
  else if (o.TransferFunction == "ct-fat-lung")
  {
    FatLungTransferFunction(property);
  }
  else if (o.TransferFunction == "tissue")
  {
    vtkRayMarchTissuePreset::ApplyToProperty(property, range);
  }
  else if (!ApplyTransferFunctionPreset(o.TransferFunction, range, property, error))
  {
    throw RuntimeError(error);
  }
  if (o.Interpolation == "linear")
  {
    property->SetInterpolationTypeToLinear();
  }
  else
  {
    property->SetInterpolationTypeToNearest();
  }
  property->SetScalarOpacityUnitDistance(o.ScalarOpacityUnitDistance);
  property->SetShade(o.Shade ? 1 : 0);
  property->SetAmbient(o.Ambient);
  property->SetDiffuse(o.Diffuse);
  property->SetSpecular(o.Specular);
  property->SetSpecularPower(o.SpecularPower);
  if (!o.GradientOpacity.empty())
  {
    vtkNew<vtkPiecewiseFunction> gradientOpacity;
    for (size_t i = 0; i + 1 < o.GradientOpacity.size(); i += 2)
    {
      gradientOpacity->AddPoint(o.GradientOpacity[i], o.GradientOpacity[i + 1]);
    }
    property->SetGradientOpacity(gradientOpacity);
  }
  if (o.TransferFunction2D == "ramp")
  {
    vtkRayMarchPhantomSource::ApplyTransferFunction2D(property);
  }
  for (size_t i = 0; i < o.IsoValues.size(); ++i)
  {
    const IsoValue& iso = o.IsoValues[i];
    const double value = iso.Normalized ? range[0] + iso.Value * (range[1] - range[0]) : iso.Value;
    property->GetIsoSurfaceValues()->SetValue(static_cast<int>(i), value);
  }
  return property;
}

} // namespace

void Place(const double in[3], bool relative, const double bounds[6], double out[3])
{
  for (int a = 0; a < 3; ++a)
  {
    out[a] = relative ? bounds[2 * a] + in[a] * (bounds[2 * a + 1] - bounds[2 * a]) : in[a];
  }
}

Scene MakeScene(const Options& o)
{
  Scene scene;
  LoadVolume(o, scene);
  vtkDataArray* scalars = scene.Image ? scene.Image->GetPointData()->GetScalars() : nullptr;
  if (!scalars || scene.Image->GetNumberOfPoints() == 0)
  {
    throw RuntimeError("the volume has no point scalars");
  }
  scalars->GetFiniteRange(scene.Range, 0);
  ShapeScalars(o, scene);
  double bounds[6];
  scene.Image->GetBounds(bounds);
  ChooseSampleDistance(o, scene, bounds);
  scene.Property = MakeProperty(o, scene.Range);
  ApplyComponentFunctions(o, scene, scene.Property);
  ApplyLabelFunctions(o, scene, scene.Property);

  // Clipping planes in world coordinates (the volume is not transformed).
  for (const Plane& p : o.Planes)
  {
    double origin[3];
    Place(p.Origin, p.Relative, bounds, origin);
    auto plane = vtkSmartPointer<vtkPlane>::New();
    plane->SetOrigin(origin);
    plane->SetNormal(p.Normal[0], p.Normal[1], p.Normal[2]);
    scene.Planes.push_back(plane);
  }
  // Cropping planes in data coordinates: the fractions of the bounds on each axis.
  for (int i = 0; i < 6; ++i)
  {
    const int axis = i / 2;
    scene.CroppingPlanes[i] =
      bounds[2 * axis] + o.CroppingPlanes[i] * (bounds[2 * axis + 1] - bounds[2 * axis]);
  }
  return scene;
}

void ArrangeCamera(const Options& o, vtkRenderer* renderer, const double bounds[6])
{
  vtkCamera* camera = renderer->GetActiveCamera();
  renderer->ResetCamera(bounds);
  std::string error;
  if (o.Camera != "reset" && !ApplyCameraPreset(o.Camera, renderer, bounds, error))
  {
    throw RuntimeError(error);
  }
  if (o.ViewAngleGiven)
  {
    camera->SetViewAngle(o.ViewAngle);
  }
  camera->SetParallelProjection(o.Parallel ? 1 : 0);
  camera->Azimuth(o.Azimuth);
  camera->Elevation(o.Elevation);
  camera->OrthogonalizeViewUp();
  camera->Roll(o.Roll);
  const bool explicitPlacement = o.HavePosition || o.HaveFocalPoint || o.HaveViewUp;
  if (o.Camera != "inside" && !explicitPlacement)
  {
    renderer->ResetCamera(bounds); // fit again: the same distance, the parallel scale
    if (o.ViewAngleGiven)
    {
      // vtkRenderer::ResetCamera sets the view angle back to 30 degrees (it fits the
      // distance for 30): the scene's angle again, the distance fitted for it,
      // radius / sin(angle / 2), as ResetCamera fits its own.
      double center[3] = {
        0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
      };
      const double radius = 0.5 *
        std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
          (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
          (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
      camera->SetViewAngle(o.ViewAngle);
      const double distance = radius / std::sin(vtkMath::RadiansFromDegrees(o.ViewAngle) / 2.0);
      double dop[3];
      camera->GetDirectionOfProjection(dop);
      camera->SetFocalPoint(center);
      camera->SetPosition(center[0] - distance * dop[0],
        center[1] - distance * dop[1],
        center[2] - distance * dop[2]);
      renderer->ResetCameraClippingRange(bounds);
    }
  }
  if (explicitPlacement)
  {
    double p[3];
    if (o.HavePosition)
    {
      Place(o.Position, o.PositionRelative, bounds, p);
      camera->SetPosition(p);
    }
    if (o.HaveFocalPoint)
    {
      Place(o.FocalPoint, o.FocalPointRelative, bounds, p);
      camera->SetFocalPoint(p);
    }
    if (o.HaveViewUp)
    {
      camera->SetViewUp(o.ViewUp[0], o.ViewUp[1], o.ViewUp[2]);
    }
    camera->OrthogonalizeViewUp();
  }
  camera->Zoom(o.Zoom);
  if (o.HaveClippingRange)
  {
    camera->SetClippingRange(o.ClippingRange[0], o.ClippingRange[1]);
  }
  else
  {
    renderer->ResetCameraClippingRange(bounds);
  }
}

} // namespace raymarchCompare
