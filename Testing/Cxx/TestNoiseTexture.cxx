// The jitter noise: deterministic, in [0, 1), uniform.
#include "vtkRayMarchNoiseTexture.h"

#include <gtest/gtest.h>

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
