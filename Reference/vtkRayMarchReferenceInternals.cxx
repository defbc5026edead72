// vtkRayMarchReferenceRenderer's volume: the copy of the scalars (double, NaN and infinities
// replaced), the scalar range of each empty-space block, and which blocks a ray may skip.
#include "vtkRayMarchReferenceInternals.h"

#include "vtkDataArray.h"
#include "vtkSMPTools.h"

using namespace raymarch_reference;

namespace
{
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
}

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
