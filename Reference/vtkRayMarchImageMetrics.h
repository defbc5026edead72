/**
 * @class   vtkRayMarchImageMetrics
 * @brief   Pixel-by-pixel figures of how two 8-bit images differ.
 *
 * Compares the first three components (RGB) of two vtkImageData of unsigned char with the
 * same dimensions, as written by vtkWindowToImageFilter:
 * - RMSE over all channels, in 8-bit levels; PSNR = 20 log10(255 / RMSE) dB (infinite when
 *   the images are equal);
 * - the largest per-channel difference, in levels;
 * - the share of pixels whose every channel is within 1 and within 2 levels;
 * - outliers: pixels whose largest channel differs by more than OutlierLevels (32, an
 *   eighth of the range), a feature one image has and the other misses rather than a shade
 *   off; their share of the pixels and of the squared error, and the RMSE over the rest;
 * - mean SSIM (Wang et al. 2004) over 7 x 7 windows, per channel, averaged, with
 *   C1 = (0.01 * 255)^2 and C2 = (0.03 * 255)^2.
 * HeatMap() draws |a - b| (largest channel) as a colour map from black (0) through red to
 * yellow-white (>= `fullScaleLevels`), so small differences are visible.
 */
#ifndef vtkRayMarchImageMetrics_h
#define vtkRayMarchImageMetrics_h

#include "vtkRayMarchReferenceModule.h" // for export macro
#include "vtkSmartPointer.h"            // for vtkSmartPointer

#include <string> // for std::string

class vtkImageData;

class VTKRAYMARCHREFERENCE_EXPORT vtkRayMarchImageMetrics
{
public:
  struct Result
  {
    bool Valid = false; ///< false when the images cannot be compared
    std::string Error;
    double RMSE = 0.0;
    double PSNR = 0.0; ///< dB; +infinity for identical images
    int MaxDifference = 0;
    double Within1 = 0.0; ///< share of pixels in [0, 1]
    double Within2 = 0.0;
    double SSIM = 1.0;
    /// Share of pixels that are not black in either image (how much the scene covers).
    double Coverage = 0.0;
    double OutlierShare = 0.0;        ///< share of pixels beyond OutlierLevels
    double OutlierErrorShare = 0.0;   ///< their share of the squared error (0 when equal)
    double RMSEWithoutOutliers = 0.0; ///< NaN when every pixel is an outlier
  };

  /// A pixel whose largest channel differs by more than this is an outlier.
  static constexpr int OutlierLevels = 32;

  static Result Compare(vtkImageData* a, vtkImageData* b);

  /// RGB image of |a - b| (largest channel), full scale at `fullScaleLevels`.
  static vtkSmartPointer<vtkImageData> HeatMap(vtkImageData* a,
    vtkImageData* b,
    int fullScaleLevels = 8);

  /// One line: "PSNR 47.1 dB, RMSE 0.61, max 9, 99.8% within 2/255, ...".
  static std::string Format(const Result& r);
};

#endif
