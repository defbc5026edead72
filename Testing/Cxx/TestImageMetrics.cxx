// The comparison figures, on images whose answers are known by construction.
#include "vtkRayMarchImageMetrics.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
vtkSmartPointer<vtkImageData> Image(int w, int h, unsigned char value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (vtkIdType i = 0; i < 3 * image->GetNumberOfPoints(); ++i)
  {
    p[i] = value;
  }
  return image;
}

unsigned char* Pixel(vtkImageData* image, int x, int y)
{
  return static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
}
}

TEST(ImageMetrics, IdenticalImages)
{
  auto a = Image(32, 16, 90);
  auto b = Image(32, 16, 90);
  const auto r = vtkRayMarchImageMetrics::Compare(a, b);
  ASSERT_TRUE(r.Valid);
  EXPECT_EQ(r.RMSE, 0.0);
  EXPECT_TRUE(std::isinf(r.PSNR));
  EXPECT_EQ(r.MaxDifference, 0);
  EXPECT_EQ(r.Within1, 1.0);
  EXPECT_EQ(r.Within2, 1.0);
  EXPECT_NEAR(r.SSIM, 1.0, 1e-12);
  EXPECT_EQ(r.Coverage, 1.0);
}

TEST(ImageMetrics, OnePixelOff)
{
  const int w = 20, h = 10;
  auto a = Image(w, h, 0);
  auto b = Image(w, h, 0);
  Pixel(b, 3, 4)[1] = 3; // one channel of one pixel, 3 levels off
  Pixel(b, 7, 2)[0] = 2;
  const auto r = vtkRayMarchImageMetrics::Compare(a, b);
  ASSERT_TRUE(r.Valid);
  const double mse = (9.0 + 4.0) / (3.0 * w * h);
  EXPECT_NEAR(r.RMSE, std::sqrt(mse), 1e-12);
  EXPECT_NEAR(r.PSNR, 10 * std::log10(255.0 * 255.0 / mse), 1e-9);
  EXPECT_EQ(r.MaxDifference, 3);
  EXPECT_NEAR(r.Within1, 1.0 - 2.0 / (w * h), 1e-12);
  EXPECT_NEAR(r.Within2, 1.0 - 1.0 / (w * h), 1e-12);
  EXPECT_NEAR(r.Coverage, 2.0 / (w * h), 1e-12);
}

TEST(ImageMetrics, OutliersAreCountedApart)
{
  // 10 x 10 pixels, every channel 1 level off; one pixel 100 levels off in one channel, one
  // exactly 32 off (not beyond the bound).
  const int w = 10, h = 10;
  auto a = Image(w, h, 50);
  auto b = Image(w, h, 51);
  Pixel(b, 2, 3)[2] = 150;
  Pixel(b, 5, 5)[0] = 82;
  const auto r = vtkRayMarchImageMetrics::Compare(a, b);
  ASSERT_TRUE(r.Valid);
  const double outlier = 1.0 + 1.0 + 100.0 * 100.0;
  const double rest = 99 * 3.0 + (32.0 * 32.0 - 1.0);
  EXPECT_DOUBLE_EQ(r.OutlierShare, 0.01);
  EXPECT_NEAR(r.OutlierErrorShare, outlier / (outlier + rest), 1e-12);
  EXPECT_NEAR(r.RMSEWithoutOutliers, std::sqrt(rest / (3.0 * 99)), 1e-12);
  EXPECT_NEAR(r.RMSE, std::sqrt((outlier + rest) / (3.0 * 100)), 1e-12);
  const auto same = vtkRayMarchImageMetrics::Compare(a, a);
  EXPECT_EQ(same.OutlierShare, 0.0);
  EXPECT_EQ(same.OutlierErrorShare, 0.0);
  EXPECT_EQ(same.RMSEWithoutOutliers, 0.0);
}

TEST(ImageMetrics, SSIMFallsWithNoise)
{
  auto a = Image(40, 40, 128);
  std::mt19937 random(7);
  auto* p = static_cast<unsigned char*>(a->GetScalarPointer());
  for (int i = 0; i < 40 * 40 * 3; ++i)
  {
    p[i] = static_cast<unsigned char>(64 + random() % 128);
  }
  auto slightly = vtkSmartPointer<vtkImageData>::New();
  slightly->DeepCopy(a);
  auto heavily = vtkSmartPointer<vtkImageData>::New();
  heavily->DeepCopy(a);
  auto* s = static_cast<unsigned char*>(slightly->GetScalarPointer());
  auto* hv = static_cast<unsigned char*>(heavily->GetScalarPointer());
  for (int i = 0; i < 40 * 40 * 3; ++i)
  {
    s[i] = static_cast<unsigned char>(s[i] + (random() % 5) - 2);
    hv[i] = static_cast<unsigned char>(hv[i] + (random() % 121) - 60);
  }
  const double ssimSlight = vtkRayMarchImageMetrics::Compare(a, slightly).SSIM;
  const double ssimHeavy = vtkRayMarchImageMetrics::Compare(a, heavily).SSIM;
  EXPECT_LT(ssimSlight, 1.0);
  EXPECT_GT(ssimSlight, 0.95);
  // Noise of variance 1200 on a signal of variance 1365: SSIM about 0.7.
  EXPECT_LT(ssimHeavy, 0.8);
}

TEST(ImageMetrics, RefusesWhatCannotBeCompared)
{
  EXPECT_FALSE(vtkRayMarchImageMetrics::Compare(Image(4, 4, 0), Image(5, 4, 0)).Valid);
  EXPECT_FALSE(vtkRayMarchImageMetrics::Compare(nullptr, Image(5, 4, 0)).Valid);
  vtkNew<vtkImageData> floats;
  floats->SetDimensions(4, 4, 1);
  floats->AllocateScalars(VTK_FLOAT, 3);
  EXPECT_FALSE(vtkRayMarchImageMetrics::Compare(floats, Image(4, 4, 0)).Valid);
  EXPECT_EQ(vtkRayMarchImageMetrics::HeatMap(Image(4, 4, 0), Image(5, 4, 0)), nullptr);
}

TEST(ImageMetrics, HeatMapShowsWhereImagesDiffer)
{
  auto a = Image(8, 8, 10);
  auto b = Image(8, 8, 10);
  Pixel(b, 2, 5)[2] = 30; // 20 levels: beyond full scale 8 -> white
  Pixel(b, 6, 1)[0] = 11; // 1 level: dark red
  auto heat = vtkRayMarchImageMetrics::HeatMap(a, b, 8);
  ASSERT_NE(heat, nullptr);
  EXPECT_EQ(Pixel(heat, 0, 0)[0], 0);
  EXPECT_EQ(Pixel(heat, 2, 5)[0], 255);
  EXPECT_EQ(Pixel(heat, 2, 5)[2], 255);
  EXPECT_GT(Pixel(heat, 6, 1)[0], 0);
  EXPECT_EQ(Pixel(heat, 6, 1)[1], 0);
}
