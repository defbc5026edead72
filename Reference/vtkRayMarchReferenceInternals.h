/**
 * The private part of vtkRayMarchReferenceRenderer, shared by its source files (never
 * installed): the small linear-algebra helpers, the classifier, one ray's result, and
 * vtkInternals, the prepared scene.
 *
 *   vtkRayMarchReferenceRenderer.cxx  the public API, Prepare's phases, Render, TraceRay
 *   vtkRayMarchReferenceInternals.cxx the volume's copy and its empty-space blocks
 *   vtkRayMarchReferenceTrace.cxx     one ray: its interval, then one function per blend
 */
#ifndef vtkRayMarchReferenceInternals_h
#define vtkRayMarchReferenceInternals_h

#include "vtkRayMarchReferenceRenderer.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkSmartPointer.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

class vtkDataArray;

namespace raymarch_reference
{
using Vec3 = std::array<double, 3>;
using Mat4 = std::array<double, 16>; // row-major

/// Edge of the empty-space blocks, in cells.
constexpr int BlockCells = 8;

inline double Clamp01(double x)
{
  return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
}

inline double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline Mat4 FromVTK(vtkMatrix4x4* m)
{
  Mat4 out{};
  for (int i = 0; i < 16; ++i)
  {
    out[i] = m->GetElement(i / 4, i % 4);
  }
  return out;
}

inline Mat4 Multiply(const Mat4& a, const Mat4& b)
{
  Mat4 out{};
  vtkMatrix4x4::Multiply4x4(a.data(), b.data(), out.data());
  return out;
}

inline Vec3 TransformPoint(const Mat4& m, const double p[3])
{
  const double in[4] = { p[0], p[1], p[2], 1.0 };
  double out[4];
  vtkMatrix4x4::MultiplyPoint(m.data(), in, out);
  return { out[0] / out[3], out[1] / out[3], out[2] / out[3] };
}

inline bool AllFinite(const Mat4& m)
{
  return std::all_of(m.begin(), m.end(), [](double v) { return std::isfinite(v); });
}

/// Colour and opacity of a scalar, from private copies of the property's functions.
struct Classifier
{
  bool Grayscale = true;
  double Minimum = 0.0;
  double InverseWidth = 0.0; // 1 / (max - min), 0 for a constant volume
  vtkSmartPointer<vtkPiecewiseFunction> Opacity;
  vtkSmartPointer<vtkColorTransferFunction> Color;
  vtkSmartPointer<vtkPiecewiseFunction> Gray;

  void CopyFrom(const Classifier& other)
  {
    this->Grayscale = other.Grayscale;
    this->Minimum = other.Minimum;
    this->InverseWidth = other.InverseWidth;
    this->Opacity = nullptr;
    this->Color = nullptr;
    this->Gray = nullptr;
    if (other.Opacity)
    {
      this->Opacity = vtkSmartPointer<vtkPiecewiseFunction>::New();
      this->Opacity->DeepCopy(other.Opacity);
    }
    if (other.Color)
    {
      this->Color = vtkSmartPointer<vtkColorTransferFunction>::New();
      this->Color->DeepCopy(other.Color);
    }
    if (other.Gray)
    {
      this->Gray = vtkSmartPointer<vtkPiecewiseFunction>::New();
      this->Gray->DeepCopy(other.Gray);
    }
  }

  /// Opacity (per unit distance) and colour at the scalar v.
  void Classify(double v, double& alpha, double rgb[3])
  {
    if (this->Grayscale)
    {
      const double d = Clamp01((v - this->Minimum) * this->InverseWidth);
      alpha = d;
      rgb[0] = rgb[1] = rgb[2] = d;
      return;
    }
    alpha = Clamp01(this->Opacity->GetValue(v));
    this->GetColor(v, rgb);
  }

  void GetColor(double v, double rgb[3])
  {
    if (this->Grayscale)
    {
      rgb[0] = rgb[1] = rgb[2] = Clamp01((v - this->Minimum) * this->InverseWidth);
      return;
    }
    if (this->Color)
    {
      this->Color->GetColor(v, rgb);
    }
    else
    {
      rgb[0] = rgb[1] = rgb[2] = this->Gray->GetValue(v);
    }
    for (int c = 0; c < 3; ++c)
    {
      rgb[c] = Clamp01(rgb[c]);
    }
  }
};

/// What one ray gives.
struct RayResult
{
  double RGBA[4] = { 0.0, 0.0, 0.0, 0.0 };
  double Length = 0.0;
  bool Hit = false;
  Vec3 HitIndex{};
  double Samples = 0.0;
};
} // namespace raymarch_reference

//------------------------------------------------------------------------------
class vtkRayMarchReferenceRenderer::vtkInternals
{
public:
  using Vec3 = raymarch_reference::Vec3;
  using Mat4 = raymarch_reference::Mat4;
  using Classifier = raymarch_reference::Classifier;
  using RayResult = raymarch_reference::RayResult;

  vtkSmartPointer<vtkImageData> Input;
  vtkSmartPointer<vtkVolumeProperty> Property;
  vtkSmartPointer<vtkCamera> Camera;
  vtkSmartPointer<vtkMatrix4x4> VolumeMatrix;
  vtkSmartPointer<vtkPlaneCollection> Planes;

  // The volume, copied (double, 0-based index, NaN and infinities replaced).
  vtkImageData* CopiedImage = nullptr; // identity only
  vtkDataArray* CopiedArray = nullptr; // identity only
  vtkMTimeType CopiedTime = 0;
  std::vector<double> Values;
  int N[3] = { 0, 0, 0 };
  vtkIdType Stride[3] = { 0, 0, 0 };
  double Range[2] = { 0.0, 0.0 };
  // Empty-space blocks: scalar min and max over each block's points, and whether to skip it.
  int Blocks[3] = { 0, 0, 0 };
  std::vector<double> BlockMin, BlockMax;
  std::vector<unsigned char> BlockSkip;

  // The scene, prepared.
  bool Linear = true;
  double Lo[3] = { 0, 0, 0 }, Hi[3] = { 0, 0, 0 }; // the box in index space
  Mat4 IndexToWorld{}, WorldToIndex{};
  double IndexToMC[9] = {};                       // linear part, for lengths in model units
  double NormalMatrix[9] = {};                    // inverse transpose of IndexToWorld's linear part
  std::vector<std::array<double, 4>> PlanesIndex; // kept where n.q + w >= 0
  double SampleDistance = 1.0;                    // model units
  double LinearScalarSampleDistance = 0.0;        // model units; 0: the data's own scalar
  double UnitDistance = 1.0;
  int Blend = vtkVolumeMapper::COMPOSITE_BLEND;
  int IsoModel = VTK_ISOSURFACE;
  bool LinearExtinction = false;
  bool Shade = false;
  double Ambient = 0.0, Diffuse = 1.0, Specular = 0.0, SpecularPower = 1.0;
  double LightDiffuse[3] = { 1, 1, 1 }, LightSpecular[3] = { 1, 1, 1 };
  bool TwoSided = true;
  double GradientStep = 1.0;
  int Bisections = 30;
  double Cutoff = 1e-6;
  bool Skipping = true;
  bool SplitAtNodes = true;
  std::vector<double> Nodes;                  // scalars of the functions' nodes, sorted
  std::vector<double> IsoDensity;             // normalized, sorted for VTK's model
  std::vector<std::array<double, 4>> IsoRGBA; // colour and opacity at each iso value
  Classifier Master;

  // The last image, and its two vtkImageData views (made on first request after a Render()).
  int Width = 0, Height = 0;
  std::vector<float> RGBA;
  std::vector<double> Lengths;
  double SampleCount = 0.0;
  vtkSmartPointer<vtkImageData> RGBAImage, RGBImage;

  void CopyVolume(vtkImageData* image, vtkDataArray* scalars);
  void BuildSkipFlags();

  double Density(double v) const { return (v - this->Range[0]) * this->Master.InverseWidth; }

  /// Scalar at a point of index space: trilinear (or nearest), clamped to the grid.
  double Sample(const Vec3& q) const
  {
    int i[3];
    double f[3];
    vtkIdType s[3];
    for (int a = 0; a < 3; ++a)
    {
      const double c = std::min(std::max(q[a], 0.0), this->N[a] - 1.0);
      if (this->N[a] == 1)
      {
        i[a] = 0;
        f[a] = 0.0;
        s[a] = 0;
      }
      else if (this->Linear)
      {
        int ii = static_cast<int>(c);
        ii = std::min(ii, this->N[a] - 2);
        i[a] = ii;
        f[a] = c - ii;
        s[a] = this->Stride[a];
      }
      else
      {
        i[a] = std::min(static_cast<int>(std::floor(c + 0.5)), this->N[a] - 1);
        f[a] = 0.0;
        s[a] = 0;
      }
    }
    const double* p = this->Values.data() + i[0] * this->Stride[0] + i[1] * this->Stride[1] +
      i[2] * this->Stride[2];
    if (!this->Linear)
    {
      return p[0];
    }
    auto lerp = [](double a, double b, double t) { return a + t * (b - a); };
    const double c00 = lerp(p[0], p[s[0]], f[0]);
    const double c10 = lerp(p[s[1]], p[s[1] + s[0]], f[0]);
    const double c01 = lerp(p[s[2]], p[s[2] + s[0]], f[0]);
    const double c11 = lerp(p[s[2] + s[1]], p[s[2] + s[1] + s[0]], f[0]);
    return lerp(lerp(c00, c10, f[1]), lerp(c01, c11, f[1]), f[2]);
  }

  /// Block index of a point, and the distance t (along q(t) = qa + t u) where q leaves it.
  vtkIdType BlockOf(const Vec3& q) const
  {
    vtkIdType b[3];
    for (int a = 0; a < 3; ++a)
    {
      const int cells = std::max(this->N[a] - 1, 1);
      const double c = std::min(std::max(q[a], 0.0), static_cast<double>(cells - 1));
      b[a] = static_cast<int>(c) / raymarch_reference::BlockCells;
    }
    return b[0] + this->Blocks[0] * (b[1] + this->Blocks[1] * b[2]);
  }

  double BlockExit(const Vec3& q, const Vec3& qa, const Vec3& u) const
  {
    double t = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a)
    {
      if (u[a] == 0.0)
      {
        continue;
      }
      double lo = this->Lo[a], hi = this->Hi[a];
      if (this->N[a] > 1)
      {
        const int cells = this->N[a] - 1;
        const double c = std::min(std::max(q[a], 0.0), static_cast<double>(cells - 1));
        const int b = static_cast<int>(c) / raymarch_reference::BlockCells;
        lo = b * raymarch_reference::BlockCells;
        hi = std::min((b + 1) * raymarch_reference::BlockCells, cells);
      }
      t = std::min(t, ((u[a] > 0.0 ? hi : lo) - qa[a]) / u[a]);
    }
    return t;
  }

  /// Gradient of the normalized density, world coordinates, by central differences.
  Vec3 Gradient(const Vec3& q, double& samples) const
  {
    Vec3 g{};
    for (int a = 0; a < 3; ++a)
    {
      Vec3 qp = q, qm = q;
      qp[a] += this->GradientStep;
      qm[a] -= this->GradientStep;
      g[a] = (this->Sample(qp) - this->Sample(qm)) * this->Master.InverseWidth /
        (2.0 * this->GradientStep);
    }
    samples += 6;
    const double* m = this->NormalMatrix;
    return { m[0] * g[0] + m[1] * g[1] + m[2] * g[2],
      m[3] * g[0] + m[4] * g[1] + m[5] * g[2],
      m[6] * g[0] + m[7] * g[1] + m[8] * g[2] };
  }

  /// The unit normal facing away from the density's increase, or 0 where it vanishes.
  static Vec3 Normal(const Vec3& gradient)
  {
    const double len = std::sqrt(raymarch_reference::Dot(gradient, gradient));
    if (!(len > 1e-20) || !std::isfinite(len))
    {
      return { 0.0, 0.0, 0.0 };
    }
    return { -gradient[0] / len, -gradient[1] / len, -gradient[2] / len };
  }

  /// VTK 9.1's headlight Phong: L = V = H.
  void ShadeVTK(const double color[3], const Vec3& normal, const Vec3& light, double out[3]) const
  {
    double nDotL = raymarch_reference::Dot(normal, light);
    if (this->TwoSided)
    {
      nDotL = std::abs(nDotL);
    }
    const double spec = std::pow(std::max(nDotL, 0.0), this->SpecularPower) * this->Specular;
    for (int c = 0; c < 3; ++c)
    {
      const double diffuse =
        nDotL > 0.0 ? nDotL * this->Diffuse * this->LightDiffuse[c] * color[c] : 0.0;
      out[c] = raymarch_reference::Clamp01(
        this->Ambient * color[c] + diffuse + spec * this->LightSpecular[c]);
    }
  }

  /// Opacity of a segment of length h for the opacity alpha per unit distance.
  double SegmentOpacity(double alpha, double h) const
  {
    if (alpha <= 0.0)
    {
      return 0.0;
    }
    if (this->LinearExtinction)
    {
      return -std::expm1(-alpha * h / this->UnitDistance);
    }
    if (alpha >= 1.0)
    {
      return 1.0;
    }
    return -std::expm1(h / this->UnitDistance * std::log1p(-alpha));
  }

  /// One ray's march through this scene (vtkRayMarchReferenceTrace.cxx).
  class RayTracer;

  /**
   * Trace the ray from p0 to p1 (world coordinates) with the headlight at `eye`, classifying
   * with `cls` (a thread's own copy of Master): vtkRayMarchReferenceTrace.cxx.
   */
  void Trace(const double p0[3],
    const double p1[3],
    const double eye[3],
    Classifier& cls,
    RayResult& out) const;
};

#endif
