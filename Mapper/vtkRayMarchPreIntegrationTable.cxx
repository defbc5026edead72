#include "vtkRayMarchPreIntegrationTable.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

namespace
{
// Colour and extinction of the 1D classification at density d (linear interpolation).
struct Classification
{
  const std::vector<float>& RGBA;
  int N;

  void At(double d, double rgb[3], double& tauPerUnit) const
  {
    const double x = std::min(std::max(d, 0.0), 1.0) * (this->N - 1);
    const int i = std::min(static_cast<int>(x), this->N - 2);
    const double f = x - i;
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = (1 - f) * this->RGBA[4 * i + c] + f * this->RGBA[4 * (i + 1) + c];
    }
    const double alpha = (1 - f) * this->RGBA[4 * i + 3] + f * this->RGBA[4 * (i + 1) + 3];
    // tau u0 = -ln(1 - alpha); an opaque alpha gets a large but finite extinction.
    tauPerUnit = -std::log1p(-std::min(std::max(alpha, 0.0), 1.0 - 1e-9));
  }
};
}

//------------------------------------------------------------------------------
std::vector<float> vtkRayMarchPreIntegrationTable::Integrate(const std::vector<float>& rgba,
  double stepOverUnit,
  int size)
{
  std::vector<float> table(4 * static_cast<size_t>(size) * size, 0.0f);
  const int n = static_cast<int>(rgba.size() / 4);
  if (n < 2 || size < 2)
  {
    return table;
  }
  const Classification classify{ rgba, n };
  vtkSMPTools::For(0,
    size,
    [&](vtkIdType firstRow, vtkIdType lastRow)
    {
      for (vtkIdType back = firstRow; back < lastRow; ++back)
      {
        for (int front = 0; front < size; ++front)
        {
          const double df = static_cast<double>(front) / (size - 1);
          const double db = static_cast<double>(back) / (size - 1);
          // Enough sub-steps to resolve the classification between df and db.
          const int steps = std::max(8, static_cast<int>(std::ceil(std::abs(db - df) * 1024)));
          const double h = stepOverUnit / steps; // sub-step, in units of u0
          double optical = 0.0;                  // T(s) u0-normalized
          double color[3] = { 0, 0, 0 };
          for (int k = 0; k < steps; ++k)
          {
            // Midpoint rule on each sub-step; within it, exact exponential attenuation.
            const double d = df + (db - df) * (k + 0.5) / steps;
            double rgb[3], tau;
            classify.At(d, rgb, tau);
            const double transmittance = std::exp(-optical);
            const double absorbed = -std::expm1(-tau * h); // 1 - exp(-tau h)
            for (int c = 0; c < 3; ++c)
            {
              color[c] += transmittance * absorbed * rgb[c];
            }
            optical += tau * h;
          }
          float* out = &table[4 * (static_cast<size_t>(back) * size + front)];
          for (int c = 0; c < 3; ++c)
          {
            out[c] = static_cast<float>(std::min(color[c], 1.0));
          }
          out[3] = static_cast<float>(-std::expm1(-optical));
        }
      }
    });
  return table;
}

//------------------------------------------------------------------------------
vtkRayMarchPreIntegrationTable::vtkRayMarchPreIntegrationTable() = default;
vtkRayMarchPreIntegrationTable::~vtkRayMarchPreIntegrationTable() = default;

//------------------------------------------------------------------------------
void vtkRayMarchPreIntegrationTable::Update(vtkOpenGLRenderWindow* window,
  const std::vector<float>& rgba,
  double stepOverUnit)
{
  const bool current = this->Texture && this->Texture->GetContext() == window &&
    this->Texture->GetHandle() != 0 && rgba == this->BuiltSource && stepOverUnit == this->BuiltStep;
  if (current)
  {
    return;
  }
  const std::vector<float> table = Integrate(rgba, stepOverUnit, this->Size);
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
  }
  this->Texture->SetContext(window);
  this->Texture->SetInternalFormat(GL_RGBA32F);
  this->Texture->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Texture->SetWrapT(vtkTextureObject::ClampToEdge);
  this->Texture->SetMinificationFilter(vtkTextureObject::Linear);
  this->Texture->SetMagnificationFilter(vtkTextureObject::Linear);
  this->Texture->Create2DFromRaw(
    this->Size, this->Size, 4, VTK_FLOAT, const_cast<float*>(table.data()));
  this->BuiltSource = rgba;
  this->BuiltStep = stepOverUnit;
  ++this->BuildCount;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkRayMarchPreIntegrationTable::GetTexture() const
{
  return this->Texture;
}

//------------------------------------------------------------------------------
void vtkRayMarchPreIntegrationTable::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  this->BuiltSource.clear();
}
