// Pre-integration's table against integrals worked out by hand for a linear density
// profile (vtkRayMarchPreIntegrationTable.h): uniform segments, absorption inside a segment
// (which of two colours lies in front), an opaque density on the way, and a 0 / 1 band.
#include "vtkRayMarchPreIntegrationTable.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
constexpr int Size = vtkRayMarchPreIntegrationTable::DefaultSize;

// N x RGBA classification (colour, alpha per unit distance) at densities i / (N - 1).
std::vector<float> Classification(int n, float (*rgba)(double density, int channel))
{
  std::vector<float> table(4 * static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      table[4 * i + c] = rgba(static_cast<double>(i) / (n - 1), c);
    }
  }
  return table;
}

// The table entry for (front, back) densities given as table indices.
const float* Entry(const std::vector<float>& table, int front, int back)
{
  return &table[4 * (static_cast<size_t>(back) * Size + front)];
}

// Red below density 1/2, blue from 1/2 on; alpha per unit distance 0.3 and 0.6.
float RedThenBlue(double d, int c)
{
  const bool blue = d >= 0.5;
  const float colour[2][4] = { { 1, 0, 0, 0.3f }, { 0, 0, 1, 0.6f } };
  return colour[blue][c];
}
}

TEST(PreIntegrationTable, UniformSegmentIsOneStepOfPostClassification)
{
  const auto table =
    vtkRayMarchPreIntegrationTable::Integrate(Classification(64, RedThenBlue), 2.0);
  ASSERT_EQ(table.size(), 4u * Size * Size);
  // Constant density: A = 1 - (1 - alpha)^(L / u0), C = colour * A.
  const double a = 1.0 - std::pow(1.0 - 0.3, 2.0);
  const float* red = Entry(table, 100, 100);
  EXPECT_NEAR(red[3], a, 1e-5);
  EXPECT_NEAR(red[0], a, 1e-5);
  EXPECT_NEAR(red[2], 0.0, 1e-6);
}

TEST(PreIntegrationTable, AbsorptionInsideTheSegmentFavoursWhatLiesInFront)
{
  // Density linear from 0 to 1 over L = 3 unit distances: the first half is red
  // (tau1 = -ln 0.7), the second blue (tau2 = -ln 0.4), each 1.5 long. Exactly:
  //   a1 = 1 - 0.7^1.5, a2 = 1 - 0.4^1.5, C = a1 red + (1 - a1) a2 blue, A = 1 - (1 - a1)(1 - a2).
  // Reversed (1 to 0), blue lies in front. The colours' boundary is smeared over one entry of
  // the classification (256 here): about 0.4 % of the segment, hence the tolerance.
  const auto table =
    vtkRayMarchPreIntegrationTable::Integrate(Classification(256, RedThenBlue), 3.0);
  const double a1 = 1.0 - std::pow(0.7, 1.5), a2 = 1.0 - std::pow(0.4, 1.5);
  const double opacity = 1.0 - (1.0 - a1) * (1.0 - a2);
  const float* forward = Entry(table, 0, Size - 1);
  EXPECT_NEAR(forward[0], a1, 0.01);
  EXPECT_NEAR(forward[2], (1.0 - a1) * a2, 0.01);
  EXPECT_NEAR(forward[3], opacity, 0.005);
  const float* backward = Entry(table, Size - 1, 0);
  EXPECT_NEAR(backward[2], a2, 0.01);
  EXPECT_NEAR(backward[0], (1.0 - a2) * a1, 0.01);
  EXPECT_NEAR(backward[3], opacity, 0.005);
  // The extinction-weighted mean colour without absorption (the table's first version)
  // would give both directions the same colour, red share a1' / (a1' + a2') of A.
  EXPECT_GT(forward[0] - backward[0], 0.2);
}

TEST(PreIntegrationTable, AnOpaqueDensityEndsTheSegmentWithItsColour)
{
  // Transparent below 0.6, opaque white from 0.6: a segment from 0 to 1 is opaque white,
  // one from 0 to 0.5 transparent.
  auto wall = [](double d, int c) -> float { return d >= 0.6 ? 1.0f : (c == 3 ? 0.0f : 0.5f); };
  const auto table = vtkRayMarchPreIntegrationTable::Integrate(Classification(128, wall), 0.5);
  // (The classification's step from 0 to 1 is a ramp over one of its 128 entries: the few
  // table entries on it, partly opaque and grey, tint the white by well under 1 %.)
  const float* through = Entry(table, 0, Size - 1);
  EXPECT_FLOAT_EQ(through[3], 1.0f);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(through[c], 1.0, 0.01) << "channel " << c;
  }
  const float* before = Entry(table, 0, Size / 2);
  EXPECT_NEAR(before[3], 0.0, 1e-6);
}

TEST(PreIntegrationTable, NarrowBandCountsWhenTheSegmentCrossesIt)
{
  // Opacity only in the band [0.25, 0.28] (the lab's muscle band): a segment from 0 to 1
  // crosses it over 3 % of its length, whatever its end points; for a thin band (L tau
  // small) A is about 0.03 L tau. Both end points outside the band, post-classification
  // would see nothing.
  auto band = [](double d, int c) -> float
  { return c == 3 ? (d >= 0.25 && d <= 0.28 ? 0.05f : 0.0f) : 1.0f; };
  const auto table = vtkRayMarchPreIntegrationTable::Integrate(Classification(1024, band), 1.0);
  const double expected = 1.0 - std::exp(0.03 * std::log(0.95));
  EXPECT_NEAR(Entry(table, 0, Size - 1)[3], expected, 0.1 * expected);
  EXPECT_NEAR(Entry(table, Size - 1, 0)[3], expected, 0.1 * expected);
}

TEST(PreIntegrationTable, TransmittanceIsTheSegmentsOwn)
{
  // Beside each entry its transmittance exp(-T), T = L / u0 times -ln(1 - alpha) along the
  // segment. RedThenBlue over L = 3 unit distances: constant red, T = 3 (-ln 0.7); from 0 to
  // 1, half red, half blue, T = 1.5 (-ln 0.7 - ln 0.4), where the opacity 1 - 0.7^1.5 0.4^1.5
  // is about 0.85; a dense one, alpha 0.999 over 3 units, T = 20.7, far beyond what a half
  // float's opacity shows (it rounds to 1), exp(-T) = 1e-9. An opaque density on the way
  // gives 0, a transparent segment 1.
  std::vector<float> transmittance;
  const auto table = vtkRayMarchPreIntegrationTable::Integrate(
    Classification(256, RedThenBlue), 3.0, Size, &transmittance);
  ASSERT_EQ(transmittance.size(), static_cast<size_t>(Size) * Size);
  auto depth = [&](int front, int back) {
    return -std::log(static_cast<double>(transmittance[static_cast<size_t>(back) * Size + front]));
  };
  EXPECT_NEAR(depth(100, 100), -3.0 * std::log(0.7), 1e-5);
  const double crossing = -1.5 * (std::log(0.7) + std::log(0.4));
  EXPECT_NEAR(depth(0, Size - 1), crossing, 0.01 * crossing);
  EXPECT_NEAR(depth(Size - 1, 0), crossing, 0.01 * crossing);
  EXPECT_NEAR(1.0 - std::exp(-depth(0, Size - 1)), Entry(table, 0, Size - 1)[3], 1e-3);

  auto dense = [](double, int c) -> float { return c == 3 ? 0.999f : 1.0f; };
  vtkRayMarchPreIntegrationTable::Integrate(Classification(16, dense), 3.0, Size, &transmittance);
  EXPECT_NEAR(depth(7, 900), -3.0 * std::log(1.0 - 0.999f), 1e-3);

  auto wall = [](double d, int c) -> float { return d >= 0.6 ? 1.0f : (c == 3 ? 0.0f : 0.5f); };
  vtkRayMarchPreIntegrationTable::Integrate(Classification(128, wall), 0.5, Size, &transmittance);
  EXPECT_EQ(transmittance[static_cast<size_t>(Size - 1) * Size], 0.0f); // (0, 1): opaque
  EXPECT_EQ(transmittance[static_cast<size_t>(Size / 2) * Size], 1.0f); // (0, 1/2): clear
}
