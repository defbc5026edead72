#include "vtkRayMarchReducedImage.h"

#include "raymarch_glsl_upsample_fs.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cstdlib>

//------------------------------------------------------------------------------
vtkRayMarchReducedImage::vtkRayMarchReducedImage(int texelType)
  : TexelType(texelType)
{
}
vtkRayMarchReducedImage::~vtkRayMarchReducedImage() = default;

//------------------------------------------------------------------------------
void vtkRayMarchReducedImage::ReducedSize(int width, int height, double distance, int size[2])
{
  // VTK: WindowSize /= ImageSampleDistance, an int divided by a float, truncated.
  size[0] = std::max(1, static_cast<int>(width / static_cast<float>(distance)));
  size[1] = std::max(1, static_cast<int>(height / static_cast<float>(distance)));
}

//------------------------------------------------------------------------------
bool vtkRayMarchReducedImage::Begin(vtkOpenGLRenderWindow* window,
  const int size[2],
  bool clear,
  const float* clearValue)
{
  if (!this->Framebuffer || this->Framebuffer->GetContext() != window)
  {
    this->ReleaseGraphicsResources(window);
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
    this->Colour = vtkSmartPointer<vtkTextureObject>::New();
    this->Colour->SetContext(window);
    this->Size[0] = this->Size[1] = 0;
  }
  vtkOpenGLState* state = window->GetState();
  state->PushFramebufferBindings();
  this->Framebuffer->Bind();
  if (size[0] != this->Size[0] || size[1] != this->Size[1])
  {
    this->Colour->Create2D(size[0], size[1], 4, this->TexelType, false);
    this->Colour->SetWrapS(vtkTextureObject::ClampToEdge);
    this->Colour->SetWrapT(vtkTextureObject::ClampToEdge);
    this->Framebuffer->AddColorAttachment(0, this->Colour);
    this->Size[0] = size[0];
    this->Size[1] = size[1];
    clear = true;
  }
  this->Framebuffer->ActivateDrawBuffers(1);
  if (!this->Framebuffer->CheckFrameBufferStatus(GL_FRAMEBUFFER))
  {
    state->PopFramebufferBindings();
    return false;
  }
  state->vtkglViewport(0, 0, size[0], size[1]);
  state->vtkglScissor(0, 0, size[0], size[1]);
  if (clear)
  {
    // A float target keeps clear values outside [0, 1] (only fixed-point ones are clamped).
    const float none[4] = { 0.0f, 0.0f, 0.0f, 0.0f };
    const float* value = clearValue ? clearValue : none;
    state->vtkglClearColor(value[0], value[1], value[2], value[3]);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchReducedImage::CanReadWhileDrawing()
{
  // RAYMARCH_NO_TEXTURE_BARRIER (set, any value) takes the path of a context without one.
  return !std::getenv("RAYMARCH_NO_TEXTURE_BARRIER") &&
    (GLEW_VERSION_4_5 || GLEW_ARB_texture_barrier || GLEW_NV_texture_barrier);
}

//------------------------------------------------------------------------------
void vtkRayMarchReducedImage::TextureBarrier()
{
  if (GLEW_VERSION_4_5 || GLEW_ARB_texture_barrier)
  {
    glTextureBarrier();
  }
  else if (GLEW_NV_texture_barrier)
  {
    glTextureBarrierNV();
  }
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkRayMarchReducedImage::GetTexture() const
{
  return this->Colour;
}

//------------------------------------------------------------------------------
void vtkRayMarchReducedImage::Finish(vtkOpenGLRenderWindow* window)
{
  window->GetState()->PopFramebufferBindings();
}

//------------------------------------------------------------------------------
void vtkRayMarchReducedImage::End(vtkOpenGLRenderWindow* window,
  int originX,
  int originY,
  int width,
  int height,
  double weight)
{
  this->Finish(window);
  this->Draw(window, originX, originY, width, height, weight);
}

//------------------------------------------------------------------------------
void vtkRayMarchReducedImage::Draw(vtkOpenGLRenderWindow* window,
  int originX,
  int originY,
  int width,
  int height,
  double weight,
  bool add)
{
  if (!this->Colour || this->Size[0] < 1)
  {
    return;
  }
  vtkOpenGLState* state = window->GetState();
  state->vtkglViewport(originX, originY, width, height);
  state->vtkglScissor(originX, originY, width, height);
  if (!this->Quad)
  {
    this->Quad.reset(new vtkOpenGLQuadHelper(window,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(),
      raymarch_glsl_upsample_fs,
      ""));
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  if (!this->Quad->Program)
  {
    return;
  }
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  const GLenum destination = add ? GL_ONE : GL_ONE_MINUS_SRC_ALPHA;
  state->vtkglBlendFuncSeparate(GL_ONE, destination, GL_ONE, destination);
  // Texel for pixel at the target's own size (exact), bilinear when drawn larger.
  const int filter = this->Size[0] == width && this->Size[1] == height ? vtkTextureObject::Nearest
                                                                       : vtkTextureObject::Linear;
  this->Colour->SetMinificationFilter(filter);
  this->Colour->SetMagnificationFilter(filter);
  this->Colour->Activate();
  this->Quad->Program->SetUniformi("in_reducedImage", this->Colour->GetTextureUnit());
  this->Quad->Program->SetUniformf("in_weight", static_cast<float>(weight));
  this->Quad->Render();
  this->Colour->Deactivate();
}

//------------------------------------------------------------------------------
void vtkRayMarchReducedImage::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(window);
  }
  this->Quad.reset();
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
  }
  if (this->Colour)
  {
    this->Colour->ReleaseGraphicsResources(window);
  }
  this->Framebuffer = nullptr;
  this->Colour = nullptr;
  this->Size[0] = this->Size[1] = 0;
}
