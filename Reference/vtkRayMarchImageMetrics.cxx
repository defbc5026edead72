#include "vtkRayMarchImageMetrics.h"

#include "vtkImageData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace
{
bool Comparable(vtkImageData* a, vtkImageData* b, std::string& error)
{
  if (!a || !b)
  {
    error = "missing image";
    return false;
  }
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1] || da[2] != db[2])
  {
    error = "images differ in size";
    return false;
  }
  if (a->GetScalarType() != VTK_UNSIGNED_CHAR || b->GetScalarType() != VTK_UNSIGNED_CHAR ||
    a->GetNumberOfScalarComponents() < 3 || b->GetNumberOfScalarComponents() < 3)
  {
    error = "images must be unsigned char with at least 3 components";
    return false;
  }
  if (a->GetNumberOfPoints() == 0)
  {
    error = "empty images";
    return false;
  }
  return true;
}

// Mean SSIM of one channel over 7 x 7 windows (every window position, uniform weights).
double ChannelSSIM(const unsigned char* a,
  const unsigned char* b,
  int w,
  int h,
  int stride,
  int channel)
{
  const int win = 7;
  if (w < win || h < win)
  {
    return 1.0;
  }
  const double c1 = (0.01 * 255) * (0.01 * 255);
  const double c2 = (0.03 * 255) * (0.03 * 255);
  double sum = 0.0;
  long count = 0;
  for (int y = 0; y + win <= h; ++y)
  {
    for (int x = 0; x + win <= w; ++x)
    {
      double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
      for (int j = 0; j < win; ++j)
      {
        for (int i = 0; i < win; ++i)
        {
          const size_t k = (static_cast<size_t>(y + j) * w + (x + i)) * stride + channel;
          const double va = a[k], vb = b[k];
          sa += va;
          sb += vb;
          saa += va * va;
          sbb += vb * vb;
          sab += va * vb;
        }
      }
      const double n = win * win;
      const double ma = sa / n, mb = sb / n;
      const double vara = saa / n - ma * ma, varb = sbb / n - mb * mb;
      const double cov = sab / n - ma * mb;
      sum +=
        ((2 * ma * mb + c1) * (2 * cov + c2)) / ((ma * ma + mb * mb + c1) * (vara + varb + c2));
      ++count;
    }
  }
  return sum / count;
}
}

//------------------------------------------------------------------------------
vtkRayMarchImageMetrics::Result vtkRayMarchImageMetrics::Compare(vtkImageData* a, vtkImageData* b)
{
  Result r;
  if (!Comparable(a, b, r.Error))
  {
    return r;
  }
  int dims[3];
  a->GetDimensions(dims);
  const int w = dims[0], h = dims[1] * dims[2];
  const int sa = a->GetNumberOfScalarComponents();
  const int sb = b->GetNumberOfScalarComponents();
  const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
  const size_t pixels = static_cast<size_t>(w) * h;

  double sumSquares = 0.0, outlierSquares = 0.0;
  size_t within1 = 0, within2 = 0, covered = 0, outliers = 0;
  std::vector<unsigned char> rgbA(3 * pixels), rgbB(3 * pixels);
  for (size_t p = 0; p < pixels; ++p)
  {
    int largest = 0;
    double squares = 0.0;
    bool lit = false;
    for (int c = 0; c < 3; ++c)
    {
      const int va = pa[p * sa + c], vb = pb[p * sb + c];
      rgbA[3 * p + c] = static_cast<unsigned char>(va);
      rgbB[3 * p + c] = static_cast<unsigned char>(vb);
      const int d = std::abs(va - vb);
      largest = std::max(largest, d);
      squares += static_cast<double>(d) * d;
      lit = lit || va > 0 || vb > 0;
    }
    sumSquares += squares;
    if (largest > OutlierLevels)
    {
      ++outliers;
      outlierSquares += squares;
    }
    r.MaxDifference = std::max(r.MaxDifference, largest);
    within1 += largest <= 1;
    within2 += largest <= 2;
    covered += lit;
  }
  r.RMSE = std::sqrt(sumSquares / (3.0 * pixels));
  r.PSNR = r.RMSE > 0 ? 20.0 * std::log10(255.0 / r.RMSE) : std::numeric_limits<double>::infinity();
  r.Within1 = static_cast<double>(within1) / pixels;
  r.Within2 = static_cast<double>(within2) / pixels;
  r.Coverage = static_cast<double>(covered) / pixels;
  r.OutlierShare = static_cast<double>(outliers) / pixels;
  r.OutlierErrorShare = sumSquares > 0 ? outlierSquares / sumSquares : 0.0;
  r.RMSEWithoutOutliers = outliers < pixels
    ? std::sqrt((sumSquares - outlierSquares) / (3.0 * (pixels - outliers)))
    : std::numeric_limits<double>::quiet_NaN();
  double ssim = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    ssim += ChannelSSIM(rgbA.data(), rgbB.data(), w, h, 3, c);
  }
  r.SSIM = ssim / 3.0;
  r.Valid = true;
  return r;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkImageData> vtkRayMarchImageMetrics::HeatMap(vtkImageData* a,
  vtkImageData* b,
  int fullScaleLevels)
{
  std::string error;
  if (!Comparable(a, b, error))
  {
    return nullptr;
  }
  auto heat = vtkSmartPointer<vtkImageData>::New();
  heat->SetDimensions(a->GetDimensions());
  heat->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  const int sa = a->GetNumberOfScalarComponents();
  const int sb = b->GetNumberOfScalarComponents();
  const auto* pa = static_cast<const unsigned char*>(a->GetScalarPointer());
  const auto* pb = static_cast<const unsigned char*>(b->GetScalarPointer());
  auto* out = static_cast<unsigned char*>(heat->GetScalarPointer());
  const vtkIdType pixels = a->GetNumberOfPoints();
  const double full = std::max(fullScaleLevels, 1);
  for (vtkIdType p = 0; p < pixels; ++p)
  {
    int largest = 0;
    for (int c = 0; c < 3; ++c)
    {
      largest = std::max(largest, std::abs(pa[p * sa + c] - pb[p * sb + c]));
    }
    // Black -> red -> yellow -> white as the difference grows to full scale.
    const double t = std::min(largest / full, 1.0);
    out[3 * p] = static_cast<unsigned char>(255 * std::min(1.0, 3 * t));
    out[3 * p + 1] = static_cast<unsigned char>(255 * std::min(1.0, std::max(0.0, 3 * t - 1)));
    out[3 * p + 2] = static_cast<unsigned char>(255 * std::min(1.0, std::max(0.0, 3 * t - 2)));
  }
  return heat;
}

//------------------------------------------------------------------------------
std::string vtkRayMarchImageMetrics::Format(const Result& r)
{
  if (!r.Valid)
  {
    return "not comparable: " + r.Error;
  }
  char line[256];
  std::snprintf(line,
    sizeof(line),
    "PSNR %.2f dB, RMSE %.3f, max %d, %.3f%% within 1/255, %.3f%% within 2/255, SSIM %.5f, "
    "coverage %.1f%%",
    r.PSNR,
    r.RMSE,
    r.MaxDifference,
    100 * r.Within1,
    100 * r.Within2,
    r.SSIM,
    100 * r.Coverage);
  return line;
}
