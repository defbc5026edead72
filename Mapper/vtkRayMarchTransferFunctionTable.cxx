#include "vtkRayMarchTransferFunctionTable.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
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
int vtkRayMarchTransferFunctionTable::TableWidth(vtkVolumeProperty* property,
  const double range[2],
  int maximumWidth)
{
  if (!(range[1] > range[0]) || !std::isfinite(range[1] - range[0]))
  {
    return DefaultWidth;
  }
  int samples = property->GetScalarOpacity(0)->EstimateMinNumberOfSamples(range[0], range[1]);
  if (property->GetColorChannels(0) == 1)
  {
    samples = std::max(samples,
      property->GetGrayTransferFunction(0)->EstimateMinNumberOfSamples(range[0], range[1]));
  }
  else
  {
    samples = std::max(
      samples, property->GetRGBTransferFunction(0)->EstimateMinNumberOfSamples(range[0], range[1]));
  }
  int width = std::max(DefaultWidth, vtkMath::NearestPowerOfTwo(std::max(samples, 1)));
  if (maximumWidth > 0)
  {
    width = std::min(width, maximumWidth);
  }
  return std::max(width, 2);
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::Bake(vtkVolumeProperty* property,
  const double range[2],
  int width,
  double opacityExponent,
  std::vector<float>& rgba,
  double uncorrectedUpTo)
{
  width = std::max(width, 2);
  std::vector<double> color(3 * static_cast<size_t>(width));
  std::vector<double> opacity(static_cast<size_t>(width));
  const double lo = range[0];
  // A zero range still gets a table (all entries at the one scalar value).
  const double hi = range[1] > range[0] ? range[1] : range[0];

  vtkPiecewiseFunction* gray =
    property->GetColorChannels(0) == 1 ? property->GetGrayTransferFunction(0) : nullptr;
  vtkColorTransferFunction* rgb = gray ? nullptr : property->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* scalarOpacity = property->GetScalarOpacity(0);
  if (std::isfinite(hi - lo))
  {
    // VTK's own sampling (x_i = lo + i (hi - lo) / (W - 1)), as its mapper's tables.
    if (gray)
    {
      std::vector<double> values(static_cast<size_t>(width));
      gray->GetTable(lo, hi, width, values.data());
      for (int i = 0; i < width; ++i)
      {
        color[3 * i] = color[3 * i + 1] = color[3 * i + 2] = values[i];
      }
    }
    else
    {
      rgb->GetTable(lo, hi, width, color.data());
    }
    scalarOpacity->GetTable(lo, hi, width, opacity.data());
  }
  else
  {
    // A range wider than the largest double (data at its type's limits): the same positions,
    // x_i = lo (1 - f) + hi f with f = i / (W - 1), without the overflow.
    for (int i = 0; i < width; ++i)
    {
      const double f = static_cast<double>(i) / (width - 1);
      const double x = lo * (1.0 - f) + hi * f;
      if (gray)
      {
        color[3 * i] = color[3 * i + 1] = color[3 * i + 2] = gray->GetValue(x);
      }
      else
      {
        rgb->GetColor(x, &color[3 * i]);
      }
      opacity[i] = scalarOpacity->GetValue(x);
    }
  }
  for (double& v : color)
  {
    v = std::isfinite(v) ? v : 0.0;
  }
  for (double& v : opacity)
  {
    v = std::isfinite(v) ? v : 0.0;
  }

  rgba.resize(4 * static_cast<size_t>(width));
  for (int i = 0; i < width; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      rgba[4 * i + c] = static_cast<float>(std::min(std::max(color[3 * i + c], 0.0), 1.0));
    }
    const double a = opacity[i];
    const bool correct = opacityExponent > 0.0 && a > uncorrectedUpTo;
    rgba[4 * i + 3] = static_cast<float>(
      correct ? CorrectOpacity(a, opacityExponent) : std::min(std::max(a, 0.0), 1.0));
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
void vtkRayMarchTransferFunctionTable::SetFiltering(bool linear, bool force)
{
  if (force || linear != this->BuiltLinear)
  {
    const int filter = linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
    this->Texture->SetMinificationFilter(filter);
    this->Texture->SetMagnificationFilter(filter);
    this->BuiltLinear = linear;
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::Update(vtkOpenGLRenderWindow* window,
  vtkVolumeProperty* property,
  const double range[2],
  double opacityExponent,
  double uncorrectedUpTo)
{
  vtkObject* color = property->GetColorChannels(0) == 1
    ? static_cast<vtkObject*>(property->GetGrayTransferFunction(0))
    : static_cast<vtkObject*>(property->GetRGBTransferFunction(0));
  vtkObject* opacity = property->GetScalarOpacity(0);
  const vtkMTimeType functionsTime = std::max(color->GetMTime(), opacity->GetMTime());
  const bool changed = !this->Texture || this->Texture->GetContext() != window ||
    this->Texture->GetHandle() == 0 || property != this->BuiltSource ||
    color != this->BuiltFunctions[0] || opacity != this->BuiltFunctions[1] ||
    functionsTime > this->BuildTime || range[0] != this->BuiltRange[0] ||
    range[1] != this->BuiltRange[1] || opacityExponent != this->BuiltExponent ||
    uncorrectedUpTo != this->BuiltUncorrectedUpTo;
  if (changed)
  {
    std::vector<float> rgba;
    const int width = TableWidth(property, range, vtkTextureObject::GetMaximumTextureSize(window));
    Bake(property, range, width, opacityExponent, rgba, uncorrectedUpTo);
    this->Upload(window, rgba, width);
    this->BuiltSource = property;
    this->BuiltFunctions[0] = color;
    this->BuiltFunctions[1] = opacity;
    this->BuiltRange[0] = range[0];
    this->BuiltRange[1] = range[1];
    this->BuiltExponent = opacityExponent;
    this->BuiltUncorrectedUpTo = uncorrectedUpTo;
  }
  this->SetFiltering(property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION, changed);
}

//------------------------------------------------------------------------------
bool vtkRayMarchTransferFunctionTable::UpdateRaw(vtkOpenGLRenderWindow* window,
  vtkDataArray* rgba,
  double opacityExponent,
  bool linear)
{
  const bool changed = !this->Texture || this->Texture->GetContext() != window ||
    this->Texture->GetHandle() == 0 || rgba != this->BuiltSource ||
    rgba->GetMTime() > this->BuildTime || opacityExponent != this->BuiltExponent;
  if (changed)
  {
    std::vector<float> table;
    if (!BakeRaw(rgba, opacityExponent, table))
    {
      return false;
    }
    this->Upload(window, table, static_cast<int>(rgba->GetNumberOfTuples()));
    this->BuiltSource = rgba;
    this->BuiltFunctions[0] = this->BuiltFunctions[1] = nullptr;
    this->BuiltExponent = opacityExponent;
  }
  this->SetFiltering(linear, changed);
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
void vtkRayMarchTransferFunctionTable::Bind(vtkShaderProgram* program) const
{
  this->Texture->Activate();
  program->SetUniformi("in_transferFunction", this->Texture->GetTextureUnit());
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunctionTable::Unbind() const
{
  this->Texture->Deactivate();
}
