#include "vtkRayMarchGradientTexture.h"

#include "vtkDataArray.h"
#include "vtkRayMarchTexture3D.h"
#include "vtkRayMarchVolumeTexture.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
std::vector<float> vtkRayMarchGradientTexture::Compute(vtkDataArray* scalars,
  const int dims[3],
  const double spacing[3],
  const double range[2],
  double gradientStep)
{
  const vtkIdType count = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
  std::vector<float> density(static_cast<size_t>(count));
  vtkSMPTools::For(0,
    count,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType id = first; id < last; ++id)
      {
        density[id] = static_cast<float>(
          vtkRayMarchVolumeTexture::NormalizedDensity(scalars->GetComponent(id, 0), range));
      }
    });
  const vtkIdType stride[3] = { 1, dims[0], static_cast<vtkIdType>(dims[0]) * dims[1] };
  double tapTexels[3], denominator[3];
  for (int a = 0; a < 3; ++a)
  {
    // As gradient.glsl: h voxels of 1 / (N - 1) of the texture each (SetGradientUniforms).
    const double cells = dims[a] > 1 ? dims[a] - 1 : 1;
    tapTexels[a] = gradientStep * dims[a] / cells;
    denominator[a] = 2.0 * gradientStep * std::abs(spacing[a]) * dims[a] / cells;
  }
  std::vector<float> gradient(3 * static_cast<size_t>(count));
  vtkSMPTools::For(0,
    count,
    [&](vtkIdType first, vtkIdType last)
    {
      for (vtkIdType id = first; id < last; ++id)
      {
        const int index[3] = { static_cast<int>(id % dims[0]),
          static_cast<int>((id / dims[0]) % dims[1]),
          static_cast<int>(id / stride[2]) };
        for (int a = 0; a < 3; ++a)
        {
          // f at grid position x along axis a, clamped to [0, N - 1], linear between points.
          auto along = [&](double x)
          {
            x = std::min(std::max(x, 0.0), static_cast<double>(dims[a] - 1));
            const int i0 = static_cast<int>(std::floor(x));
            const int i1 = std::min(i0 + 1, dims[a] - 1);
            const double w = x - i0;
            const vtkIdType base = id - index[a] * stride[a];
            return (1.0 - w) * density[base + i0 * stride[a]] + w * density[base + i1 * stride[a]];
          };
          const double difference = along(index[a] + tapTexels[a]) - along(index[a] - tapTexels[a]);
          gradient[3 * id + a] = static_cast<float>(difference / denominator[a]);
        }
      }
    });
  return gradient;
}

//------------------------------------------------------------------------------
vtkRayMarchGradientTexture::vtkRayMarchGradientTexture() = default;
vtkRayMarchGradientTexture::~vtkRayMarchGradientTexture() = default;

//------------------------------------------------------------------------------
void vtkRayMarchGradientTexture::Update(vtkOpenGLRenderWindow* window,
  vtkDataArray* scalars,
  const int dims[3],
  const double spacing[3],
  const double range[2],
  double gradientStep,
  int volumeUpload)
{
  const bool current = this->Texture && this->Texture->GetContext() == window &&
    this->Texture->GetHandle() != 0 && volumeUpload == this->BuiltVolumeUpload &&
    gradientStep == this->BuiltGradientStep;
  if (current)
  {
    return;
  }
  const std::vector<float> gradient = Compute(scalars, dims, spacing, range, gradientStep);
  vtkRayMarchUploadTexture3D(window,
    this->Texture,
    GL_RGB16F,
    GL_RGB,
    vtkTextureObject::Linear,
    dims,
    3,
    VTK_FLOAT,
    const_cast<float*>(gradient.data()));
  this->BuiltVolumeUpload = volumeUpload;
  this->BuiltGradientStep = gradientStep;
  ++this->BuildCount;
}

//------------------------------------------------------------------------------
void vtkRayMarchGradientTexture::Bind(vtkShaderProgram* program) const
{
  this->Texture->Activate();
  program->SetUniformi("in_gradients", this->Texture->GetTextureUnit());
}

//------------------------------------------------------------------------------
void vtkRayMarchGradientTexture::Unbind() const
{
  this->Texture->Deactivate();
}

//------------------------------------------------------------------------------
void vtkRayMarchGradientTexture::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->BuiltVolumeUpload = -1;
}
