#include "vtkRayMarchGradientOpacityTable.h"

#include "vtkRayMarchTableTexture.h"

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
bool vtkRayMarchGradientOpacityTable::Matters(vtkPiecewiseFunction* function)
{
  if (!function)
  {
    return false;
  }
  if (function->GetSize() == 0)
  {
    return true; // VTK replaces an empty function by a ramp (see Bake)
  }
  if (!function->GetClamping())
  {
    return true; // 0 outside its nodes
  }
  for (int i = 0; i < function->GetSize(); ++i)
  {
    double node[4];
    function->GetNodeValue(i, node);
    if (node[1] != 1.0)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkRayMarchGradientOpacityTable::Bake(vtkPiecewiseFunction* function,
  const double range[2],
  int width,
  std::vector<float>& values)
{
  width = std::max(width, 2);
  const double top = 0.25 * (range[1] - range[0]);
  // An empty function: VTK 9.1 adds (min, 0) and (max, 0.5) to it (vtkVolumeInputHelper);
  // the same ramp here, without changing the user's function.
  vtkNew<vtkPiecewiseFunction> ramp;
  if (function->GetSize() == 0)
  {
    ramp->AddPoint(range[0], 0.0);
    ramp->AddPoint(range[1], 0.5);
    function = ramp;
  }
  std::vector<double> table(static_cast<size_t>(width), 1.0);
  if (std::isfinite(top))
  {
    function->GetTable(0.0, top, width, table.data());
  }
  values.resize(static_cast<size_t>(width));
  for (int i = 0; i < width; ++i)
  {
    values[i] = static_cast<float>(std::isfinite(table[i]) ? table[i] : 0.0);
  }
}

//------------------------------------------------------------------------------
vtkRayMarchGradientOpacityTable::vtkRayMarchGradientOpacityTable() = default;
vtkRayMarchGradientOpacityTable::~vtkRayMarchGradientOpacityTable() = default;

//------------------------------------------------------------------------------
void vtkRayMarchGradientOpacityTable::Update(vtkOpenGLRenderWindow* window,
  vtkVolumeProperty* property,
  const double range[2])
{
  vtkPiecewiseFunction* function = property->GetGradientOpacity(0);
  const bool changed = !this->Texture || this->Texture->GetContext() != window ||
    this->Texture->GetHandle() == 0 || function != this->BuiltFunction ||
    function->GetMTime() > this->BuildTime || range[0] != this->BuiltRange[0] ||
    range[1] != this->BuiltRange[1];
  if (changed)
  {
    // VTK's width rule (vtkOpenGLVolumeLookupTable::ComputeIdealTextureSize) over its range.
    const double top = 0.25 * (range[1] - range[0]);
    int width = 1024;
    if (top > 0.0 && std::isfinite(top))
    {
      width = std::max(width,
        vtkMath::NearestPowerOfTwo(std::max(function->EstimateMinNumberOfSamples(0.0, top), 1)));
    }
    width = std::min(width, std::max(vtkTextureObject::GetMaximumTextureSize(window), 2));
    std::vector<float> values;
    Bake(function, range, width, values);
    if (!this->Texture)
    {
      this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    }
    this->Texture->SetContext(window);
    this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Texture->SetInternalFormat(GL_R32F);
    this->Texture->Create1DFromRaw(width, 1, VTK_FLOAT, values.data());
    this->BuiltFunction = function;
    this->BuiltRange[0] = range[0];
    this->BuiltRange[1] = range[1];
    this->BuildTime.Modified();
    ++this->BuildCount;
  }
  vtkRayMarchFilterAsProperty(this->Texture, property);
}

//------------------------------------------------------------------------------
void vtkRayMarchGradientOpacityTable::Bind(vtkShaderProgram* program) const
{
  vtkRayMarchBindTable(this->Texture, program, "in_gradientOpacity");
}

//------------------------------------------------------------------------------
void vtkRayMarchGradientOpacityTable::Unbind() const
{
  this->Texture->Deactivate();
}

//------------------------------------------------------------------------------
void vtkRayMarchGradientOpacityTable::ReleaseGraphicsResources(vtkWindow* window)
{
  vtkRayMarchReleaseTable(this->Texture, window);
  this->BuiltFunction = nullptr;
}
