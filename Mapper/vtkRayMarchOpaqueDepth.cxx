#include "vtkRayMarchOpaqueDepth.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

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
    this->Colour = vtkSmartPointer<vtkTextureObject>::New();
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
  }
  this->Texture->SetContext(window);
  this->Colour->SetContext(window);
  this->Framebuffer->SetContext(window);
  if (this->Texture->GetHandle() == 0 || static_cast<int>(this->Texture->GetWidth()) != width ||
    static_cast<int>(this->Texture->GetHeight()) != height)
  {
    for (vtkTextureObject* texture : { this->Texture.Get(), this->Colour.Get() })
    {
      texture->SetWrapS(vtkTextureObject::ClampToEdge);
      texture->SetWrapT(vtkTextureObject::ClampToEdge);
      texture->SetMinificationFilter(vtkTextureObject::Nearest);
      texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    }
    // A depth blit needs the source's depth format: VTK 9.1's render framebuffer has a
    // 32-bit fixed-point depth, with stencil where the window asks for one (as VTK's mapper
    // allocates its copy).
    if (window->GetStencilCapable())
    {
      this->Texture->AllocateDepthStencil(width, height);
    }
    else
    {
      this->Texture->AllocateDepth(width, height, vtkTextureObject::Fixed32);
    }
    this->Colour->Allocate2D(width, height, 4, VTK_UNSIGNED_CHAR);
    window->GetState()->PushDrawFramebufferBinding();
    this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
    this->Framebuffer->AddDepthAttachment(this->Texture);
    this->Framebuffer->AddColorAttachment(0, this->Colour);
    window->GetState()->PopDrawFramebufferBinding();
  }
  // A blit, not glCopyTexSubImage2D: it also reads a multisampled framebuffer (VTK's
  // default), resolving its depth with GL_NEAREST as vtkGPUVolumeRayCastMapper does.
  window->GetState()->PushDrawFramebufferBinding();
  this->Framebuffer->Bind(GL_DRAW_FRAMEBUFFER);
  window->GetState()->vtkglBlitFramebuffer(originX,
    originY,
    originX + width,
    originY + height,
    0,
    0,
    width,
    height,
    GL_DEPTH_BUFFER_BIT,
    GL_NEAREST);
  window->GetState()->PopDrawFramebufferBinding();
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
  program->SetUniform4f("in_fragmentViewport", this->FragmentViewport);
}

//------------------------------------------------------------------------------
void vtkRayMarchOpaqueDepth::SetFragmentViewport(const int viewport[4])
{
  for (int i = 0; i < 4; ++i)
  {
    this->FragmentViewport[i] = static_cast<float>(viewport[i]);
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchOpaqueDepth::Unbind() const
{
  this->Texture->Deactivate();
}

//------------------------------------------------------------------------------
void vtkRayMarchOpaqueDepth::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
    this->Texture->ReleaseGraphicsResources(window);
    this->Colour->ReleaseGraphicsResources(window);
  }
  this->Framebuffer = nullptr;
  this->Texture = nullptr;
  this->Colour = nullptr;
}
