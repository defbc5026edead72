#include "vtkRayMarchTransferFunctionTable.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
double vtkRayMarchTransferFunctionTable::CorrectOpacity(double a, double r)
{
  a = std::min(std::max(a, 0.0), 1.0);
  if (a >= 1.0)
  {
    return 1.0;
  }
  return -std::expm1(r * std::log1p(-a));
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::FunctionWidths(vtkVolumeProperty* property,
  const double range[2],
  int maximumWidth,
  int& colorWidth,
  int& opacityWidth)
{
  colorWidth = opacityWidth = DefaultWidth;
  if (!(range[1] > range[0]) || !std::isfinite(range[1] - range[0]))
  {
    return;
  }
  // vtkOpenGLVolumeLookupTable::GetMaximumSupportedTextureWidth (VTK 9.1).
  auto width = [maximumWidth](int samples)
  {
    int w = std::max(DefaultWidth, vtkMath::NearestPowerOfTwo(std::max(samples, 1)));
    if (maximumWidth > 0)
    {
      w = std::min(w, maximumWidth);
    }
    return std::max(w, 2);
  };
  opacityWidth =
    width(property->GetScalarOpacity(0)->EstimateMinNumberOfSamples(range[0], range[1]));
  colorWidth = width(property->GetColorChannels(0) == 1
      ? property->GetGrayTransferFunction(0)->EstimateMinNumberOfSamples(range[0], range[1])
      : property->GetRGBTransferFunction(0)->EstimateMinNumberOfSamples(range[0], range[1]));
}

//------------------------------------------------------------------------------
int vtkRayMarchTransferFunctionTable::TableWidth(vtkVolumeProperty* property,
  const double range[2],
  int maximumWidth)
{
  int colorWidth, opacityWidth;
  FunctionWidths(property, range, maximumWidth, colorWidth, opacityWidth);
  return std::max(colorWidth, opacityWidth);
}

//------------------------------------------------------------------------------
std::vector<double> vtkRayMarchTransferFunctionTable::ResampleAsLinearLookup(
  const std::vector<double>& table,
  int channels,
  int from,
  int to)
{
  if (from == to)
  {
    return table;
  }
  std::vector<double> out(static_cast<size_t>(channels) * to);
  for (int i = 0; i < to; ++i)
  {
    const double p = std::min(std::max((i + 0.5) * from / to - 0.5, 0.0), from - 1.0);
    const int j = std::min(static_cast<int>(p), from - 2 < 0 ? 0 : from - 2);
    const double f = from > 1 ? p - j : 0.0;
    for (int c = 0; c < channels; ++c)
    {
      const double a = table[static_cast<size_t>(channels) * j + c];
      const double b = from > 1 ? table[static_cast<size_t>(channels) * (j + 1) + c] : a;
      out[static_cast<size_t>(channels) * i + c] = a + f * (b - a);
    }
  }
  return out;
}

//------------------------------------------------------------------------------
int vtkRayMarchTransferFunctionTable::RefinedWidth(int width, int maximumWidth)
{
  const int limit =
    maximumWidth > 0 ? std::min(RefinedWidthLimit, maximumWidth) : RefinedWidthLimit;
  int k = MaximumRefinement;
  while (k >= MinimumRefinement && (width > limit / k))
  {
    k /= 2;
  }
  return k >= MinimumRefinement ? k * width : width;
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::Bake(vtkVolumeProperty* property,
  const double range[2],
  int width,
  double opacityExponent,
  std::vector<float>& rgba,
  double uncorrectedUpTo)
{
  Bake(property, range, width, width, opacityExponent, rgba, uncorrectedUpTo);
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::Bake(vtkVolumeProperty* property,
  const double range[2],
  int colorWidth,
  int opacityWidth,
  double opacityExponent,
  std::vector<float>& rgba,
  double uncorrectedUpTo)
{
  colorWidth = std::max(colorWidth, 2);
  opacityWidth = std::max(opacityWidth, 2);
  const int width = std::max(colorWidth, opacityWidth);
  std::vector<double> color(3 * static_cast<size_t>(colorWidth));
  std::vector<double> opacity(static_cast<size_t>(opacityWidth));
  const double lo = range[0];
  // A zero range still gets a table (all entries at the one scalar value).
  const double hi = range[1] > range[0] ? range[1] : range[0];

  vtkPiecewiseFunction* gray =
    property->GetColorChannels(0) == 1 ? property->GetGrayTransferFunction(0) : nullptr;
  vtkColorTransferFunction* rgb = gray ? nullptr : property->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* scalarOpacity = property->GetScalarOpacity(0);
  if (std::isfinite(hi - lo))
  {
    // VTK's own sampling (x_i = lo + i (hi - lo) / (W - 1)), each table at its own width.
    if (gray)
    {
      std::vector<double> values(static_cast<size_t>(colorWidth));
      gray->GetTable(lo, hi, colorWidth, values.data());
      for (int i = 0; i < colorWidth; ++i)
      {
        color[3 * i] = color[3 * i + 1] = color[3 * i + 2] = values[i];
      }
    }
    else
    {
      rgb->GetTable(lo, hi, colorWidth, color.data());
    }
    scalarOpacity->GetTable(lo, hi, opacityWidth, opacity.data());
  }
  else
  {
    // A range wider than the largest double (data at its type's limits): the same positions,
    // x_i = lo (1 - f) + hi f with f = i / (W - 1), without the overflow.
    auto at = [lo, hi](int i, int w)
    {
      const double f = static_cast<double>(i) / (w - 1);
      return lo * (1.0 - f) + hi * f;
    };
    for (int i = 0; i < colorWidth; ++i)
    {
      if (gray)
      {
        color[3 * i] = color[3 * i + 1] = color[3 * i + 2] = gray->GetValue(at(i, colorWidth));
      }
      else
      {
        rgb->GetColor(at(i, colorWidth), &color[3 * i]);
      }
    }
    for (int i = 0; i < opacityWidth; ++i)
    {
      opacity[i] = scalarOpacity->GetValue(at(i, opacityWidth));
    }
  }
  for (double& v : color)
  {
    v = std::min(std::max(std::isfinite(v) ? v : 0.0, 0.0), 1.0);
  }
  for (double& v : opacity)
  {
    const double a = std::isfinite(v) ? v : 0.0;
    const bool correct = opacityExponent > 0.0 && a > uncorrectedUpTo;
    v = correct ? CorrectOpacity(a, opacityExponent) : std::min(std::max(a, 0.0), 1.0);
  }
  // The corrected opacities are interpolated, as VTK's GPU interpolates its corrected table.
  color = ResampleAsLinearLookup(color, 3, colorWidth, width);
  opacity = ResampleAsLinearLookup(opacity, 1, opacityWidth, width);

  rgba.resize(4 * static_cast<size_t>(width));
  for (int i = 0; i < width; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgba[4 * i + c] = static_cast<float>(color[3 * i + c]);
    }
    rgba[4 * i + 3] = static_cast<float>(opacity[i]);
  }
}

//------------------------------------------------------------------------------
vtkRayMarchTransferFunctionTable::vtkRayMarchTransferFunctionTable() = default;
vtkRayMarchTransferFunctionTable::~vtkRayMarchTransferFunctionTable() = default;

//------------------------------------------------------------------------------
bool vtkRayMarchTransferFunctionTable::BakeRaw(vtkDataArray* rgba,
  double opacityExponent,
  std::vector<float>& out)
{
  if (!rgba || rgba->GetNumberOfComponents() != 4 || rgba->GetNumberOfTuples() < 1)
  {
    return false;
  }
  const vtkIdType n = rgba->GetNumberOfTuples();
  out.resize(4 * static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      double v = rgba->GetComponent(i, c);
      v = std::isfinite(v) ? std::min(std::max(v, 0.0), 1.0) : 0.0;
      if (c == 3 && opacityExponent > 0.0)
      {
        v = CorrectOpacity(v, opacityExponent);
      }
      out[4 * i + c] = static_cast<float>(v);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::Upload(vtkOpenGLRenderWindow* window,
  const std::vector<float>& rgba,
  int width)
{
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Texture->SetContext(window);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetInternalFormat(GL_RGBA32F);
  this->Texture->Create1DFromRaw(width, 4, VTK_FLOAT, const_cast<float*>(rgba.data()));
  this->BuiltWidth = width;
  this->Data = rgba;
  this->BuildTime.Modified();
  ++this->BuildCount;
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::UploadForLookup(vtkOpenGLRenderWindow* window,
  std::vector<float>& rgba,
  int width,
  bool linear,
  bool refined)
{
  const int fine = linear && refined
    ? RefinedWidth(width, vtkTextureObject::GetMaximumTextureSize(window))
    : width;
  if (fine != width)
  {
    const std::vector<double> coarse(rgba.begin(), rgba.end());
    const std::vector<double> resampled = ResampleAsLinearLookup(coarse, 4, width, fine);
    rgba.assign(resampled.begin(), resampled.end());
  }
  this->Upload(window, rgba, fine);
  this->BuiltRefinement = fine / width;
  this->BuiltInterpolationLinear = linear;
  this->BuiltRefined = linear && refined;
  const int filter = this->GetLinear() ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  this->Texture->SetMinificationFilter(filter);
  this->Texture->SetMagnificationFilter(filter);
}

//------------------------------------------------------------------------------
bool vtkRayMarchTransferFunctionTable::LookupChanged(bool linear, bool refined) const
{
  // Refinement changes nothing of a nearest table.
  return linear != this->BuiltInterpolationLinear || (linear && refined) != this->BuiltRefined;
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::Update(vtkOpenGLRenderWindow* window,
  vtkVolumeProperty* property,
  const double range[2],
  double opacityExponent,
  bool vtkRules,
  bool refined)
{
  vtkObject* color = vtkRules ? static_cast<vtkObject*>(property->GetRGBTransferFunction(0))
    : property->GetColorChannels(0) == 1
    ? static_cast<vtkObject*>(property->GetGrayTransferFunction(0))
    : static_cast<vtkObject*>(property->GetRGBTransferFunction(0));
  vtkObject* opacity = property->GetScalarOpacity(0);
  const vtkMTimeType functionsTime = std::max(color->GetMTime(), opacity->GetMTime());
  const bool linear = property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION;
  const bool changed = !this->Texture || this->Texture->GetContext() != window ||
    this->Texture->GetHandle() == 0 || property != this->BuiltSource ||
    color != this->BuiltFunctions[0] || opacity != this->BuiltFunctions[1] ||
    functionsTime > this->BuildTime || range[0] != this->BuiltRange[0] ||
    range[1] != this->BuiltRange[1] || opacityExponent != this->BuiltExponent ||
    vtkRules != this->BuiltVTKRules || this->LookupChanged(linear, refined);
  if (changed)
  {
    // VTK 9.1 colours with the property's RGB function whatever its ColorChannels say (a gray
    // function is not read), and an RGB function without points as a black to white ramp
    // over the scalar range (vtkVolumeInputHelper::UpdateColorTransferFunction).
    vtkNew<vtkVolumeProperty> asVTK;
    vtkNew<vtkColorTransferFunction> ramp;
    if (vtkRules)
    {
      vtkColorTransferFunction* rgb = property->GetRGBTransferFunction(0);
      if (rgb->GetSize() < 1)
      {
        ramp->AddRGBPoint(range[0], 0.0, 0.0, 0.0);
        ramp->AddRGBPoint(range[1], 1.0, 1.0, 1.0);
        rgb = ramp;
      }
      asVTK->SetColor(rgb);
      asVTK->SetScalarOpacity(property->GetScalarOpacity(0));
    }
    vtkVolumeProperty* baked = vtkRules ? asVTK.GetPointer() : property;
    std::vector<float> rgba;
    int colorWidth, opacityWidth;
    FunctionWidths(
      baked, range, vtkTextureObject::GetMaximumTextureSize(window), colorWidth, opacityWidth);
    if (!vtkRules)
    {
      // Both functions at the wider width (VTK samples the colour at its own, often narrower).
      colorWidth = opacityWidth = std::max(colorWidth, opacityWidth);
    }
    const int width = std::max(colorWidth, opacityWidth);
    Bake(baked,
      range,
      colorWidth,
      opacityWidth,
      opacityExponent,
      rgba,
      vtkRules ? VTKUncorrectedOpacity : 0.0);
    this->UploadForLookup(window, rgba, width, linear, refined);
    this->BuiltSource = property;
    this->BuiltFunctions[0] = color;
    this->BuiltFunctions[1] = opacity;
    this->BuiltRange[0] = range[0];
    this->BuiltRange[1] = range[1];
    this->BuiltExponent = opacityExponent;
    this->BuiltVTKRules = vtkRules;
  }
}

//------------------------------------------------------------------------------
bool vtkRayMarchTransferFunctionTable::UpdateRaw(vtkOpenGLRenderWindow* window,
  vtkDataArray* rgba,
  double opacityExponent,
  bool linear,
  bool refined)
{
  const bool changed = !this->Texture || this->Texture->GetContext() != window ||
    this->Texture->GetHandle() == 0 || rgba != this->BuiltSource ||
    rgba->GetMTime() > this->BuildTime || opacityExponent != this->BuiltExponent ||
    this->LookupChanged(linear, refined);
  if (changed)
  {
    std::vector<float> table;
    if (!BakeRaw(rgba, opacityExponent, table))
    {
      return false;
    }
    this->UploadForLookup(
      window, table, static_cast<int>(rgba->GetNumberOfTuples()), linear, refined);
    this->BuiltSource = rgba;
    this->BuiltFunctions[0] = this->BuiltFunctions[1] = nullptr;
    this->BuiltExponent = opacityExponent;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->BuiltSource = nullptr;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkRayMarchTransferFunctionTable::GetTexture() const
{
  return this->Texture;
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::Bind(vtkShaderProgram* program, const char* uniform) const
{
  this->Texture->Activate();
  program->SetUniformi(uniform, this->Texture->GetTextureUnit());
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::Unbind() const
{
  this->Texture->Deactivate();
}
