#include "vtkRayMarchPreIntegrationTable.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
std::vector<float> vtkRayMarchPreIntegrationTable::Integrate(const std::vector<float>& rgba,
  double stepOverUnit,
  int size)
{
  const int n = static_cast<int>(rgba.size() / 4);
  std::vector<float> table(4 * static_cast<size_t>(size) * size, 0.0f);
  if (n < 2 || size < 2)
  {
    return table;
  }
  // The classification resampled at the table's densities d_i = i / (size - 1).
  std::vector<double> tau(size), color(3 * static_cast<size_t>(size));
  std::vector<int> opaque(size);
  for (int i = 0; i < size; ++i)
  {
    const double x = static_cast<double>(i) / (size - 1) * (n - 1);
    const int j = std::min(static_cast<int>(x), n - 2);
    const double f = x - j;
    auto at = [&](int c) { return (1 - f) * rgba[4 * j + c] + f * rgba[4 * (j + 1) + c]; };
    const double alpha = std::min(std::max(at(3), 0.0), 1.0);
    opaque[i] = alpha >= 1.0;
    tau[i] = opaque[i] ? 0.0 : -std::log1p(-alpha); // tau u0 = -ln(1 - alpha)
    for (int c = 0; c < 3; ++c)
    {
      color[3 * i + c] = at(c);
    }
  }
  // Prefix integrals over density (trapezoids): T = int tau dd, E = int c tau dd, and the
  // count of opaque entries, so each entry costs O(1) (Engel et al. 2001, section 4).
  std::vector<double> T(size, 0.0), E(3 * static_cast<size_t>(size), 0.0);
  std::vector<int> opaqueBefore(size + 1, 0);
  const double dd = 1.0 / (size - 1);
  for (int i = 0; i < size; ++i)
  {
    opaqueBefore[i + 1] = opaqueBefore[i] + opaque[i];
    if (i > 0)
    {
      T[i] = T[i - 1] + 0.5 * dd * (tau[i - 1] + tau[i]);
      for (int c = 0; c < 3; ++c)
      {
        E[3 * i + c] = E[3 * (i - 1) + c] +
          0.5 * dd * (color[3 * (i - 1) + c] * tau[i - 1] + color[3 * i + c] * tau[i]);
      }
    }
  }
  vtkSMPTools::For(0,
    size,
    [&](vtkIdType firstRow, vtkIdType lastRow)
    {
      for (vtkIdType back = firstRow; back < lastRow; ++back)
      {
        for (int front = 0; front < size; ++front)
        {
          float* out = &table[4 * (static_cast<size_t>(back) * size + front)];
          const int lo = std::min<int>(front, back), hi = std::max<int>(front, back);
          if (opaqueBefore[hi + 1] - opaqueBefore[lo] > 0)
          {
            // An opaque density on the way: the segment is opaque. What lies before the first
            // opaque density met from the front (a fraction phi of the segment) shines through
            // as usual; the opaque density's colour fills the rest of the transmittance.
            int first = front;
            const int step = back >= front ? 1 : -1;
            while (!opaque[first])
            {
              first += step;
            }
            double before[3] = { 0, 0, 0 };
            double transmittance = 1.0;
            if (first != front)
            {
              const double phi = static_cast<double>(first - front) / (back - front);
              const int a = std::min(front, first), b = std::max(front, first);
              const double optical = T[b] - T[a];
              const double meanTau = optical / ((b - a) * dd);
              const double alpha = -std::expm1(-meanTau * stepOverUnit * phi);
              for (int c = 0; c < 3; ++c)
              {
                before[c] = optical > 0 ? (E[3 * b + c] - E[3 * a + c]) / optical * alpha : 0.0;
              }
              transmittance = 1.0 - alpha;
            }
            for (int c = 0; c < 3; ++c)
            {
              out[c] =
                static_cast<float>(std::min(before[c] + transmittance * color[3 * first + c], 1.0));
            }
            out[3] = 1.0f;
            continue;
          }
          // Mean extinction along the segment (the density is linear between the samples):
          // tau_mean = (T(d_b) - T(d_f)) / (d_b - d_f); at equal densities, tau(d).
          double meanTau = tau[front];
          double meanColor[3] = { color[3 * front], color[3 * front + 1], color[3 * front + 2] };
          if (hi > lo)
          {
            const double span = (hi - lo) * dd;
            const double optical = T[hi] - T[lo];
            meanTau = optical / span;
            for (int c = 0; c < 3; ++c)
            {
              // Emission weighted by extinction; absorption inside the segment is neglected
              // for the colour (exact when the segment is uniform).
              meanColor[c] = optical > 0 ? (E[3 * hi + c] - E[3 * lo + c]) / optical : 0.0;
            }
          }
          const double alpha = -std::expm1(-meanTau * stepOverUnit);
          for (int c = 0; c < 3; ++c)
          {
            out[c] = static_cast<float>(std::min(meanColor[c], 1.0) * alpha);
          }
          out[3] = static_cast<float>(alpha);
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
  this->Texture->SetInternalFormat(GL_RGBA16F);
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
