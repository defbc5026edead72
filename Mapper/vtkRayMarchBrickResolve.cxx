#include "vtkRayMarchBrickResolve.h"

#include "vtkRayMarchColumnMajor.h"
#include "vtkRayMarchRaySetup.h"
#include "vtkRayMarchShaderComposer.h"
#include "vtkRayMarchTransferFunctionTable.h"

#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

//------------------------------------------------------------------------------
vtkRayMarchBrickResolve::vtkRayMarchBrickResolve() = default;
vtkRayMarchBrickResolve::~vtkRayMarchBrickResolve() = default;

//------------------------------------------------------------------------------
vtkRayMarchProxyQuad::BlendMode vtkRayMarchBrickResolve::CombineMode(
  vtkRayMarchFeatureSet::BlendKind blend)
{
  using Blend = vtkRayMarchFeatureSet::BlendKind;
  return blend == Blend::MaximumIntensity || blend == Blend::MinimumIntensity
    ? vtkRayMarchProxyQuad::BlendMode::Maximum
    : vtkRayMarchProxyQuad::BlendMode::Add;
}

//------------------------------------------------------------------------------
std::array<float, 4> vtkRayMarchBrickResolve::ClearValue(vtkRayMarchFeatureSet::BlendKind blend)
{
  // The extremes: below any density, flag 0 (no sample); the sums: zero.
  return CombineMode(blend) == vtkRayMarchProxyQuad::BlendMode::Maximum
    ? std::array<float, 4>{ { -3.0e38f, 0.0f, 0.0f, 0.0f } }
    : std::array<float, 4>{ { 0.0f, 0.0f, 0.0f, 0.0f } };
}

//------------------------------------------------------------------------------
vtkRayMarchReducedImage* vtkRayMarchBrickResolve::Resolve(vtkOpenGLRenderWindow* window,
  const vtkRayMarchReducedImage& partial,
  const vtkRayMarchFeatureSet& features,
  const vtkRayMarchTransferFunctionTable& table)
{
  vtkTextureObject* partialTexture = partial.GetTexture();
  if (!partialTexture || !this->Resolved.Begin(window, partial.GetSize()))
  {
    return nullptr;
  }
  const std::string source = vtkRayMarchShaderComposer::BrickResolveShader(features);
  if (!this->Quad || source != this->Source)
  {
    if (this->Quad)
    {
      this->Quad->ReleaseGraphicsResources(window);
    }
    this->Quad.reset(new vtkOpenGLQuadHelper(window,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(),
      source.c_str(),
      ""));
    this->Source = source;
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
  }
  bool drawn = false;
  if (this->Quad->Program)
  {
    // Each texel replaced by its resolved colour: no blending into the cleared target.
    vtkOpenGLState* state = window->GetState();
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
    state->vtkglDisable(GL_DEPTH_TEST);
    partialTexture->Activate();
    this->Quad->Program->SetUniformi("in_partial", partialTexture->GetTextureUnit());
    if (features.TransferFunction)
    {
      table.Bind(this->Quad->Program);
    }
    this->Quad->Render();
    if (features.TransferFunction)
    {
      table.Unbind();
    }
    partialTexture->Deactivate();
    drawn = true;
  }
  this->Resolved.Finish(window);
  return drawn ? &this->Resolved : nullptr;
}

//------------------------------------------------------------------------------
bool vtkRayMarchBrickResolve::DrawCovered(vtkOpenGLRenderWindow* window,
  const vtkRayMarchReducedImage& bricks,
  const vtkRayMarchRaySetup& wholeRays,
  int samples,
  bool opaqueGeometry,
  vtkRayMarchProxyQuad& quad,
  int originX,
  int originY,
  int width,
  int height)
{
  vtkTextureObject* image = bricks.GetTexture();
  vtkShaderProgram* program = image
    ? window->GetShaderCache()->ReadyShaderProgram(
        vtkRayMarchShaderComposer::VertexShader().c_str(),
        vtkRayMarchShaderComposer::BricksOverFrameShader(samples, opaqueGeometry).c_str(),
        "")
    : nullptr;
  if (!program)
  {
    return false;
  }
  vtkOpenGLState* state = window->GetState();
  state->vtkglViewport(originX, originY, width, height);
  state->vtkglScissor(originX, originY, width, height);
  const auto ndcToTC = vtkRayMarchColumnMajor<4>(wholeRays.NDCToTC.data());
  program->SetUniformMatrix4x4("in_ndcToTC", const_cast<float*>(ndcToTC.data()));
  program->SetUniformf("in_nearCapNDC", static_cast<float>(wholeRays.NearCapNDC));
  program->SetUniform3f("in_boxMinTC", wholeRays.BoxMinTC.data());
  program->SetUniform3f("in_boxMaxTC", wholeRays.BoxMaxTC.data());
  vtkRayMarchProxyQuad::SetCoverageUniforms(program, samples, originX, originY, width, height);
  if (opaqueGeometry)
  {
    const auto columns = vtkRayMarchColumnMajor<4>(wholeRays.TCToNDC.data());
    program->SetUniformMatrix4x4("in_tcToNDC", const_cast<float*>(columns.data()));
  }
  image->Activate();
  program->SetUniformi("in_bricksImage", image->GetTextureUnit());
  quad.Draw(window,
    program,
    wholeRays.ScreenRectNDC,
    width,
    height,
    opaqueGeometry ? vtkRayMarchProxyQuad::DepthMode::Test : vtkRayMarchProxyQuad::DepthMode::None,
    vtkRayMarchProxyQuad::BlendMode::Over);
  image->Deactivate();
  return true;
}

//------------------------------------------------------------------------------
void vtkRayMarchBrickResolve::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Quad)
  {
    this->Quad->ReleaseGraphicsResources(window);
  }
  this->Quad.reset();
  this->Source.clear();
  this->Resolved.ReleaseGraphicsResources(window);
}
