#include "vtkRayMarchProxyQuad.h"

#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

#include <algorithm>
#include <vector>

//------------------------------------------------------------------------------
vtkRayMarchProxyQuad::vtkRayMarchProxyQuad() = default;

//------------------------------------------------------------------------------
vtkRayMarchProxyQuad::~vtkRayMarchProxyQuad() = default;

//------------------------------------------------------------------------------
void vtkRayMarchProxyQuad::Draw(vtkOpenGLRenderWindow* window,
  vtkShaderProgram* program,
  const std::array<double, 4>& screenRectNDC,
  int width,
  int height,
  DepthMode depth,
  BlendMode blendMode)
{
  if (!this->Quad)
  {
    this->Quad = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    this->Buffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->Buffer->SetType(vtkOpenGLBufferObject::ArrayBuffer);
  }
  const double marginX = 2.0 / width, marginY = 2.0 / height;
  const float x0 = static_cast<float>(std::max(-1.0, screenRectNDC[0] - marginX));
  const float y0 = static_cast<float>(std::max(-1.0, screenRectNDC[1] - marginY));
  const float x1 = static_cast<float>(std::min(1.0, screenRectNDC[2] + marginX));
  const float y1 = static_cast<float>(std::min(1.0, screenRectNDC[3] + marginY));
  const std::array<float, 12> quad{ { x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1 } };
  this->Quad->Bind();
  this->Buffer->Upload(quad.data(), quad.size(), vtkOpenGLBufferObject::ArrayBuffer);
  if (this->BoundProgram != program)
  {
    this->Quad->ReleaseGraphicsResources();
    this->Quad->Bind();
    this->Quad->AddAttributeArray(
      program, this->Buffer, "vertexNDC", 0, 2 * sizeof(float), VTK_FLOAT, 2, false);
    this->BoundProgram = program;
  }

  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cull(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglDisable(GL_CULL_FACE);
  const GLenum source = blendMode == BlendMode::Under ? GL_ONE_MINUS_DST_ALPHA : GL_ONE;
  const GLenum destination = blendMode == BlendMode::Over ? GL_ONE_MINUS_SRC_ALPHA : GL_ONE;
  state->vtkglBlendFuncSeparate(source, destination, source, destination);
  if (blendMode == BlendMode::Maximum)
  {
    state->vtkglBlendEquation(GL_MAX); // the factors do not apply to MAX
  }
  if (depth == DepthMode::Write)
  {
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_ALWAYS);
    state->vtkglDepthMask(GL_TRUE);
  }
  else
  {
    state->SetEnumState(GL_DEPTH_TEST, depth == DepthMode::Test);
    state->vtkglDepthMask(GL_FALSE);
  }
  glDrawArrays(GL_TRIANGLES, 0, 6);
  if (blendMode == BlendMode::Maximum)
  {
    state->vtkglBlendEquation(GL_FUNC_ADD); // VTK's own
  }
  this->Quad->Release();
}

//------------------------------------------------------------------------------
void vtkRayMarchProxyQuad::ReleaseGraphicsResources()
{
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources();
  }
  if (this->Buffer)
  {
    this->Buffer->ReleaseGraphicsResources();
  }
  this->Quad = nullptr;
  this->Buffer = nullptr;
  this->BoundProgram = nullptr;
}

//------------------------------------------------------------------------------
void vtkRayMarchProxyQuad::SetCoverageUniforms(vtkShaderProgram* program,
  int samples,
  int originX,
  int originY,
  int width,
  int height)
{
  std::vector<float> positions(2 * static_cast<size_t>(samples));
  for (int i = 0; i < samples; ++i)
  {
    glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(i), &positions[2 * i]);
  }
  program->SetUniform2fv(
    "in_samplePositions", samples, reinterpret_cast<const float(*)[2]>(positions.data()));
  const float viewport[4] = { static_cast<float>(originX),
    static_cast<float>(originY),
    static_cast<float>(width),
    static_cast<float>(height) };
  program->SetUniform4f("in_coverageViewport", viewport);
}
