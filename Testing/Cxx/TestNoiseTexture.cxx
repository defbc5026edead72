// The jitter noise: deterministic, in [0, 1), uniform.
#include "vtkRayMarchNoiseTexture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

TEST(NoiseTexture, WhiteNoiseIsDeterministicAndUniform)
{
  const auto a = vtkRayMarchNoiseTexture::WhiteNoise(64);
  const auto b = vtkRayMarchNoiseTexture::WhiteNoise(64);
  ASSERT_EQ(a.size(), 64u * 64u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, vtkRayMarchNoiseTexture::WhiteNoise(64, 2u));
  double mean = 0;
  int below = 0;
  for (float v : a)
  {
    EXPECT_GE(v, 0.0f);
    EXPECT_LT(v, 1.0f);
    mean += v;
    below += v < 0.25f;
  }
  mean /= a.size();
  // 4096 uniform samples: mean 0.5 +- 0.0045 (1 sigma), a quarter below 0.25 +- 28.
  EXPECT_NEAR(mean, 0.5, 0.02);
  EXPECT_NEAR(below, 1024, 120);
}

namespace
{
// Mean power of the 2D DFT of (values - mean) over the frequencies 0 < |k| <= radius.
double LowFrequencyPower(const std::vector<float>& values, int size, double radius)
{
  const double pi = 3.14159265358979323846;
  double mean = 0;
  for (float v : values)
  {
    mean += v;
  }
  mean /= values.size();
  double power = 0;
  int count = 0;
  for (int ky = -static_cast<int>(radius); ky <= radius; ++ky)
  {
    for (int kx = -static_cast<int>(radius); kx <= radius; ++kx)
    {
      if ((kx == 0 && ky == 0) || kx * kx + ky * ky > radius * radius)
      {
        continue;
      }
      double re = 0, im = 0;
      for (int y = 0; y < size; ++y)
      {
        for (int x = 0; x < size; ++x)
        {
          const double phase = 2 * pi * (kx * x + ky * y) / size;
          const double v = values[y * size + x] - mean;
          re += v * std::cos(phase);
          im -= v * std::sin(phase);
        }
      }
      power += re * re + im * im;
      ++count;
    }
  }
  return power / count;
}
}

TEST(NoiseTexture, BlueNoiseIsAPermutationOfEvenlySpacedValues)
{
  const int size = vtkRayMarchNoiseTexture::Size;
  auto blue = vtkRayMarchNoiseTexture::BlueNoise(size);
  ASSERT_EQ(blue.size(), static_cast<size_t>(size * size));
  EXPECT_EQ(blue, vtkRayMarchNoiseTexture::BlueNoise(size)); // deterministic
  std::sort(blue.begin(), blue.end());
  for (size_t i = 0; i < blue.size(); ++i)
  {
    EXPECT_FLOAT_EQ(blue[i], (i + 0.5f) / blue.size());
  }
}

TEST(NoiseTexture, BlueNoiseHasLittleLowFrequencyPower)
{
  // White noise of variance 1/12 has an expected DFT power of N^2 / 12 at every frequency;
  // void-and-cluster pushes the power out of the low frequencies.
  const int size = vtkRayMarchNoiseTexture::Size;
  const double blue = LowFrequencyPower(vtkRayMarchNoiseTexture::BlueNoise(size), size, 6);
  const double white = LowFrequencyPower(vtkRayMarchNoiseTexture::WhiteNoise(size), size, 6);
  std::cout << "low-frequency power (|k| <= 6): blue " << blue << ", white " << white << "\n";
  EXPECT_NEAR(white, size * size / 12.0, 0.3 * size * size / 12.0);
  EXPECT_LT(blue, 0.1 * white);
}
