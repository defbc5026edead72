#include "vtkRayMarchTransferFunction2DTable.h"

#include "vtkRayMarchTableTexture.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkImageResize.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkVolumeProperty.h"

#include <algorithm>

//------------------------------------------------------------------------------
vtkRayMarchTransferFunction2DTable::vtkRayMarchTransferFunction2DTable() = default;
vtkRayMarchTransferFunction2DTable::~vtkRayMarchTransferFunction2DTable() = default;

//------------------------------------------------------------------------------
bool vtkRayMarchTransferFunction2DTable::IsUsable(vtkImageData* function, std::string& why)
{
  vtkDataArray* scalars = function ? function->GetPointData()->GetScalars() : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (function)
  {
    function->GetDimensions(dims);
  }
  if (!scalars || scalars->GetDataType() != VTK_FLOAT || scalars->GetNumberOfComponents() != 4 ||
    dims[0] < 1 || dims[1] < 1 || dims[2] != 1 ||
    scalars->GetNumberOfTuples() < static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    why = "TF_2D needs vtkVolumeProperty::SetTransferFunction2D with a 2D image (z dimension 1) "
          "of 4 float components (r, g, b, alpha), as VTK 9.1 uploads it";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunction2DTable::TextureSize(int width,
  int height,
  int maxSize,
  int size[2])
{
  // vtkOpenGLVolumeLookupTable::ComputeIdealTextureSize and GetMaximumSupportedTextureWidth.
  auto supported = [maxSize](int ideal)
  {
    ideal = vtkMath::NearestPowerOfTwo(ideal);
    return maxSize > 0 && maxSize < ideal ? maxSize : std::max(1024, ideal);
  };
  size[0] = supported(width);
  size[1] = height > 1 ? supported(height) : 1;
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunction2DTable::Update(vtkOpenGLRenderWindow* window,
  vtkVolumeProperty* property)
{
  vtkImageData* function = property->GetTransferFunction2D();
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  const bool changed = this->Texture->GetContext() != window || this->Texture->GetHandle() == 0 ||
    function != this->BuiltFunction || function->GetMTime() > this->BuildTime;
  if (changed)
  {
    int dims[3];
    function->GetDimensions(dims);
    int size[2];
    TextureSize(dims[0], dims[1], vtkTextureObject::GetMaximumTextureSize(window), size);
    vtkNew<vtkImageResize> resize;
    void* data = function->GetPointData()->GetScalars()->GetVoidPointer(0);
    if (dims[0] != size[0] || dims[1] != size[1])
    {
      resize->SetInputData(function);
      resize->SetResizeMethodToOutputDimensions();
      resize->SetOutputDimensions(size[0], size[1], 1);
      resize->Update();
      data = resize->GetOutput()->GetPointData()->GetScalars()->GetVoidPointer(0);
    }
    this->Texture->SetContext(window);
    this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Texture->Create2DFromRaw(size[0], size[1], 4, VTK_FLOAT, data);
    this->BuiltFunction = function;
    this->BuildTime.Modified();
    ++this->BuildCount;
  }
  vtkRayMarchFilterAsProperty(this->Texture, property);
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunction2DTable::Bind(vtkShaderProgram* program) const
{
  vtkRayMarchBindTable(this->Texture, program, "in_transferFunction2D");
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunction2DTable::Unbind() const
{
  this->Texture->Deactivate();
}

//------------------------------------------------------------------------------
void vtkRayMarchTransferFunction2DTable::ReleaseGraphicsResources(vtkWindow* window)
{
  vtkRayMarchReleaseTable(this->Texture, window);
  this->BuiltFunction = nullptr;
}
