#include "vtkRayMarchPreIntegrationTable.h"

#include "vtkOpenGLRenderWindow.h"
#include "vtkSMPTools.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
struct vtkRayMarchPreIntegrationTable::Samples
{
  int Size = 0;
  /// Density between neighbouring entries, 1 / (W - 1).
  double Step = 0.0;
  /// tau u0 = -ln(1 - alpha) (0 where opaque), RGB, and whether alpha is 1.
  std::vector<double> Tau, Color;
  std::vector<int> Opaque;
  /// T_i = int_0^d_i tau dd, E_i = int_0^d_i c tau dd, OpaqueBefore_i = opaque entries < i.
  std::vector<double> T, E;
  std::vector<int> OpaqueBefore;
};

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
  Samples samples;
  samples.Size = size;
  samples.Step = 1.0 / (size - 1);
  Resample(rgba, samples);
  AccumulatePrefixIntegrals(samples);
  float* transmittanceData = transmittance ? transmittance->data() : nullptr;
  vtkSMPTools::For(0,
    size,
    [&](vtkIdType firstRow, vtkIdType lastRow)
    { IntegrateRows(samples, stepOverUnit, firstRow, lastRow, table.data(), transmittanceData); });
  return table;
}

//------------------------------------------------------------------------------
void vtkRayMarchPreIntegrationTable::Resample(const std::vector<float>& rgba, Samples& samples)
{
  // x = d_i (N - 1) in the N classification samples, j = floor(x) (at most N - 2),
  // value = (1 - f) rgba_j + f rgba_j+1 with f = x - j.
  const int n = static_cast<int>(rgba.size() / 4);
  const int size = samples.Size;
  samples.Tau.resize(size);
  samples.Color.resize(3 * static_cast<size_t>(size));
  samples.Opaque.resize(size);
  for (int i = 0; i < size; ++i)
  {
    const double x = static_cast<double>(i) / (size - 1) * (n - 1);
    const int j = std::min(static_cast<int>(x), n - 2);
    const double f = x - j;
    auto at = [&](int c) { return (1 - f) * rgba[4 * j + c] + f * rgba[4 * (j + 1) + c]; };
    const double alpha = std::min(std::max(at(3), 0.0), 1.0);
    samples.Opaque[i] = alpha >= 1.0;
    samples.Tau[i] = samples.Opaque[i] ? 0.0 : -std::log1p(-alpha); // tau u0 = -ln(1 - alpha)
    for (int c = 0; c < 3; ++c)
    {
      samples.Color[3 * i + c] = at(c);
    }
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchPreIntegrationTable::AccumulatePrefixIntegrals(Samples& samples)
{
  // Trapezoids: T_i = T_i-1 + dd (tau_i-1 + tau_i) / 2, E likewise with c tau, so each
  // entry costs O(1) (Engel et al. 2001, section 4).
  const int size = samples.Size;
  const std::vector<double>& tau = samples.Tau;
  const std::vector<double>& color = samples.Color;
  std::vector<double>& T = samples.T;
  std::vector<double>& E = samples.E;
  T.assign(size, 0.0);
  E.assign(3 * static_cast<size_t>(size), 0.0);
  samples.OpaqueBefore.assign(size + 1, 0);
  const double dd = samples.Step;
  for (int i = 0; i < size; ++i)
  {
    samples.OpaqueBefore[i + 1] = samples.OpaqueBefore[i] + samples.Opaque[i];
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
}

//------------------------------------------------------------------------------
void vtkRayMarchPreIntegrationTable::IntegrateRows(const Samples& samples,
  double stepOverUnit,
  vtkIdType firstRow,
  vtkIdType lastRow,
  float* table,
  float* transmittance)
{
  // Entry (front, back) at back W + front: min(RGBA, 1), and exp(-T(L)).
  const int size = samples.Size;
  for (vtkIdType back = firstRow; back < lastRow; ++back)
  {
    for (int front = 0; front < size; ++front)
    {
      const size_t entry = static_cast<size_t>(back) * size + front;
      double result[4] = { 0, 0, 0, 0 };
      const double segmentDepth =
        IntegrateSegment(samples, front, static_cast<int>(back), stepOverUnit, result);
      if (transmittance)
      {
        transmittance[entry] = static_cast<float>(std::exp(-segmentDepth));
      }
      float* out = &table[4 * entry];
      for (int c = 0; c < 4; ++c)
      {
        out[c] = static_cast<float>(std::min(result[c], 1.0));
      }
    }
  }
}

//------------------------------------------------------------------------------
double vtkRayMarchPreIntegrationTable::IntegrateSegment(const Samples& samples,
  int front,
  int back,
  double stepOverUnit,
  double result[4])
{
  if (front == back)
  {
    // Constant density: alpha = 1 - exp(-tau L / u0), colour c alpha.
    const bool opaque = samples.Opaque[front];
    const double tau = samples.Tau[front];
    const double alpha = opaque ? 1.0 : -std::expm1(-tau * stepOverUnit);
    for (int c = 0; c < 3; ++c)
    {
      result[c] = samples.Color[3 * front + c] * alpha;
    }
    result[3] = alpha;
    return opaque ? HUGE_VAL : tau * stepOverUnit;
  }
  // The segment is linear in density, so the part between densities k and m takes the
  // fraction |m - k| / |b - f| of the step: its optical depth is
  // (L / u0) |T(m) - T(k)| / (|b - f| dd). The whole segment's opacity is exact,
  // 1 - exp(-depth), or 1 when it meets an opaque entry.
  const int span = std::abs(back - front);
  const double scale = stepOverUnit / (span * samples.Step);
  const int lo = std::min<int>(front, back), hi = std::max<int>(front, back);
  const double depth = scale * (samples.T[hi] - samples.T[lo]);
  CompositeParts(samples, front, back, scale, depth, result);
  // (The last part ends on the back entry, so an opaque back entry was met there.)
  const bool anyOpaque = samples.OpaqueBefore[hi + 1] - samples.OpaqueBefore[lo] > 0;
  result[3] = anyOpaque ? 1.0 : -std::expm1(-depth);
  return anyOpaque ? HUGE_VAL : depth;
}

//------------------------------------------------------------------------------
void vtkRayMarchPreIntegrationTable::CompositeParts(const Samples& samples,
  int front,
  int back,
  double scale,
  double depth,
  double result[4])
{
  // The segment is cut into n parts of equal length on table entries, n = 8 times its
  // optical depth, plus one (at most one part a table entry), each at the
  // extinction-weighted mean colour over it, composited front to back: the absorption
  // inside the segment counts. A part of optical depth 1/8 taken at its mean colour errs by
  // about 6 % of the colour change across it. Once less than 1e-4 of the light is left
  // (below what 8 bits or the half-float table can show) the colour is complete.
  // An opaque entry on the way ends the segment with its colour.
  const int span = std::abs(back - front);
  const int dir = back > front ? 1 : -1;
  const int parts = static_cast<int>(std::min<double>(span, std::ceil(8.0 * depth) + 1.0));
  double transmittance = 1.0;
  int k = front;
  for (int part = 1; part <= parts && transmittance > 1e-4; ++part)
  {
    const int m = front + dir * static_cast<int>(std::lround(double(part) * span / parts));
    const int a = std::min(k, m), b = std::max(k, m);
    if (samples.OpaqueBefore[b + 1] - samples.OpaqueBefore[a] > 0)
    {
      // The first opaque entry from k on: what lies before it, then its colour.
      int first = k;
      while (!samples.Opaque[first])
      {
        first += dir;
      }
      AddPart(samples, k, first, scale, transmittance, result);
      for (int c = 0; c < 3; ++c)
      {
        result[c] += transmittance * samples.Color[3 * first + c];
      }
      return;
    }
    AddPart(samples, k, m, scale, transmittance, result);
    k = m;
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchPreIntegrationTable::AddPart(const Samples& samples,
  int from,
  int to,
  double scale,
  double& transmittance,
  double result[4])
{
  // alpha = 1 - exp(-scale (T_b - T_a)), C += t alpha (E_b - E_a) / (T_b - T_a), t *= 1 - alpha.
  const int a = std::min(from, to), b = std::max(from, to);
  const double optical = samples.T[b] - samples.T[a];
  if (optical > 0.0)
  {
    const double alpha = -std::expm1(-scale * optical);
    for (int c = 0; c < 3; ++c)
    {
      result[c] += transmittance * alpha * (samples.E[3 * b + c] - samples.E[3 * a + c]) / optical;
    }
    transmittance *= 1.0 - alpha;
  }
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
