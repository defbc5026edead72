#include "vtkRayMarchLabelMapTables.h"

#include "vtkRayMarchGradientOpacityTable.h"
#include "vtkRayMarchTableTexture.h"

#include "vtkColorTransferFunction.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

namespace
{
/// Nearest filtering, clamped at the edges: VTK 9.1 reads the label tables so.
void ReadNearest(vtkTextureObject* texture)
{
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetMinificationFilter(vtkTextureObject::Nearest);
  texture->SetMagnificationFilter(vtkTextureObject::Nearest);
}

/// The latest change to the property or to a function its label rows read.
vtkMTimeType FunctionsMTime(vtkVolumeProperty* property)
{
  vtkMTimeType t = property->GetMTime();
  for (int label : property->GetLabelMapLabels())
  {
    if (vtkColorTransferFunction* color = property->GetLabelColor(label))
    {
      t = std::max(t, color->GetMTime());
    }
    if (vtkPiecewiseFunction* opacity = property->GetLabelScalarOpacity(label))
    {
      t = std::max(t, opacity->GetMTime());
    }
    if (vtkPiecewiseFunction* gradient = property->GetLabelGradientOpacity(label))
    {
      t = std::max(t, gradient->GetMTime());
    }
  }
  return t;
}
} // namespace

//------------------------------------------------------------------------------
int vtkRayMarchLabelMapTables::LargestLabel(vtkVolumeProperty* property)
{
  const std::set<int> labels = property->GetLabelMapLabels();
  return labels.empty() ? 0 : std::max(*labels.crbegin(), 0);
}

//------------------------------------------------------------------------------
bool vtkRayMarchLabelMapTables::HasGradientOpacity(vtkVolumeProperty* property)
{
  for (int label : property->GetLabelMapLabels())
  {
    if (label > 0 &&
      vtkRayMarchGradientOpacityTable::Matters(property->GetLabelGradientOpacity(label)))
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkRayMarchLabelMapTables::BakeColorOpacity(vtkVolumeProperty* property,
  const double range[2],
  std::vector<float>& rgba)
{
  const int rows = LargestLabel(property) + 1;
  rgba.assign(static_cast<size_t>(rows) * Width * 4, 0.0f);
  std::vector<float> color(Width * 3), opacity(Width);
  for (int label = 1; label < rows; ++label)
  {
    // A label without its own function reads the property's (label 0's), as VTK.
    vtkColorTransferFunction* colorFunction = property->GetLabelColor(label);
    colorFunction = colorFunction ? colorFunction : property->GetRGBTransferFunction(0);
    vtkPiecewiseFunction* opacityFunction = property->GetLabelScalarOpacity(label);
    opacityFunction = opacityFunction ? opacityFunction : property->GetScalarOpacity(0);
    std::fill(color.begin(), color.end(), 1.0f);
    std::fill(opacity.begin(), opacity.end(), 1.0f);
    if (colorFunction)
    {
      colorFunction->GetTable(range[0], range[1], Width, color.data());
    }
    if (opacityFunction)
    {
      opacityFunction->GetTable(range[0], range[1], Width, opacity.data());
    }
    float* row = rgba.data() + static_cast<size_t>(label) * Width * 4;
    for (int i = 0; i < Width; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        row[4 * i + c] = std::isfinite(color[3 * i + c]) ? color[3 * i + c] : 0.0f;
      }
      row[4 * i + 3] = std::isfinite(opacity[i]) ? opacity[i] : 0.0f;
    }
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchLabelMapTables::BakeGradientOpacity(vtkVolumeProperty* property,
  const double range[2],
  std::vector<float>& values)
{
  const int rows = LargestLabel(property) + 1;
  values.assign(static_cast<size_t>(rows) * Width, 1.0f);
  std::fill(values.begin(), values.begin() + Width, 0.0f); // row 0, unused
  const float top = static_cast<float>(0.25 * (range[1] - range[0]));
  for (int label = 1; label < rows; ++label)
  {
    vtkPiecewiseFunction* function = property->GetLabelGradientOpacity(label);
    if (function && std::isfinite(top))
    {
      float* row = values.data() + static_cast<size_t>(label) * Width;
      function->GetTable(0.0, top, Width, row);
      std::replace_if(
        row, row + Width, [](float v) { return !std::isfinite(v); }, 0.0f);
    }
  }
}

//------------------------------------------------------------------------------
vtkRayMarchLabelMapTables::vtkRayMarchLabelMapTables() = default;
vtkRayMarchLabelMapTables::~vtkRayMarchLabelMapTables() = default;

//------------------------------------------------------------------------------
bool vtkRayMarchLabelMapTables::NeedsBuild(vtkOpenGLRenderWindow* window,
  vtkVolumeProperty* property,
  const double range[2],
  bool gradientOpacity) const
{
  return !this->ColorOpacity || this->ColorOpacity->GetContext() != window ||
    this->ColorOpacity->GetHandle() == 0 || property != this->BuiltProperty ||
    FunctionsMTime(property) > this->BuildTime || range[0] != this->BuiltRange[0] ||
    range[1] != this->BuiltRange[1] || (gradientOpacity && !this->BuiltGradientOpacity);
}

//------------------------------------------------------------------------------
void vtkRayMarchLabelMapTables::Update(vtkOpenGLRenderWindow* window,
  vtkVolumeProperty* property,
  const double range[2],
  bool gradientOpacity)
{
  if (!this->NeedsBuild(window, property, range, gradientOpacity))
  {
    return;
  }
  this->Labels = LargestLabel(property);
  const int rows = this->Labels + 1;
  std::vector<float> table;
  BakeColorOpacity(property, range, table);
  if (!this->ColorOpacity)
  {
    this->ColorOpacity = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->ColorOpacity->SetContext(window);
  ReadNearest(this->ColorOpacity);
  this->ColorOpacity->Create2DFromRaw(Width, rows, 4, VTK_FLOAT, table.data());
  if (gradientOpacity)
  {
    BakeGradientOpacity(property, range, table);
    if (!this->GradientOpacity)
    {
      this->GradientOpacity = vtkSmartPointer<vtkTextureObject>::New();
    }
    this->GradientOpacity->SetContext(window);
    ReadNearest(this->GradientOpacity);
    this->GradientOpacity->SetInternalFormat(GL_R32F);
    this->GradientOpacity->Create2DFromRaw(Width, rows, 1, VTK_FLOAT, table.data());
  }
  this->BuiltProperty = property;
  this->BuiltRange[0] = range[0];
  this->BuiltRange[1] = range[1];
  this->BuiltGradientOpacity = gradientOpacity;
  this->BuildTime.Modified();
  ++this->BuildCount;
}

//------------------------------------------------------------------------------
void vtkRayMarchLabelMapTables::Bind(vtkShaderProgram* program, bool gradientOpacity) const
{
  vtkRayMarchBindTable(this->ColorOpacity, program, "in_labelMapTable");
  if (gradientOpacity)
  {
    vtkRayMarchBindTable(this->GradientOpacity, program, "in_labelMapGradientOpacity");
  }
  program->SetUniformf("in_labelCount", static_cast<float>(this->Labels));
}

//------------------------------------------------------------------------------
void vtkRayMarchLabelMapTables::Unbind(bool gradientOpacity) const
{
  this->ColorOpacity->Deactivate();
  if (gradientOpacity)
  {
    this->GradientOpacity->Deactivate();
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchLabelMapTables::ReleaseGraphicsResources(vtkWindow* window)
{
  vtkRayMarchReleaseTable(this->ColorOpacity, window);
  vtkRayMarchReleaseTable(this->GradientOpacity, window);
  this->BuiltProperty = nullptr;
}
