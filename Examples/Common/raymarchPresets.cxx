#include "raymarchPresets.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkVolumeProperty.h>

#include <algorithm>
#include <cmath>

namespace
{

/** One control point: scalar, colour, opacity. */
struct ControlPoint
{
  double Value;
  double R, G, B;
  double Opacity;
};

// ct-bone-skin in Hounsfield units: air (below -500) transparent; fat/skin (-100) and soft
// tissue (20..80) faint; bone (from ~250) opaque and white.
const ControlPoint CtBoneSkinHU[] = {
  { -1000.0, 0.00, 0.00, 0.00, 0.00 },
  { -500.0, 0.00, 0.00, 0.00, 0.00 },
  { -300.0, 0.55, 0.25, 0.15, 0.00 },
  { -100.0, 0.88, 0.60, 0.48, 0.004 },
  { 60.0, 0.80, 0.35, 0.30, 0.008 },
  { 180.0, 0.90, 0.80, 0.65, 0.02 },
  { 300.0, 1.00, 0.95, 0.85, 0.60 },
  { 700.0, 1.00, 1.00, 0.95, 0.85 },
  { 1500.0, 1.00, 1.00, 1.00, 0.95 },
};

// The same look on the normalized range t in [0, 1] of data that is not HU.
const ControlPoint CtBoneSkinNormalized[] = {
  { 0.00, 0.00, 0.00, 0.00, 0.00 },
  { 0.15, 0.00, 0.00, 0.00, 0.00 },
  { 0.25, 0.55, 0.25, 0.15, 0.00 },
  { 0.35, 0.88, 0.60, 0.48, 0.004 },
  { 0.45, 0.80, 0.35, 0.30, 0.008 },
  { 0.55, 0.90, 0.80, 0.65, 0.02 },
  { 0.65, 1.00, 0.95, 0.85, 0.60 },
  { 0.80, 1.00, 1.00, 0.95, 0.85 },
  { 1.00, 1.00, 1.00, 1.00, 0.95 },
};

// ct-bone-shaded in Hounsfield units: everything below 150 HU (air, fat, soft tissue, most
// of the skin's blur) transparent; bone rises to opaque from 150 to 350 HU, ivory to white.
// Lit (see BoneLighting), it shows the bone's form as medical viewers' bone presets do.
const ControlPoint CtBoneShadedHU[] = {
  { -1000.0, 0.00, 0.00, 0.00, 0.00 },
  { 150.0, 0.85, 0.75, 0.60, 0.00 },
  { 350.0, 1.00, 0.95, 0.85, 0.80 },
  { 1500.0, 1.00, 1.00, 1.00, 0.95 },
};

// The same look on the normalized range t in [0, 1] of data that is not HU.
const ControlPoint CtBoneShadedNormalized[] = {
  { 0.00, 0.00, 0.00, 0.00, 0.00 },
  { 0.45, 0.85, 0.75, 0.60, 0.00 },
  { 0.60, 1.00, 0.95, 0.85, 0.80 },
  { 1.00, 1.00, 1.00, 1.00, 0.95 },
};

/** ct-bone-shaded's lighting: VTK's headlight on the gradient (vtkVolumeProperty). */
struct BoneLighting
{
  static constexpr double Ambient = 0.2;
  static constexpr double Diffuse = 0.8;
  static constexpr double Specular = 0.3;
  static constexpr double SpecularPower = 20.0;
};

template<size_t N>
void Fill(const ControlPoint (&points)[N],
  double scale,
  double shift,
  const double range[2],
  vtkColorTransferFunction* color,
  vtkPiecewiseFunction* opacity)
{
  for (const ControlPoint& p : points)
  {
    const double x = shift + scale * p.Value;
    color->AddRGBPoint(x, p.R, p.G, p.B);
    opacity->AddPoint(x, p.Opacity);
  }
  // Cover the whole data range with the end values, so that no scalar falls outside.
  const ControlPoint& first = points[0];
  const ControlPoint& last = points[N - 1];
  if (range[0] < shift + scale * first.Value)
  {
    color->AddRGBPoint(range[0], first.R, first.G, first.B);
    opacity->AddPoint(range[0], first.Opacity);
  }
  if (range[1] > shift + scale * last.Value)
  {
    color->AddRGBPoint(range[1], last.R, last.G, last.B);
    opacity->AddPoint(range[1], last.Opacity);
  }
}

bool ValidRange(const double range[2])
{
  return range && std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] <= range[1];
}

} // namespace

std::string JoinPresetNames(const std::vector<std::string>& names, const char* separator)
{
  std::string joined;
  for (const std::string& name : names)
  {
    joined += (joined.empty() ? "" : separator) + name;
  }
  return joined;
}

std::vector<std::string> TransferFunctionPresetNames()
{
  return { "ct-bone-shaded", "ct-bone-skin", "grayscale-ramp" };
}

bool IsTransferFunctionPreset(const std::string& name)
{
  const auto names = TransferFunctionPresetNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool ScalarRangeLooksLikeHounsfield(const double range[2])
{
  // Air is about -1000 HU (scanners pad outside the field of view down to -3024 or even the
  // int16 minimum); dense bone reaches several hundred HU.
  return ValidRange(range) && range[0] <= -500.0 && range[0] >= -32768.0 && range[1] >= 300.0;
}

bool ApplyTransferFunctionPreset(const std::string& name,
  const double range[2],
  vtkVolumeProperty* property,
  std::string& error)
{
  error.clear();
  if (!property)
  {
    error = "no volume property to fill";
    return false;
  }
  if (!IsTransferFunctionPreset(name))
  {
    error = "unknown transfer-function preset '" + name +
      "' (known: " + JoinPresetNames(TransferFunctionPresetNames(), ", ") + ")";
    return false;
  }
  if (!ValidRange(range))
  {
    error = "invalid scalar range for the transfer-function preset '" + name + "'";
    return false;
  }

  // A constant image still gets a usable (non-degenerate) function.
  double lo = range[0];
  double hi = range[1];
  if (hi <= lo)
  {
    hi = lo + 1.0;
  }
  const double r[2] = { lo, hi };

  vtkNew<vtkColorTransferFunction> color;
  vtkNew<vtkPiecewiseFunction> opacity;
  // A CT preset's table in HU, or its twin on the normalized range of other data.
  auto fillCt = [&](const auto& hounsfieldPoints, const auto& normalizedPoints)
  {
    if (ScalarRangeLooksLikeHounsfield(r))
    {
      Fill(hounsfieldPoints, 1.0, 0.0, r, color, opacity);
    }
    else
    {
      Fill(normalizedPoints, hi - lo, lo, r, color, opacity);
    }
  };
  if (name == "ct-bone-shaded")
  {
    fillCt(CtBoneShadedHU, CtBoneShadedNormalized);
  }
  else if (name == "ct-bone-skin")
  {
    fillCt(CtBoneSkinHU, CtBoneSkinNormalized);
  }
  else // grayscale-ramp
  {
    color->AddRGBPoint(lo, 0.0, 0.0, 0.0);
    color->AddRGBPoint(hi, 1.0, 1.0, 1.0);
    opacity->AddPoint(lo, 0.0);
    opacity->AddPoint(hi, 1.0);
  }

  property->SetColor(0, color);
  property->SetScalarOpacity(0, opacity);
  property->SetInterpolationTypeToLinear();
  if (name == "ct-bone-shaded")
  {
    property->ShadeOn();
    property->SetAmbient(BoneLighting::Ambient);
    property->SetDiffuse(BoneLighting::Diffuse);
    property->SetSpecular(BoneLighting::Specular);
    property->SetSpecularPower(BoneLighting::SpecularPower);
  }
  else
  {
    property->ShadeOff();
  }
  return true;
}

bool ApplyTransferFunctionPreset(const std::string& name,
  vtkImageData* image,
  vtkVolumeProperty* property,
  std::string& error)
{
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    error = "the image has no point scalars for the transfer-function preset '" + name + "'";
    return false;
  }
  double range[2];
  scalars->GetRange(range, 0);
  return ApplyTransferFunctionPreset(name, range, property, error);
}

std::vector<std::string> CameraPresetNames()
{
  return { "front", "side", "top", "oblique", "inside" };
}

bool IsCameraPreset(const std::string& name)
{
  const auto names = CameraPresetNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool ApplyCameraPreset(const std::string& name,
  vtkRenderer* renderer,
  const double bounds[6],
  std::string& error)
{
  error.clear();
  if (!renderer)
  {
    error = "no renderer for the camera preset";
    return false;
  }
  if (!IsCameraPreset(name))
  {
    error = "unknown camera preset '" + name +
      "' (known: " + JoinPresetNames(CameraPresetNames(), ", ") + ")";
    return false;
  }
  for (int i = 0; i < 3; ++i)
  {
    if (!bounds || !std::isfinite(bounds[2 * i]) || !std::isfinite(bounds[2 * i + 1]) ||
      bounds[2 * i] > bounds[2 * i + 1])
    {
      error = "invalid volume bounds for the camera preset '" + name + "'";
      return false;
    }
  }

  const double center[3] = {
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])
  };
  const double low[3] = { bounds[0], bounds[2], bounds[4] };
  const double high[3] = { bounds[1], bounds[3], bounds[5] };
  const double diagonal = std::sqrt(vtkMath::Distance2BetweenPoints(low, high));
  const double reach = diagonal > 0.0 ? diagonal : 1.0;

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelProjection(0);
  camera->SetViewAngle(30.0);

  // Aim at the centre from the side opposite to the viewing direction, then fit the box.
  auto look = [&](double dx, double dy, double dz, double ux, double uy, double uz)
  {
    camera->SetFocalPoint(center);
    camera->SetPosition(center[0] - dx * reach, center[1] - dy * reach, center[2] - dz * reach);
    camera->SetViewUp(ux, uy, uz);
    camera->OrthogonalizeViewUp();
  };

  if (name == "front")
  {
    look(0, -1, 0, 0, 0, 1);
    renderer->ResetCamera(bounds);
  }
  else if (name == "side")
  {
    look(-1, 0, 0, 0, 0, 1);
    renderer->ResetCamera(bounds);
  }
  else if (name == "top")
  {
    look(0, 0, -1, 0, 1, 0);
    renderer->ResetCamera(bounds);
  }
  else if (name == "oblique")
  {
    look(0, -1, 0, 0, 0, 1);
    renderer->ResetCamera(bounds);
    camera->Azimuth(35.0);
    camera->Elevation(25.0);
    camera->OrthogonalizeViewUp();
    renderer->ResetCamera(bounds);
  }
  else // inside
  {
    const double extentY = bounds[3] - bounds[2];
    const double eye[3] = { center[0], bounds[2] + 0.25 * extentY, center[2] };
    camera->SetPosition(eye);
    camera->SetFocalPoint(eye[0], eye[1] + (extentY > 0.0 ? 0.5 * extentY : 1.0), eye[2]);
    camera->SetViewUp(0, 0, 1);
    camera->OrthogonalizeViewUp();
    camera->SetViewAngle(60.0);
  }
  renderer->ResetCameraClippingRange(bounds);
  return true;
}
