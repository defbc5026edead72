#include "vtkRayMarchReferenceRenderer.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVolumeMapper.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

vtkStandardNewMacro(vtkRayMarchReferenceRenderer);

namespace
{
using Vec3 = std::array<double, 3>;
using Mat4 = std::array<double, 16>; // row-major

/// Edge of the empty-space blocks, in cells.
constexpr int BlockCells = 8;

double Clamp01(double x)
{
  return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
}

double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Mat4 FromVTK(vtkMatrix4x4* m)
{
  Mat4 out{};
  for (int i = 0; i < 16; ++i)
  {
    out[i] = m->GetElement(i / 4, i % 4);
  }
  return out;
}

Mat4 Multiply(const Mat4& a, const Mat4& b)
{
  Mat4 out{};
  vtkMatrix4x4::Multiply4x4(a.data(), b.data(), out.data());
  return out;
}

Vec3 TransformPoint(const Mat4& m, const double p[3])
{
  const double in[4] = { p[0], p[1], p[2], 1.0 };
  double out[4];
  vtkMatrix4x4::MultiplyPoint(m.data(), in, out);
  return { out[0] / out[3], out[1] / out[3], out[2] / out[3] };
}

bool AllFinite(const Mat4& m)
{
  return std::all_of(m.begin(), m.end(), [](double v) { return std::isfinite(v); });
}

/**
 * True when `f` is zero everywhere on [a, b]. Conservative (exact for VTK's interpolation,
 * whose value between two nodes lies between the two nodes' values): every node in [a, b]
 * and both nodes of every span that meets [a, b] must be zero, and so must the clamped
 * end values where [a, b] reaches beyond the nodes.
 */
bool IsZeroOver(vtkPiecewiseFunction* f, double a, double b)
{
  const int n = f->GetSize();
  if (n == 0)
  {
    return true;
  }
  double node[4];
  std::vector<double> x(n), y(n);
  for (int i = 0; i < n; ++i)
  {
    f->GetNodeValue(i, node);
    x[i] = node[0];
    y[i] = node[1];
  }
  const bool clamping = f->GetClamping() != 0;
  if (a < x[0] && clamping && y[0] != 0.0)
  {
    return false;
  }
  if (b > x[n - 1] && clamping && y[n - 1] != 0.0)
  {
    return false;
  }
  for (int i = 0; i < n; ++i)
  {
    if (x[i] >= a && x[i] <= b && y[i] != 0.0)
    {
      return false;
    }
    if (i + 1 < n && std::max(x[i], a) <= std::min(x[i + 1], b) && (y[i] != 0.0 || y[i + 1] != 0.0))
    {
      return false;
    }
  }
  return true;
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
}

//------------------------------------------------------------------------------
class vtkRayMarchReferenceRenderer::vtkInternals
{
public:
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
  double Step = 1.0;                              // model units
  double LinearScalarStep = 0.0;                  // model units; 0: the data's own scalar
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
      b[a] = static_cast<int>(c) / BlockCells;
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
        const int b = static_cast<int>(c) / BlockCells;
        lo = b * BlockCells;
        hi = std::min((b + 1) * BlockCells, cells);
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
    const double len = std::sqrt(Dot(gradient, gradient));
    if (!(len > 1e-20) || !std::isfinite(len))
    {
      return { 0.0, 0.0, 0.0 };
    }
    return { -gradient[0] / len, -gradient[1] / len, -gradient[2] / len };
  }

  /// VTK 9.1's headlight Phong: L = V = H.
  void ShadeVTK(const double color[3], const Vec3& normal, const Vec3& light, double out[3]) const
  {
    double nDotL = Dot(normal, light);
    if (this->TwoSided)
    {
      nDotL = std::abs(nDotL);
    }
    const double spec = std::pow(std::max(nDotL, 0.0), this->SpecularPower) * this->Specular;
    for (int c = 0; c < 3; ++c)
    {
      const double diffuse =
        nDotL > 0.0 ? nDotL * this->Diffuse * this->LightDiffuse[c] * color[c] : 0.0;
      out[c] = Clamp01(this->Ambient * color[c] + diffuse + spec * this->LightSpecular[c]);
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

  void Trace(const double p0[3],
    const double p1[3],
    const double eye[3],
    Classifier& cls,
    RayResult& out) const;
};

//------------------------------------------------------------------------------
void vtkRayMarchReferenceRenderer::vtkInternals::CopyVolume(vtkImageData* image,
  vtkDataArray* scalars)
{
  image->GetDimensions(this->N);
  this->Stride[0] = 1;
  this->Stride[1] = this->N[0];
  this->Stride[2] = static_cast<vtkIdType>(this->N[0]) * this->N[1];
  scalars->GetFiniteRange(this->Range, 0);
  if (!(this->Range[0] <= this->Range[1]))
  {
    this->Range[0] = this->Range[1] = 0.0;
  }
  const vtkIdType count = static_cast<vtkIdType>(this->N[0]) * this->N[1] * this->N[2];
  this->Values.resize(count);
  const double lo = this->Range[0], hi = this->Range[1];
  vtkSMPTools::For(0,
    count,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double v = scalars->GetComponent(i, 0);
        this->Values[i] = std::isnan(v) ? lo : std::min(std::max(v, lo), hi);
      }
    });

  // Min and max over each block's points (a block of 8^3 cells holds 9^3 points).
  for (int a = 0; a < 3; ++a)
  {
    this->Blocks[a] = (std::max(this->N[a] - 1, 1) + BlockCells - 1) / BlockCells;
  }
  const vtkIdType blocks =
    static_cast<vtkIdType>(this->Blocks[0]) * this->Blocks[1] * this->Blocks[2];
  this->BlockMin.assign(blocks, 0.0);
  this->BlockMax.assign(blocks, 0.0);
  vtkSMPTools::For(0,
    blocks,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType b = begin; b < end; ++b)
      {
        const int bx = static_cast<int>(b % this->Blocks[0]);
        const int by = static_cast<int>((b / this->Blocks[0]) % this->Blocks[1]);
        const int bz =
          static_cast<int>(b / (static_cast<vtkIdType>(this->Blocks[0]) * this->Blocks[1]));
        const int b3[3] = { bx, by, bz };
        int first[3], last[3];
        for (int a = 0; a < 3; ++a)
        {
          first[a] = b3[a] * BlockCells;
          last[a] = std::min((b3[a] + 1) * BlockCells, this->N[a] - 1);
        }
        double mn = std::numeric_limits<double>::infinity();
        double mx = -mn;
        for (int k = first[2]; k <= last[2]; ++k)
        {
          for (int j = first[1]; j <= last[1]; ++j)
          {
            const double* row = this->Values.data() + k * this->Stride[2] + j * this->Stride[1];
            for (int i = first[0]; i <= last[0]; ++i)
            {
              mn = std::min(mn, row[i]);
              mx = std::max(mx, row[i]);
            }
          }
        }
        this->BlockMin[b] = mn;
        this->BlockMax[b] = mx;
      }
    });
}

//------------------------------------------------------------------------------
void vtkRayMarchReferenceRenderer::vtkInternals::BuildSkipFlags()
{
  const size_t blocks = this->BlockMin.size();
  this->BlockSkip.assign(blocks, 0);
  if (!this->Skipping)
  {
    return;
  }
  // Margins so that rounding in the interpolation cannot leave a block's [min, max].
  const double width = this->Range[1] - this->Range[0];
  for (size_t b = 0; b < blocks; ++b)
  {
    const double eps =
      1e-9 * width + 1e-12 * std::max(std::abs(this->BlockMin[b]), std::abs(this->BlockMax[b]));
    const double vmin = this->BlockMin[b] - eps, vmax = this->BlockMax[b] + eps;
    const double dmin = this->Density(this->BlockMin[b]) - 1e-9;
    const double dmax = this->Density(this->BlockMax[b]) + 1e-9;
    bool transparent;
    if (this->Master.Grayscale)
    {
      transparent = this->Master.InverseWidth == 0.0 || this->BlockMax[b] <= this->Range[0];
    }
    else
    {
      transparent = IsZeroOver(this->Master.Opacity, vmin, vmax);
    }
    bool skip = false;
    if (this->Blend == vtkVolumeMapper::COMPOSITE_BLEND)
    {
      skip = transparent;
    }
    else if (this->IsoModel == LAB_ISOSURFACE)
    {
      skip = transparent && dmax < this->IsoDensity[0];
    }
    else
    {
      skip = std::none_of(this->IsoDensity.begin(),
        this->IsoDensity.end(),
        [&](double s) { return s >= dmin && s <= dmax; });
    }
    this->BlockSkip[b] = skip ? 1 : 0;
  }
}

//------------------------------------------------------------------------------
void vtkRayMarchReferenceRenderer::vtkInternals::Trace(const double p0[3],
  const double p1[3],
  const double eye[3],
  Classifier& cls,
  RayResult& out) const
{
  out = RayResult();
  const Vec3 q0 = TransformPoint(this->WorldToIndex, p0);
  const Vec3 q1 = TransformPoint(this->WorldToIndex, p1);
  const Vec3 dq{ q1[0] - q0[0], q1[1] - q0[1], q1[2] - q0[2] };

  // The part of [0, 1] inside the box (slab test) and on the kept side of every plane.
  double s0 = 0.0, s1 = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    if (dq[a] == 0.0)
    {
      if (q0[a] < this->Lo[a] || q0[a] > this->Hi[a])
      {
        return;
      }
      continue;
    }
    double ta = (this->Lo[a] - q0[a]) / dq[a];
    double tb = (this->Hi[a] - q0[a]) / dq[a];
    if (ta > tb)
    {
      std::swap(ta, tb);
    }
    s0 = std::max(s0, ta);
    s1 = std::min(s1, tb);
  }
  for (const auto& plane : this->PlanesIndex)
  {
    const double value = plane[0] * q0[0] + plane[1] * q0[1] + plane[2] * q0[2] + plane[3];
    const double rate = plane[0] * dq[0] + plane[1] * dq[1] + plane[2] * dq[2];
    if (rate > 0.0)
    {
      s0 = std::max(s0, -value / rate);
    }
    else if (rate < 0.0)
    {
      s1 = std::min(s1, -value / rate);
    }
    else if (value < 0.0)
    {
      return;
    }
  }
  if (!(s1 > s0))
  {
    return;
  }
  const double* m = this->IndexToMC;
  const Vec3 dMC{ m[0] * dq[0] + m[1] * dq[1] + m[2] * dq[2],
    m[3] * dq[0] + m[4] * dq[1] + m[5] * dq[2],
    m[6] * dq[0] + m[7] * dq[1] + m[8] * dq[2] };
  const double segmentMC = std::sqrt(Dot(dMC, dMC));
  if (!(segmentMC > 0.0) || !std::isfinite(segmentMC))
  {
    return;
  }
  const double length = (s1 - s0) * segmentMC;
  out.Length = length;
  // q(t) = qa + t u, t in model units from the entry point.
  const Vec3 qa{ q0[0] + s0 * dq[0], q0[1] + s0 * dq[1], q0[2] + s0 * dq[2] };
  const Vec3 u{ dq[0] / segmentMC, dq[1] / segmentMC, dq[2] / segmentMC };
  auto at = [&](double t) { return Vec3{ qa[0] + t * u[0], qa[1] + t * u[1], qa[2] + t * u[2] }; };
  const double segments = std::max(1.0, std::ceil(length / this->Step - 1e-9));
  const std::int64_t n = static_cast<std::int64_t>(segments);
  const double h = length / segments;

  // The headlight, once per ray: from the entry point to the eye (VTK's L = V = H).
  Vec3 light{};
  {
    const double qaArray[3] = { qa[0], qa[1], qa[2] };
    const Vec3 entry = TransformPoint(this->IndexToWorld, qaArray);
    light = { eye[0] - entry[0], eye[1] - entry[1], eye[2] - entry[2] };
    double len = std::sqrt(Dot(light, light));
    if (!(len > 0.0))
    {
      light = { p0[0] - p1[0], p0[1] - p1[1], p0[2] - p1[2] };
      len = std::sqrt(Dot(light, light));
    }
    for (double& c : light)
    {
      c /= len;
    }
  }

  double T = 1.0;
  double C[3] = { 0.0, 0.0, 0.0 };
  double samples = 0.0;
  const bool shadeComposite = this->Shade;

  // The scalar at t. With LinearScalarStep L (composite blend), the straight line between
  // the data's values at the multiples of L from the entry (the last at the ray's end): what
  // pre-integration assumes of a segment between two samples L apart.
  const double linearStep =
    this->Blend == vtkVolumeMapper::COMPOSITE_BLEND ? this->LinearScalarStep : 0.0;
  // Block flags bound the data, not that line between two blocks' samples.
  const bool skipping = this->Skipping && !(linearStep > 0.0);
  double lineT0 = 0.0, lineT1 = -1.0, lineV0 = 0.0, lineV1 = 0.0;
  auto scalarAt = [&](double t)
  {
    if (!(linearStep > 0.0))
    {
      return this->Sample(at(t));
    }
    if (!(t >= lineT0 && t < lineT1))
    {
      lineT0 = std::floor(t / linearStep) * linearStep;
      lineT1 = std::min(lineT0 + linearStep, length);
      lineV0 = this->Sample(at(lineT0));
      lineV1 = this->Sample(at(lineT1));
      samples += 2;
    }
    return lineT1 > lineT0 ? lineV0 + (lineV1 - lineV0) * (t - lineT0) / (lineT1 - lineT0) : lineV0;
  };

  // Composite one segment of length hs around t = tm (opacity per unit distance a).
  double lastV = std::numeric_limits<double>::quiet_NaN();
  double lastAlpha = 0.0, lastRGB[3] = { 0, 0, 0 }, lastOpacity = 0.0, lastH = -1.0;
  auto composite = [&](double tm, double hs)
  {
    const Vec3 qm = at(tm);
    const double v = scalarAt(tm);
    samples += 1;
    if (!(v == lastV))
    {
      cls.Classify(v, lastAlpha, lastRGB);
      lastV = v;
      lastH = -1.0;
    }
    if (lastAlpha <= 0.0)
    {
      return;
    }
    if (hs != lastH)
    {
      lastOpacity = this->SegmentOpacity(lastAlpha, hs);
      lastH = hs;
    }
    double rgb[3] = { lastRGB[0], lastRGB[1], lastRGB[2] };
    if (shadeComposite)
    {
      this->ShadeVTK(lastRGB, Normal(this->Gradient(qm, samples)), light, rgb);
    }
    const double w = T * lastOpacity;
    C[0] += w * rgb[0];
    C[1] += w * rgb[1];
    C[2] += w * rgb[2];
    T -= w;
  };

  // The t in [ta, tb] where the density crosses s; `aboveA`: whether f(ta) >= s.
  auto bisect = [&](double ta, double tb, double s, bool aboveA)
  {
    for (int i = 0; i < this->Bisections; ++i)
    {
      const double tm = 0.5 * (ta + tb);
      const bool above = this->Density(this->Sample(at(tm))) >= s;
      samples += 1;
      (above == aboveA ? ta : tb) = tm;
    }
    return 0.5 * (ta + tb);
  };

  // Skip, from the end point t = k h in a block that cannot contribute, to the last end
  // point still in it; returns the new k (k itself when nothing is skipped).
  auto skipEndPoints = [&](std::int64_t k) -> std::int64_t
  {
    if (!skipping)
    {
      return k;
    }
    const Vec3 q = at(k * h);
    if (!this->BlockSkip[this->BlockOf(q)])
    {
      return k;
    }
    const double tExit = this->BlockExit(q, qa, u);
    const double j = std::floor(tExit / h);
    return j > static_cast<double>(k) ? std::min(static_cast<std::int64_t>(j), n) : k;
  };

  // Composite [ta, tb] (scalars va, vb at its ends): where the scalar crosses a node of the
  // transfer functions inside the segment, the crossing is found by bisection and each piece
  // composited on its own, so that a step or a kink of the functions falls on a piece's end
  // (second order even for step-like functions) instead of inside a midpoint's segment.
  const bool split = this->SplitAtNodes && !this->Nodes.empty();
  // A node strictly inside [lo, hi]?
  auto nodeBetween = [&](double lo, double hi)
  {
    auto first = std::upper_bound(this->Nodes.begin(), this->Nodes.end(), lo);
    return first != this->Nodes.end() && *first < hi;
  };
  // Cut [ta, tb] where the scalar (va, vb at the ends) crosses the nodes between va and vb,
  // each crossing found by bisection, and composite the pieces.
  auto compositeCut = [&](double ta, double tb, double va, double vb)
  {
    const double lo = std::min(va, vb), hi = std::max(va, vb);
    auto first = std::upper_bound(this->Nodes.begin(), this->Nodes.end(), lo);
    auto last = std::lower_bound(first, this->Nodes.end(), hi);
    const bool rising = vb > va;
    const std::ptrdiff_t count = last - first;
    double start = ta;
    for (std::ptrdiff_t i = 0; i < count; ++i)
    {
      const double x = rising ? *(first + i) : *(last - 1 - i);
      double a = start, b = tb;
      for (int it = 0; it < this->Bisections; ++it)
      {
        const double m = 0.5 * (a + b);
        const double v = scalarAt(m);
        samples += 1;
        ((v < x) == rising ? a : b) = m;
      }
      const double cut = 0.5 * (a + b);
      if (cut > start)
      {
        composite(0.5 * (start + cut), cut - start);
        start = cut;
      }
    }
    if (tb > start)
    {
      composite(0.5 * (start + tb), tb - start);
    }
  };
  // A segment whose ends or midpoint show a node of the functions in its scalar range is
  // halved (down to 1/2^SplitDepth of it) so that a thin band of the functions that the
  // scalar enters and leaves within the segment is not missed; the pieces are then cut at
  // the crossings. Segments without a node in range are composited as they are.
  constexpr int SplitDepth = 5;
  auto compositeSegment = [&](double ta, double tb, double va, double vb)
  {
    auto recurse = [&](auto& self, double a, double b, double fa, double fb, int depth) -> void
    {
      const double m = 0.5 * (a + b);
      const double fm = scalarAt(m);
      samples += 1;
      const double lo = std::min({ fa, fm, fb }), hi = std::max({ fa, fm, fb });
      if (!nodeBetween(lo, hi))
      {
        composite(m, b - a);
        return;
      }
      if (depth < SplitDepth)
      {
        self(self, a, m, fa, fm, depth + 1);
        self(self, m, b, fm, fb, depth + 1);
        return;
      }
      compositeCut(a, m, fa, fm);
      compositeCut(m, b, fm, fb);
    };
    recurse(recurse, ta, tb, va, vb, 0);
  };

  if (this->Blend == vtkVolumeMapper::COMPOSITE_BLEND)
  {
    double va = std::numeric_limits<double>::quiet_NaN(); // the scalar at k h, when known
    for (std::int64_t k = 0; k < n;)
    {
      const Vec3 qm = at((k + 0.5) * h);
      if (skipping && this->BlockSkip[this->BlockOf(qm)])
      {
        // Every midpoint up to where the ray leaves this block contributes nothing.
        const double j = std::floor(this->BlockExit(qm, qa, u) / h - 0.5);
        if (j >= static_cast<double>(k))
        {
          k = std::min(static_cast<std::int64_t>(j), n - 1) + 1;
          va = std::numeric_limits<double>::quiet_NaN();
          continue;
        }
      }
      if (split)
      {
        if (std::isnan(va))
        {
          va = scalarAt(k * h);
          samples += 1;
        }
        const double vb = scalarAt((k + 1) * h);
        samples += 1;
        compositeSegment(k * h, (k + 1) * h, va, vb);
        va = vb;
      }
      else
      {
        composite((k + 0.5) * h, h);
      }
      if (T < this->Cutoff)
      {
        break;
      }
      ++k;
    }
  }
  else if (this->IsoModel == LAB_ISOSURFACE)
  {
    const double threshold = this->IsoDensity[0];
    double tHit = -1.0;
    std::int64_t k = 0;
    double va = this->Sample(qa);
    if (this->Density(va) >= threshold)
    {
      tHit = 0.0;
    }
    samples += 1;
    while (tHit < 0.0 && k < n && T >= this->Cutoff)
    {
      const std::int64_t skipped = skipEndPoints(k);
      if (skipped != k)
      {
        k = skipped;
        va = this->Sample(at(k * h));
        samples += 1;
        continue;
      }
      const double ta = k * h, tb = (k + 1) * h;
      samples += 1;
      const double vb = this->Sample(at(tb));
      if (this->Density(vb) >= threshold)
      {
        tHit = bisect(ta, tb, threshold, false);
        if (tHit > ta)
        {
          if (split)
          {
            const double vHit = this->Sample(at(tHit));
            samples += 1;
            compositeSegment(ta, tHit, va, vHit);
          }
          else
          {
            composite(0.5 * (ta + tHit), tHit - ta);
          }
        }
        break;
      }
      if (split)
      {
        compositeSegment(ta, tb, va, vb);
      }
      else
      {
        composite((k + 0.5) * h, h);
      }
      va = vb;
      ++k;
    }
    if (tHit >= 0.0)
    {
      const Vec3 q = at(tHit);
      out.Hit = true;
      out.HitIndex = q;
      double surface[3] = { 1.0, 1.0, 1.0 };
      if (!cls.Grayscale)
      {
        cls.GetColor(this->Range[0] + threshold * (this->Range[1] - this->Range[0]), surface);
      }
      const Vec3 normal = Normal(this->Gradient(q, samples));
      const double nDotL = Dot(normal, normal) > 0.0 ? std::max(Dot(normal, light), 0.0) : 1.0;
      for (int c = 0; c < 3; ++c)
      {
        C[c] += T * surface[c] * nDotL;
      }
      T = 0.0;
    }
  }
  else
  {
    // VTK's model: every crossing composites the iso value's colour and opacity.
    const std::vector<double>& iso = this->IsoDensity;
    double fa = this->Density(this->Sample(qa));
    samples += 1;
    for (std::int64_t k = 0; k < n && T >= this->Cutoff;)
    {
      const std::int64_t skipped = skipEndPoints(k);
      if (skipped != k)
      {
        k = skipped;
        fa = this->Density(this->Sample(at(k * h)));
        samples += 1;
        continue;
      }
      const double ta = k * h, tb = (k + 1) * h;
      const double fb = this->Density(this->Sample(at(tb)));
      samples += 1;
      if (fb != fa)
      {
        const bool rising = fb > fa;
        const int count = static_cast<int>(iso.size());
        for (int c = 0; c < count && T >= this->Cutoff; ++c)
        {
          const int j = rising ? c : count - 1 - c;
          const double s = iso[j];
          const bool aboveA = fa >= s;
          if (aboveA == (fb >= s))
          {
            continue;
          }
          const double t = bisect(ta, tb, s, aboveA);
          const Vec3 q = at(t);
          if (!out.Hit)
          {
            out.Hit = true;
            out.HitIndex = q;
          }
          const double* src = this->IsoRGBA[j].data();
          double rgb[3] = { src[0], src[1], src[2] };
          if (this->Shade)
          {
            this->ShadeVTK(src, Normal(this->Gradient(q, samples)), light, rgb);
          }
          const double w = T * src[3];
          C[0] += w * rgb[0];
          C[1] += w * rgb[1];
          C[2] += w * rgb[2];
          T -= w;
        }
      }
      fa = fb;
      ++k;
    }
  }
  out.RGBA[0] = C[0];
  out.RGBA[1] = C[1];
  out.RGBA[2] = C[2];
  out.RGBA[3] = 1.0 - T;
  out.Samples = samples;
}

//------------------------------------------------------------------------------
vtkRayMarchReferenceRenderer::vtkRayMarchReferenceRenderer()
  : Internals(new vtkInternals)
{
}

//------------------------------------------------------------------------------
vtkRayMarchReferenceRenderer::~vtkRayMarchReferenceRenderer() = default;

//------------------------------------------------------------------------------
void vtkRayMarchReferenceRenderer::SetInputData(vtkImageData* image)
{
  if (this->Internals->Input != image)
  {
    this->Internals->Input = image;
    this->Modified();
  }
}

vtkImageData* vtkRayMarchReferenceRenderer::GetInput() const
{
  return this->Internals->Input;
}

void vtkRayMarchReferenceRenderer::SetProperty(vtkVolumeProperty* property)
{
  if (this->Internals->Property != property)
  {
    this->Internals->Property = property;
    this->Modified();
  }
}

vtkVolumeProperty* vtkRayMarchReferenceRenderer::GetProperty() const
{
  return this->Internals->Property;
}

void vtkRayMarchReferenceRenderer::SetCamera(vtkCamera* camera)
{
  if (this->Internals->Camera != camera)
  {
    this->Internals->Camera = camera;
    this->Modified();
  }
}

vtkCamera* vtkRayMarchReferenceRenderer::GetCamera() const
{
  return this->Internals->Camera;
}

void vtkRayMarchReferenceRenderer::SetVolumeMatrix(vtkMatrix4x4* matrix)
{
  if (!matrix)
  {
    this->Internals->VolumeMatrix = nullptr;
  }
  else
  {
    this->Internals->VolumeMatrix = vtkSmartPointer<vtkMatrix4x4>::New();
    this->Internals->VolumeMatrix->DeepCopy(matrix);
  }
  this->Modified();
}

vtkMatrix4x4* vtkRayMarchReferenceRenderer::GetVolumeMatrix() const
{
  return this->Internals->VolumeMatrix;
}

void vtkRayMarchReferenceRenderer::SetClippingPlanes(vtkPlaneCollection* planes)
{
  if (this->Internals->Planes != planes)
  {
    this->Internals->Planes = planes;
    this->Modified();
  }
}

vtkPlaneCollection* vtkRayMarchReferenceRenderer::GetClippingPlanes() const
{
  return this->Internals->Planes;
}

const std::vector<float>& vtkRayMarchReferenceRenderer::GetRGBA() const
{
  return this->Internals->RGBA;
}

const std::vector<double>& vtkRayMarchReferenceRenderer::GetRayLengths() const
{
  return this->Internals->Lengths;
}

double vtkRayMarchReferenceRenderer::GetNumberOfSamples() const
{
  return this->Internals->SampleCount;
}

//------------------------------------------------------------------------------
bool vtkRayMarchReferenceRenderer::Prepare(bool needCamera)
{
  vtkInternals& in = *this->Internals;
  vtkImageData* image = in.Input;
  if (!image)
  {
    vtkErrorMacro("no input: call SetInputData with a vtkImageData");
    return false;
  }
  int dims[3];
  image->GetDimensions(dims);
  if (image->GetNumberOfPoints() < 1 || dims[0] < 1 || dims[1] < 1 || dims[2] < 1)
  {
    vtkErrorMacro("the input image is empty");
    return false;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    if (image->GetCellData()->GetScalars())
    {
      vtkErrorMacro("cell scalars are not supported; use point scalars");
    }
    else
    {
      vtkErrorMacro("the input has no point scalars to render");
    }
    return false;
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    vtkErrorMacro("the scalars have " << scalars->GetNumberOfComponents()
                                      << " components; only 1-component data is supported");
    return false;
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    vtkErrorMacro("the scalars have " << scalars->GetNumberOfTuples() << " tuples for "
                                      << image->GetNumberOfPoints() << " points");
    return false;
  }
  const bool iso = this->BlendMode == vtkVolumeMapper::ISOSURFACE_BLEND;
  if (this->BlendMode != vtkVolumeMapper::COMPOSITE_BLEND && !iso)
  {
    vtkErrorMacro(
      "blend mode " << this->BlendMode << " is not supported (composite and isosurface are)");
    return false;
  }
  vtkVolumeProperty* property = in.Property;
  if (!property && (this->Classification == TRANSFER_FUNCTION || iso))
  {
    vtkErrorMacro("no volume property: call SetProperty (needed for transfer functions and "
                  "isosurfaces)");
    return false;
  }
  if (needCamera && !in.Camera)
  {
    vtkErrorMacro("no camera: call SetCamera");
    return false;
  }
  if (this->ImageSize[0] < 1 || this->ImageSize[1] < 1)
  {
    vtkErrorMacro("bad image size " << this->ImageSize[0] << " x " << this->ImageSize[1]);
    return false;
  }
  std::vector<double> isoValues;
  if (iso)
  {
    vtkContourValues* values = property->GetIsoSurfaceValues();
    const int count = values ? values->GetNumberOfContours() : 0;
    if (count == 0)
    {
      vtkErrorMacro("isosurface blend needs iso values: "
                    "vtkVolumeProperty::GetIsoSurfaceValues()->SetValue(0, value)");
      return false;
    }
    for (int i = 0; i < count; ++i)
    {
      isoValues.push_back(values->GetValue(i));
    }
    if (this->IsoSurfaceModel == LAB_ISOSURFACE)
    {
      isoValues.resize(1); // the lab's one threshold: the first value as given
    }
    else
    {
      std::sort(isoValues.begin(), isoValues.end());
    }
  }

  // Matrices: 0-based index -> model (origin, spacing, direction) -> world (volume matrix).
  int extent[6];
  image->GetExtent(extent);
  Mat4 shift{};
  for (int a = 0; a < 4; ++a)
  {
    shift[5 * a] = 1.0;
  }
  for (int a = 0; a < 3; ++a)
  {
    shift[4 * a + 3] = extent[2 * a];
  }
  const Mat4 indexToMC = Multiply(FromVTK(image->GetIndexToPhysicalMatrix()), shift);
  Mat4 modelToWorld{};
  if (in.VolumeMatrix)
  {
    modelToWorld = FromVTK(in.VolumeMatrix);
  }
  else
  {
    for (int a = 0; a < 4; ++a)
    {
      modelToWorld[5 * a] = 1.0;
    }
  }
  in.IndexToWorld = Multiply(modelToWorld, indexToMC);
  if (!AllFinite(in.IndexToWorld) ||
    std::abs(vtkMatrix4x4::Determinant(in.IndexToWorld.data())) < 1e-300)
  {
    vtkErrorMacro("the image's spacing or direction, or the volume matrix, is degenerate");
    return false;
  }
  vtkMatrix4x4::Invert(in.IndexToWorld.data(), in.WorldToIndex.data());
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      in.IndexToMC[3 * r + c] = indexToMC[4 * r + c];
    }
  }
  {
    double linear[3][3], inverse[3][3];
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        linear[r][c] = in.IndexToWorld[4 * r + c];
      }
    }
    vtkMath::Invert3x3(linear, inverse);
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        in.NormalMatrix[3 * r + c] = inverse[c][r]; // transpose
      }
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    in.Lo[a] = dims[a] > 1 ? 0.0 : -0.5;
    in.Hi[a] = dims[a] > 1 ? dims[a] - 1.0 : 0.5;
  }

  // The volume, copied again only when it changed.
  const vtkMTimeType dataTime = std::max(image->GetMTime(), scalars->GetMTime());
  if (in.CopiedImage != image || in.CopiedArray != scalars || in.CopiedTime != dataTime ||
    in.N[0] != dims[0] || in.N[1] != dims[1] || in.N[2] != dims[2])
  {
    in.CopyVolume(image, scalars);
    in.CopiedImage = image;
    in.CopiedArray = scalars;
    in.CopiedTime = dataTime;
  }

  // Classification.
  Classifier& cls = in.Master;
  cls.Grayscale = this->Classification == GRAYSCALE;
  cls.Minimum = in.Range[0];
  cls.InverseWidth = in.Range[1] > in.Range[0] ? 1.0 / (in.Range[1] - in.Range[0]) : 0.0;
  cls.Opacity = nullptr;
  cls.Color = nullptr;
  cls.Gray = nullptr;
  if (!cls.Grayscale)
  {
    cls.Opacity = property->GetScalarOpacity(0);
    if (property->GetColorChannels(0) == 1)
    {
      cls.Gray = property->GetGrayTransferFunction(0);
    }
    else
    {
      cls.Color = property->GetRGBTransferFunction(0);
    }
  }
  // The scalars where the functions have nodes (steps and kinks lie there).
  in.SplitAtNodes = this->SplitAtTransferFunctionNodes != 0;
  in.Nodes.clear();
  if (!cls.Grayscale)
  {
    double node[6];
    for (int i = 0; i < cls.Opacity->GetSize(); ++i)
    {
      cls.Opacity->GetNodeValue(i, node);
      in.Nodes.push_back(node[0]);
    }
    if (cls.Color)
    {
      for (int i = 0; i < cls.Color->GetSize(); ++i)
      {
        cls.Color->GetNodeValue(i, node);
        in.Nodes.push_back(node[0]);
      }
    }
    else
    {
      for (int i = 0; i < cls.Gray->GetSize(); ++i)
      {
        cls.Gray->GetNodeValue(i, node);
        in.Nodes.push_back(node[0]);
      }
    }
    std::sort(in.Nodes.begin(), in.Nodes.end());
    in.Nodes.erase(std::unique(in.Nodes.begin(), in.Nodes.end()), in.Nodes.end());
  }
  in.Linear = !property || property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION;
  const double unit = property ? property->GetScalarOpacityUnitDistance(0) : 1.0;
  in.UnitDistance = unit > 0.0 ? unit : 1.0;
  in.Blend = this->BlendMode;
  in.IsoModel = this->IsoSurfaceModel;
  in.LinearExtinction = this->Extinction == LINEAR_EXTINCTION;
  in.Shade =
    property && property->GetShade(0) != 0 && !(iso && this->IsoSurfaceModel == LAB_ISOSURFACE);
  if (property)
  {
    in.Ambient = property->GetAmbient(0);
    in.Diffuse = property->GetDiffuse(0);
    in.Specular = property->GetSpecular(0);
    in.SpecularPower = property->GetSpecularPower(0);
  }
  for (int c = 0; c < 3; ++c)
  {
    in.LightDiffuse[c] = this->LightDiffuseColor[c];
    in.LightSpecular[c] = this->LightSpecularColor[c];
  }
  in.TwoSided = this->TwoSidedLighting != 0;
  in.GradientStep = this->GradientStep;
  in.Bisections = this->BisectionSteps;
  in.Cutoff = this->TerminationTransmittance;
  in.Skipping = this->EmptySpaceSkipping != 0;
  double minSpacing = VTK_DOUBLE_MAX;
  for (int a = 0; a < 3; ++a)
  {
    minSpacing = std::min(minSpacing, std::abs(image->GetSpacing()[a]));
  }
  in.Step = this->StepSize * minSpacing;
  in.LinearScalarStep = this->LinearScalarStep * minSpacing;

  // Iso values as normalized densities (as the mapper: a constant volume divides by 1), and
  // the colour and opacity the functions give at each.
  in.IsoDensity.clear();
  in.IsoRGBA.clear();
  const double isoWidth = in.Range[1] > in.Range[0] ? in.Range[1] - in.Range[0] : 1.0;
  for (double v : isoValues)
  {
    in.IsoDensity.push_back((v - in.Range[0]) / isoWidth);
    std::array<double, 4> rgba{};
    if (cls.Grayscale)
    {
      const double d = Clamp01((v - in.Range[0]) * cls.InverseWidth);
      rgba = { d, d, d, d };
    }
    else
    {
      cls.GetColor(v, rgba.data());
      rgba[3] = Clamp01(cls.Opacity->GetValue(v));
    }
    in.IsoRGBA.push_back(rgba);
  }

  // Clipping planes, world -> index: keep n.(A q + b - o) >= 0, i.e. (A^T n).q + n.(b - o).
  in.PlanesIndex.clear();
  if (in.Planes)
  {
    const Mat4& A = in.IndexToWorld;
    for (int i = 0; i < in.Planes->GetNumberOfItems(); ++i)
    {
      vtkPlane* plane = in.Planes->GetItem(i);
      if (!plane)
      {
        continue;
      }
      double n[3], o[3];
      plane->GetNormal(n);
      plane->GetOrigin(o);
      std::array<double, 4> p{};
      for (int c = 0; c < 3; ++c)
      {
        p[c] = n[0] * A[c] + n[1] * A[4 + c] + n[2] * A[8 + c];
      }
      p[3] = n[0] * (A[3] - o[0]) + n[1] * (A[7] - o[1]) + n[2] * (A[11] - o[2]);
      in.PlanesIndex.push_back(p);
    }
  }
  in.BuildSkipFlags();
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchReferenceRenderer::Render()
{
  if (!this->Prepare(true))
  {
    return false;
  }
  vtkInternals& in = *this->Internals;
  const int width = this->ImageSize[0], height = this->ImageSize[1];
  const double aspect = this->Aspect > 0.0 ? this->Aspect : static_cast<double>(width) / height;
  Mat4 worldToNDC = FromVTK(in.Camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  Mat4 ndcToWorld{};
  vtkMatrix4x4::Invert(worldToNDC.data(), ndcToWorld.data());
  if (!AllFinite(ndcToWorld))
  {
    vtkErrorMacro("the camera's projection cannot be inverted");
    return false;
  }
  double eye[3];
  in.Camera->GetPosition(eye);

  in.Width = width;
  in.Height = height;
  in.RGBA.assign(4 * static_cast<size_t>(width) * height, 0.0f);
  in.RGBAImage = nullptr;
  in.RGBImage = nullptr;
  in.Lengths.assign(static_cast<size_t>(width) * height, 0.0);

  vtkSMPThreadLocal<std::shared_ptr<Classifier>> classifiers;
  vtkSMPThreadLocal<double> samples(0.0);
  vtkSMPTools::For(0,
    height,
    1,
    [&](vtkIdType rowBegin, vtkIdType rowEnd)
    {
      std::shared_ptr<Classifier>& cls = classifiers.Local();
      if (!cls)
      {
        cls = std::make_shared<Classifier>();
        cls->CopyFrom(in.Master);
      }
      double& count = samples.Local();
      RayResult ray;
      for (vtkIdType j = rowBegin; j < rowEnd; ++j)
      {
        const double y = 2.0 * (j + 0.5) / height - 1.0;
        for (int i = 0; i < width; ++i)
        {
          const double x = 2.0 * (i + 0.5) / width - 1.0;
          const double nearNDC[3] = { x, y, -1.0 }, farNDC[3] = { x, y, 1.0 };
          const Vec3 p0 = TransformPoint(ndcToWorld, nearNDC);
          const Vec3 p1 = TransformPoint(ndcToWorld, farNDC);
          in.Trace(p0.data(), p1.data(), eye, *cls, ray);
          const size_t pixel = static_cast<size_t>(j) * width + i;
          for (int c = 0; c < 4; ++c)
          {
            in.RGBA[4 * pixel + c] = static_cast<float>(ray.RGBA[c]);
          }
          in.Lengths[pixel] = ray.Length;
          count += ray.Samples;
        }
      }
    });
  in.SampleCount = 0.0;
  for (double c : samples)
  {
    in.SampleCount += c;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkRayMarchReferenceRenderer::TraceRay(const double p0[3],
  const double p1[3],
  double rgba[4],
  double hit[3],
  double* lengthMC)
{
  if (!this->Prepare(false))
  {
    return false;
  }
  vtkInternals& in = *this->Internals;
  double eye[3] = { p0[0], p0[1], p0[2] };
  if (in.Camera)
  {
    in.Camera->GetPosition(eye);
  }
  Classifier cls;
  cls.CopyFrom(in.Master);
  RayResult ray;
  in.Trace(p0, p1, eye, cls, ray);
  for (int c = 0; c < 4; ++c)
  {
    rgba[c] = ray.RGBA[c];
  }
  if (hit)
  {
    if (ray.Hit)
    {
      const double q[3] = { ray.HitIndex[0], ray.HitIndex[1], ray.HitIndex[2] };
      const Vec3 w = TransformPoint(in.IndexToWorld, q);
      hit[0] = w[0];
      hit[1] = w[1];
      hit[2] = w[2];
    }
    else
    {
      hit[0] = hit[1] = hit[2] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  if (lengthMC)
  {
    *lengthMC = ray.Length;
  }
  return true;
}

//------------------------------------------------------------------------------
vtkImageData* vtkRayMarchReferenceRenderer::GetRGBAImage()
{
  vtkInternals& in = *this->Internals;
  if (in.RGBAImage)
  {
    return in.RGBAImage;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  in.RGBAImage = image;
  if (in.RGBA.empty())
  {
    return image;
  }
  image->SetDimensions(in.Width, in.Height, 1);
  vtkNew<vtkFloatArray> array;
  array->SetName("RGBA");
  array->SetNumberOfComponents(4);
  array->SetNumberOfTuples(static_cast<vtkIdType>(in.Width) * in.Height);
  std::copy(in.RGBA.begin(), in.RGBA.end(), array->GetPointer(0));
  image->GetPointData()->SetScalars(array);
  return image;
}

//------------------------------------------------------------------------------
vtkImageData* vtkRayMarchReferenceRenderer::GetRGBImage()
{
  vtkInternals& in = *this->Internals;
  if (in.RGBImage)
  {
    return in.RGBImage;
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  in.RGBImage = image;
  if (in.RGBA.empty())
  {
    return image;
  }
  image->SetDimensions(in.Width, in.Height, 1);
  vtkNew<vtkUnsignedCharArray> array;
  array->SetName("RGB");
  array->SetNumberOfComponents(3);
  const vtkIdType pixels = static_cast<vtkIdType>(in.Width) * in.Height;
  array->SetNumberOfTuples(pixels);
  unsigned char* out = array->GetPointer(0);
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    const double alpha = in.RGBA[4 * p + 3];
    for (int c = 0; c < 3; ++c)
    {
      // Premultiplied colour over the background, rounded to the nearest 8-bit level.
      const double v = Clamp01(in.RGBA[4 * p + c] + (1.0 - alpha) * this->Background[c]);
      out[3 * p + c] = static_cast<unsigned char>(std::floor(v * 255.0 + 0.5));
    }
  }
  image->GetPointData()->SetScalars(array);
  return image;
}

//------------------------------------------------------------------------------
void vtkRayMarchReferenceRenderer::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Input: " << this->Internals->Input.Get() << "\n";
  os << indent << "Property: " << this->Internals->Property.Get() << "\n";
  os << indent << "Camera: " << this->Internals->Camera.Get() << "\n";
  os << indent << "VolumeMatrix: " << this->Internals->VolumeMatrix.Get() << "\n";
  os << indent << "ClippingPlanes: " << this->Internals->Planes.Get() << "\n";
  os << indent << "ImageSize: " << this->ImageSize[0] << " x " << this->ImageSize[1] << "\n";
  os << indent << "Aspect: " << this->Aspect << "\n";
  os << indent << "BlendMode: " << this->BlendMode << "\n";
  os << indent << "Classification: " << this->Classification << "\n";
  os << indent << "IsoSurfaceModel: " << this->IsoSurfaceModel << "\n";
  os << indent << "Extinction: " << this->Extinction << "\n";
  os << indent << "StepSize: " << this->StepSize << " voxels\n";
  os << indent << "LinearScalarStep: " << this->LinearScalarStep << " voxels\n";
  os << indent << "GradientStep: " << this->GradientStep << " voxels\n";
  os << indent << "BisectionSteps: " << this->BisectionSteps << "\n";
  os << indent << "TerminationTransmittance: " << this->TerminationTransmittance << "\n";
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "SplitAtTransferFunctionNodes: " << this->SplitAtTransferFunctionNodes << "\n";
  os << indent << "LightDiffuseColor: " << this->LightDiffuseColor[0] << " "
     << this->LightDiffuseColor[1] << " " << this->LightDiffuseColor[2] << "\n";
  os << indent << "LightSpecularColor: " << this->LightSpecularColor[0] << " "
     << this->LightSpecularColor[1] << " " << this->LightSpecularColor[2] << "\n";
  os << indent << "TwoSidedLighting: " << this->TwoSidedLighting << "\n";
  os << indent << "Background: " << this->Background[0] << " " << this->Background[1] << " "
     << this->Background[2] << "\n";
}
