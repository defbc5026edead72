#include "ViewerFrameCache.h"

#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtk_glew.h>

namespace
{

/** Copy the colour of one framebuffer into another (same size, no scissor). */
void BlitColor(vtkOpenGLState* state,
  vtkOpenGLFramebufferObject* from,
  vtkOpenGLFramebufferObject* to,
  int width,
  int height)
{
  state->PushFramebufferBindings();
  from->Bind(GL_READ_FRAMEBUFFER);
  from->ActivateReadBuffer(0);
  to->Bind(GL_DRAW_FRAMEBUFFER);
  to->ActivateDrawBuffer(0);
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglBlitFramebuffer(
    0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  state->PopFramebufferBindings();
}

} // namespace

bool ViewerFrameCache::Fits(const int size[2]) const
{
  return this->Valid && this->Size[0] == size[0] && this->Size[1] == size[1];
}

void ViewerFrameCache::Restore(vtkOpenGLRenderWindow* window)
{
  vtkOpenGLFramebufferObject* target = window->GetRenderFramebuffer();
  vtkOpenGLState* state = window->GetState();
  const int* size = window->GetSize();
  if (this->Fits(size))
  {
    BlitColor(state, this->Framebuffer, target, size[0], size[1]);
    return;
  }
  vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglClearColor clear(state);
  state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
}

void ViewerFrameCache::Keep(vtkOpenGLRenderWindow* window, int panelWidth)
{
  vtkOpenGLFramebufferObject* target = window->GetRenderFramebuffer();
  vtkOpenGLState* state = window->GetState();
  const int* size = window->GetSize();
  if (!this->Framebuffer || this->Size[0] != size[0] || this->Size[1] != size[1])
  {
    if (this->Framebuffer)
    {
      this->Framebuffer->ReleaseGraphicsResources(window);
    }
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(window);
    state->PushFramebufferBindings();
    this->Framebuffer->PopulateFramebuffer(
      size[0], size[1], true, 1, VTK_UNSIGNED_CHAR, false, 0, 0);
    state->PopFramebufferBindings();
    this->Size[0] = size[0];
    this->Size[1] = size[1];
  }
  {
    // No renderer covers the panel's strip: clear it, or the last panel would show through.
    vtkOpenGLState::ScopedglScissor scissorBox(state);
    vtkOpenGLState::ScopedglEnableDisable scissor(state, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglClearColor clear(state);
    state->vtkglEnable(GL_SCISSOR_TEST);
    state->vtkglScissor(0, 0, panelWidth, size[1]);
    state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
  }
  BlitColor(state, target, this->Framebuffer, size[0], size[1]);
  this->Valid = true;
}

void ViewerFrameCache::Release(vtkRenderWindow* window)
{
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
    this->Framebuffer = nullptr;
  }
}
