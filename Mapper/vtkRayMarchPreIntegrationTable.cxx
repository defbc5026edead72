#include "vtkRayMarchPreIntegrationTable.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
std::vector<float> vtkRayMarchPreIntegrationTable::Integrate(const std::vector<float>& rgba,
  double stepOverUnit,
  int size,
  std::vector<float>* transmittance)
{
  const int n = static_cast<int>(rgba.size() / 4);
  std::vector<float> table(4 * static_cast<size_t>(std::max(size, 0)) * std::max(size, 0), 0.0f);
  if (transmittance)
  {
    transmittance->assign(table.size() / 4, 1.0f);
  }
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
          const size_t entry = static_cast<size_t>(back) * size + front;
          float* out = &table[4 * entry];
          double result[4] = { 0, 0, 0, 0 };
          double segmentDepth = 0.0; // infinite where the segment meets an opaque density
          if (front == back)
          {
            segmentDepth = opaque[front] ? HUGE_VAL : tau[front] * stepOverUnit;
            const double alpha = opaque[front] ? 1.0 : -std::expm1(-tau[front] * stepOverUnit);
            for (int c = 0; c < 3; ++c)
            {
              result[c] = color[3 * front + c] * alpha;
            }
            result[3] = alpha;
          }
          else
          {
            // The segment is linear in density, so the part between densities k and m takes
            // the fraction |m - k| / |b - f| of the step: its optical depth is
            // (L / u0) |T(m) - T(k)| / (|b - f| dd), its colour the extinction-weighted mean
            // over [k, m]. The segment is cut into n such parts of equal length on table
            // entries, n = 8 times its optical depth, plus one (at most one part a table
            // entry), and the parts are composited front to back: the absorption inside the
            // segment counts. A part of optical depth 1/8 taken at its mean colour errs by
            // about 6 % of the colour change across it. Once less than 1e-4 of the light is
            // left (below what 8 bits or the half-float table can show) the colour is
            // complete; the opacity is exact either way, 1 - exp(-depth).
            // An opaque entry on the way ends the segment with its colour.
            const int span = static_cast<int>(std::abs(back - front));
            const int dir = back > front ? 1 : -1;
            const double scale = stepOverUnit / (span * dd);
            const int lo = std::min<int>(front, back), hi = std::max<int>(front, back);
            const double depth = scale * (T[hi] - T[lo]);
            const int parts =
              static_cast<int>(std::min<double>(span, std::ceil(8.0 * depth) + 1.0));
            double transmittance = 1.0;
            // Composite the part of the segment between table entries k and m.
            auto addPart = [&](int from, int to)
            {
              const int a = std::min(from, to), b = std::max(from, to);
              const double optical = T[b] - T[a];
              if (optical > 0.0)
              {
                const double alpha = -std::expm1(-scale * optical);
                for (int c = 0; c < 3; ++c)
                {
                  result[c] += transmittance * alpha * (E[3 * b + c] - E[3 * a + c]) / optical;
                }
                transmittance *= 1.0 - alpha;
              }
            };
            int k = front;
            for (int part = 1; part <= parts && transmittance > 1e-4; ++part)
            {
              const int m =
                front + dir * static_cast<int>(std::lround(double(part) * span / parts));
              const int a = std::min(k, m), b = std::max(k, m);
              if (opaqueBefore[b + 1] - opaqueBefore[a] > 0)
              {
                // The first opaque entry from k on: what lies before it, then its colour.
                int first = k;
                while (!opaque[first])
                {
                  first += dir;
                }
                addPart(k, first);
                for (int c = 0; c < 3; ++c)
                {
                  result[c] += transmittance * color[3 * first + c];
                }
                break;
              }
              addPart(k, m);
              k = m;
            }
            // (The last part ends on the back entry, so an opaque back entry was met above.)
            const bool anyOpaque = opaqueBefore[hi + 1] - opaqueBefore[lo] > 0;
            result[3] = anyOpaque ? 1.0 : -std::expm1(-depth);
            segmentDepth = anyOpaque ? HUGE_VAL : depth;
          }
          if (transmittance)
          {
            (*transmittance)[entry] = static_cast<float>(std::exp(-segmentDepth));
          }
          for (int c = 0; c < 4; ++c)
          {
            out[c] = static_cast<float>(std::min(result[c], 1.0));
          }
        }
      }
    });
  return table;
}

namespace
{
// A size x size float texture with `components` channels, stored as `internalFormat`,
// bilinear and clamped to its edges: the table and its transmittances.
void Upload(vtkTextureObject* texture,
  vtkOpenGLRenderWindow* window,
  unsigned int internalFormat,
  int size,
  int components,
  const std::vector<float>& data)
{
  texture->SetContext(window);
  texture->SetInternalFormat(internalFormat);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  texture->Create2DFromRaw(size, size, components, VTK_FLOAT, const_cast<float*>(data.data()));
}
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
  std::vector<float> transmittance;
  const std::vector<float> table = Integrate(rgba, stepOverUnit, this->Size, &transmittance);
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->TransmittanceTexture = vtkSmartPointer<vtkTextureObject>::New();
  }
  Upload(this->Texture, window, GL_RGBA16F, this->Size, 4, table);
  Upload(this->TransmittanceTexture, window, GL_R32F, this->Size, 1, transmittance);
  this->BuiltSource = rgba;
  this->BuiltStep = stepOverUnit;
  ++this->BuildCount;
}

//------------------------------------------------------------------------------
vtkTextureObject* vtkRayMarchPreIntegrationTable::GetTexture() const
{
  return this->Texture;
}

vtkTextureObject* vtkRayMarchPreIntegrationTable::GetTransmittanceTexture() const
{
  return this->TransmittanceTexture;
}

//------------------------------------------------------------------------------
void vtkRayMarchPreIntegrationTable::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
    this->TransmittanceTexture->ReleaseGraphicsResources(window);
  }
  this->BuiltSource.clear();
}

//------------------------------------------------------------------------------
void vtkRayMarchPreIntegrationTable::Bind(vtkShaderProgram* program) const
{
  this->Texture->Activate();
  program->SetUniformi("in_preIntegrated", this->Texture->GetTextureUnit());
  this->TransmittanceTexture->Activate();
  program->SetUniformi(
    "in_preIntegratedTransmittance", this->TransmittanceTexture->GetTextureUnit());
  program->SetUniformf("in_preIntegratedSize", static_cast<float>(this->Size));
}

//------------------------------------------------------------------------------
void vtkRayMarchPreIntegrationTable::Unbind() const
{
  this->Texture->Deactivate();
  this->TransmittanceTexture->Deactivate();
}
