// Precomputed gradients (vtkRayMarchGradientTexture::Compute) against central differences
// worked out by hand on a linear ramp, at the grid's interior and at its faces (where the
// taps are clamped to the grid, as the texture clamps them), for two gradient steps.
#include "vtkRayMarchGradientTexture.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
// v = 2 i + 3 j + 5 k on 5 x 6 x 5 points: range [0, 43], density v / 43.
struct Ramp
{
  const int Dims[3] = { 5, 6, 5 };
  const double Spacing[3] = { 1.0, 2.0, 0.5 };
  const double Range[2] = { 0.0, 43.0 };
  vtkNew<vtkFloatArray> Values;

  Ramp()
  {
    this->Values->SetNumberOfTuples(5 * 6 * 5);
    for (int k = 0; k < 5; ++k)
    {
      for (int j = 0; j < 6; ++j)
      {
        for (int i = 0; i < 5; ++i)
        {
          this->Values->SetValue(i + 5 * (j + 6 * k), static_cast<float>(2 * i + 3 * j + 5 * k));
        }
      }
    }
  }
  std::vector<float> Gradients(double h)
  {
    return vtkRayMarchGradientTexture::Compute(
      this->Values, this->Dims, this->Spacing, this->Range, h);
  }
  static float At(const std::vector<float>& g, int i, int j, int k, int axis)
  {
    return g[3 * (i + 5 * (j + 6 * k)) + axis];
  }
};
}

TEST(GradientTexture, CentralDifferencesOfALinearRamp)
{
  Ramp ramp;
  // h = 1: taps h N / (N - 1) texels away: 1.25 along x and z, 1.2 along y, all within the
  // grid at (2, 2, 2): the exact slope, density per model unit: 2 / 43 / 1, 3 / 43 / 2,
  // 5 / 43 / 0.5.
  const std::vector<float> g = ramp.Gradients(1.0);
  EXPECT_NEAR(Ramp::At(g, 2, 2, 2, 0), 2.0 / 43, 1e-6);
  EXPECT_NEAR(Ramp::At(g, 2, 2, 2, 1), 3.0 / 86, 1e-6);
  EXPECT_NEAR(Ramp::At(g, 2, 2, 2, 2), 10.0 / 43, 1e-6);
  // At the x = 0 face the back tap is clamped to x = 0: (f(1.25) - f(0)) / 2.5, half the slope.
  EXPECT_NEAR(Ramp::At(g, 0, 2, 2, 0), 1.0 / 43, 1e-6);
  // At x = 1 the back tap (-0.25) is clamped too: (f(2.25) - f(0)) / 2.5 = 0.9 of the slope.
  EXPECT_NEAR(Ramp::At(g, 1, 2, 2, 0), 0.9 * 2.0 / 43, 1e-6);
}

TEST(GradientTexture, TheGradientStepMovesTheTaps)
{
  Ramp ramp;
  // h = 0.5: taps 0.625 texels away along x, so at x = 1 both lie inside: the exact slope
  // (0.9 of it with h = 1, above); at x = 0 still half of it.
  const std::vector<float> g = ramp.Gradients(0.5);
  EXPECT_NEAR(Ramp::At(g, 1, 2, 2, 0), 2.0 / 43, 1e-6);
  EXPECT_NEAR(Ramp::At(g, 0, 2, 2, 0), 1.0 / 43, 1e-6);
  // h = 2: 2.5 texels, clamped on both sides at x = 2: (f(4) - f(0)) / 5 = 0.8 of the slope.
  const std::vector<float> wide = ramp.Gradients(2.0);
  EXPECT_NEAR(Ramp::At(wide, 2, 2, 2, 0), 0.8 * 2.0 / 43, 1e-6);
}
