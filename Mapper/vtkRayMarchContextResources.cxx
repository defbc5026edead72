#include "vtkRayMarchContextResources.h"

#include "vtk_glew.h"

#include <algorithm>
#include <cctype>
#include <string>

//------------------------------------------------------------------------------
void vtkRayMarchContextResources::Bind(vtkShaderProgram* program,
  const vtkRayMarchFeatureSet& features,
  const int dims[3],
  double jitterRotation,
  const vtkRayMarchContextResources* volume) const
{
  const vtkRayMarchContextResources& own = volume ? *volume : *this;
  // RGBA data are coloured with their texels as VTK 9.1 reads them, not their ranges.
  own.Volume.Bind(program, features.Components == vtkRayMarchFeatureSet::ComponentKind::RGBA);
  const bool components = features.ComponentCount > 1;
  if (components)
  {
    this->ComponentTables.Bind(program);
  }
  else if (features.TransferFunction2D)
  {
    this->Table2D.Bind(program);
  }
  else if (features.TransferFunction && !features.PreIntegrated)
  {
    this->Table.Bind(program);
  }
  if (features.GradientOpacity)
  {
    this->GradientOpacity.Bind(program);
  }
  if (features.PrecomputedGradients)
  {
    own.Gradients.Bind(program);
  }
  if (features.Jitter)
  {
    this->Noise.Bind(program, jitterRotation);
  }
  if (features.BinaryMask)
  {
    own.Mask.BindAsMask(program, false);
  }
  if (features.LabelMap)
  {
    own.Mask.BindAsMask(program, true);
    this->LabelMap.Bind(program, features.LabelGradientOpacity);
  }
  if (features.PreIntegrated)
  {
    this->PreIntegration.Bind(program);
  }
  if (features.EmptySpaceSkipping)
  {
    own.Occupancy.Bind(program, dims);
  }
  if (features.OpaqueDepth)
  {
    this->Depth.Bind(program);
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchContextResources::Unbind(const vtkRayMarchFeatureSet& features,
  const vtkRayMarchContextResources* volume) const
{
  const vtkRayMarchContextResources& own = volume ? *volume : *this;
  own.Volume.Unbind();
  if (features.ComponentCount > 1)
  {
    this->ComponentTables.Unbind();
  }
  else if (features.TransferFunction2D)
  {
    this->Table2D.Unbind();
  }
  else if (features.TransferFunction && !features.PreIntegrated)
  {
    this->Table.Unbind();
  }
  if (features.GradientOpacity)
  {
    this->GradientOpacity.Unbind();
  }
  if (features.PrecomputedGradients)
  {
    own.Gradients.Unbind();
  }
  if (features.Jitter)
  {
    this->Noise.Unbind();
  }
  if (features.BinaryMask || features.LabelMap)
  {
    own.Mask.Unbind();
  }
  if (features.LabelMap)
  {
    this->LabelMap.Unbind(features.LabelGradientOpacity);
  }
  if (features.EmptySpaceSkipping)
  {
    own.Occupancy.Unbind();
  }
  if (features.PreIntegrated)
  {
    this->PreIntegration.Unbind();
  }
  if (features.OpaqueDepth)
  {
    this->Depth.Unbind();
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchContextResources::ReleaseGraphicsResources(vtkWindow* window)
{
  this->SoftwareRasterizer = -1; // a new context may be another renderer's
  this->Volume.ReleaseGraphicsResources(window);
  this->Table.ReleaseGraphicsResources(window);
  this->ComponentTables.ReleaseGraphicsResources(window);
  this->Table2D.ReleaseGraphicsResources(window);
  this->Mask.ReleaseGraphicsResources(window);
  this->LabelMap.ReleaseGraphicsResources(window);
  this->GradientOpacity.ReleaseGraphicsResources(window);
  this->Gradients.ReleaseGraphicsResources(window);
  this->Noise.ReleaseGraphicsResources(window);
  this->Occupancy.ReleaseGraphicsResources(window);
  this->PreIntegration.ReleaseGraphicsResources(window);
  this->Depth.ReleaseGraphicsResources(window);
  this->Quad.ReleaseGraphicsResources();
  this->Reduced.ReleaseGraphicsResources(window);
  this->Accumulation.ReleaseGraphicsResources(window);
  this->BrickTarget.ReleaseGraphicsResources(window);
  this->BrickResolve.ReleaseGraphicsResources(window);
  this->Progressive.Reset();
  this->OccupancyVolumeUpload = -1;
  for (auto& brick : this->Bricks)
  {
    brick->ReleaseGraphicsResources(window);
  }
  this->Bricks.clear();
}

//------------------------------------------------------------------------------
bool vtkRayMarchContextResources::NamesSoftwareRasterizer(const char* renderer)
{
  if (!renderer)
  {
    return false;
  }
  std::string name(renderer);
  std::transform(name.begin(),
    name.end(),
    name.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* software : { "llvmpipe",
         "softpipe",
         "swrast",
         "swiftshader",
         "gdi generic",
         "microsoft basic render driver",
         "apple software renderer" })
  {
    if (name.find(software) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkRayMarchContextResources::RendersInSoftware()
{
  if (this->SoftwareRasterizer < 0)
  {
    this->SoftwareRasterizer =
      NamesSoftwareRasterizer(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) ? 1 : 0;
  }
  return this->SoftwareRasterizer == 1;
}
