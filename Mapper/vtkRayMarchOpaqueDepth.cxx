#include "vtkRayMarchOpaqueDepth.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"

//------------------------------------------------------------------------------
vtkRayMarchOpaqueDepth::vtkRayMarchOpaqueDepth() = default;

//------------------------------------------------------------------------------
vtkRayMarchOpaqueDepth::~vtkRayMarchOpaqueDepth() = default;

//------------------------------------------------------------------------------
void vtkRayMarchOpaqueDepth::Capture(vtkOpenGLRenderWindow* window,
  int originX,
  int originY,
  int width,
  int height)
{
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Texture->SetContext(window);
  if (this->Texture->GetHandle() == 0 || static_cast<int>(this->Texture->GetWidth()) != width ||
    static_cast<int>(this->Texture->GetHeight()) != height)
  {
    this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Texture->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->Texture->AllocateDepth(width, height, vtkTextureObject::Float32);
  }
  this->Texture->CopyFromFrameBuffer(originX, originY, 0, 0, width, height);
  this->Viewport[0] = static_cast<float>(originX);
  this->Viewport[1] = static_cast<float>(originY);
  this->Viewport[2] = static_cast<float>(width);
  this->Viewport[3] = static_cast<float>(height);
}

//------------------------------------------------------------------------------
void vtkRayMarchOpaqueDepth::Bind(vtkShaderProgram* program) const
{
  this->Texture->Activate();
  program->SetUniformi("in_opaqueDepth", this->Texture->GetTextureUnit());
  program->SetUniform4f("in_viewport", this->Viewport);
}

//------------------------------------------------------------------------------
void vtkRayMarchOpaqueDepth::Unbind() const
{
  this->Texture->Deactivate();
}

//------------------------------------------------------------------------------
void vtkRayMarchOpaqueDepth::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->Texture = nullptr;
}
