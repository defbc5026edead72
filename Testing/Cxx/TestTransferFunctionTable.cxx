// The lookup table: VTK's sample positions, exact opacity correction, gray functions.
#include "vtkRayMarchTransferFunctionTable.h"

#include "vtkRayMarchContextResources.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

TEST(TransferFunctionTable, CorrectOpacityIsTheExactStepOpacity)
{
  // 1 - (1 - a)^r against the closed form where it is well conditioned.
  for (double a : { 0.01, 0.1, 0.5, 0.9 })
  {
    for (double r : { 0.1, 0.5, 1.0, 2.0, 7.5 })
    {
      EXPECT_NEAR(
        vtkRayMarchTransferFunctionTable::CorrectOpacity(a, r), 1 - std::pow(1 - a, r), 1e-14);
    }
  }
  // r = 1 changes nothing; a = 0 and a = 1 are fixed points.
  EXPECT_DOUBLE_EQ(vtkRayMarchTransferFunctionTable::CorrectOpacity(0.37, 1.0), 0.37);
  EXPECT_EQ(vtkRayMarchTransferFunctionTable::CorrectOpacity(0.0, 0.3), 0.0);
  EXPECT_EQ(vtkRayMarchTransferFunctionTable::CorrectOpacity(1.0, 0.3), 1.0);
  // Out-of-range opacities are clamped, never NaN.
  EXPECT_EQ(vtkRayMarchTransferFunctionTable::CorrectOpacity(-0.5, 0.3), 0.0);
  EXPECT_EQ(vtkRayMarchTransferFunctionTable::CorrectOpacity(1.5, 0.3), 1.0);
}

TEST(TransferFunctionTable, TinyOpacitiesKeepTheirRelativePrecision)
{
  // For small a, 1 - (1 - a)^r = r a + r (1 - r) a^2 / 2 + r (1 - r) (2 - r) a^3 / 6 + O(a^4).
  for (double a : { 1e-4, 1e-6, 1e-9 })
  {
    const double r = 0.1;
    const double series = r * a + r * (1 - r) * a * a / 2 + r * (1 - r) * (2 - r) * a * a * a / 6;
    EXPECT_NEAR(vtkRayMarchTransferFunctionTable::CorrectOpacity(a, r) / series, 1.0, 1e-9);
  }
  // What float32 1 - pow(1 - a, r) would give is far off (accuracy notes: 19% at 1e-6).
  const float naive = 1.0f - std::pow(1.0f - 1e-6f, 0.1f);
  EXPECT_GT(std::abs(naive / 1e-7f - 1.0f), 0.05f);
}

namespace
{
vtkNew<vtkVolumeProperty> RampProperty(bool gray)
{
  // Colour red = x / 100 (or gray = x / 100), opacity = x / 200 on [0, 100].
  vtkNew<vtkVolumeProperty> property;
  if (gray)
  {
    vtkNew<vtkPiecewiseFunction> g;
    g->AddPoint(0, 0);
    g->AddPoint(100, 1);
    property->SetColor(g);
  }
  else
  {
    vtkNew<vtkColorTransferFunction> c;
    c->AddRGBPoint(0, 0, 1, 0);
    c->AddRGBPoint(100, 1, 1, 0);
    property->SetColor(c);
  }
  vtkNew<vtkPiecewiseFunction> o;
  o->AddPoint(0, 0);
  o->AddPoint(100, 0.5);
  property->SetScalarOpacity(o);
  return property;
}
}

TEST(TransferFunctionTable, EntriesSitAtVTKsSamplePositions)
{
  // Entry i holds the functions at x_i = min + i (max - min) / (W - 1).
  auto property = RampProperty(false);
  const double range[2] = { 0, 100 };
  const int width = 11;
  std::vector<float> rgba;
  vtkRayMarchTransferFunctionTable::Bake(property, range, width, 0.0, rgba);
  ASSERT_EQ(rgba.size(), 4u * width);
  for (int i = 0; i < width; ++i)
  {
    const double x = 100.0 * i / (width - 1);
    EXPECT_NEAR(rgba[4 * i + 0], x / 100, 1e-6) << i;
    EXPECT_NEAR(rgba[4 * i + 1], 1.0, 1e-6);
    EXPECT_NEAR(rgba[4 * i + 2], 0.0, 1e-6);
    EXPECT_NEAR(rgba[4 * i + 3], x / 200, 1e-6);
  }
}

TEST(TransferFunctionTable, OpacityCorrectionIsBakedIn)
{
  auto property = RampProperty(false);
  const double range[2] = { 0, 100 };
  const int width = 5;
  const double r = 0.25;
  std::vector<float> rgba;
  vtkRayMarchTransferFunctionTable::Bake(property, range, width, r, rgba);
  for (int i = 0; i < width; ++i)
  {
    const double a = 0.5 * i / (width - 1);
    EXPECT_NEAR(rgba[4 * i + 3], 1 - std::pow(1 - a, r), 1e-7);
  }
}

TEST(TransferFunctionTable, GrayFunctionsFillAllThreeChannels)
{
  auto property = RampProperty(true);
  const double range[2] = { 0, 100 };
  std::vector<float> rgba;
  vtkRayMarchTransferFunctionTable::Bake(property, range, 3, 0.0, rgba);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(rgba[4 * 1 + c], 0.5, 1e-6);
    EXPECT_NEAR(rgba[4 * 2 + c], 1.0, 1e-6);
  }
}

TEST(TransferFunctionTable, ZeroRangeStillGivesAFiniteTable)
{
  auto property = RampProperty(false);
  const double range[2] = { 40, 40 };
  std::vector<float> rgba;
  vtkRayMarchTransferFunctionTable::Bake(property, range, 8, 0.5, rgba);
  for (float v : rgba)
  {
    EXPECT_TRUE(std::isfinite(v));
  }
  EXPECT_NEAR(rgba[0], 0.4, 1e-6);
}

TEST(TransferFunctionTable, FaintOpacitiesStayUncorrectedUnderVTKsRule)
{
  // vtkOpenGLVolumeOpacityTable (VTK 9.1) corrects only entries above 1e-4.
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 5e-5);
  opacity->AddPoint(49, 5e-5);
  opacity->AddPoint(51, 0.5);
  opacity->AddPoint(100, 0.5);
  property->SetScalarOpacity(opacity);
  const double range[2] = { 0, 100 };
  const double r = 0.1;
  std::vector<float> vtk, exact;
  vtkRayMarchTransferFunctionTable::Bake(
    property, range, 3, r, vtk, vtkRayMarchTransferFunctionTable::VTKUncorrectedOpacity);
  vtkRayMarchTransferFunctionTable::Bake(property, range, 3, r, exact);
  EXPECT_NEAR(vtk[3], 5e-5, 1e-10); // x = 0: left as it is (float rounding 1e-12)
  EXPECT_NEAR(exact[3], 1 - std::pow(1 - 5e-5, r), 1e-10); // corrected: 5e-6
  EXPECT_NEAR(vtk[4 * 2 + 3], 1 - std::pow(0.5, r), 1e-7); // x = 100: corrected in both
  EXPECT_NEAR(exact[4 * 2 + 3], 1 - std::pow(0.5, r), 1e-7);
}

TEST(TransferFunctionTable, ColourAtItsOwnWidthIsReadAsVTKsLinearLookup)
{
  // VTK 9.1 samples the colour into its own table (here 3 entries, x = 0, 50, 100) and the
  // opacity into another (5 entries); the one table of ours holds, at each of its 5 texel
  // centres u = (i + 0.5) / 5, what GL's linear filtering of the 3-entry colour table returns:
  // texel position p = 3 u - 0.5, clamped to [0, 2]. Red is 0 up to 50, then rises to 1.
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0, 0, 0);
  color->AddRGBPoint(50, 0, 0, 0);
  color->AddRGBPoint(100, 1, 0, 0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0, 0.25);
  opacity->AddPoint(100, 0.25);
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  const double range[2] = { 0, 100 };
  std::vector<float> rgba;
  vtkRayMarchTransferFunctionTable::Bake(property, range, 3, 5, 0.0, rgba);
  ASSERT_EQ(rgba.size(), 4u * 5);
  const double expectedRed[5] = { 0.0, 0.0, 0.0, 0.6, 1.0 }; // p = -0.2, 0.4, 1.0, 1.6, 2.2
  for (int i = 0; i < 5; ++i)
  {
    EXPECT_NEAR(rgba[4 * i], expectedRed[i], 1e-6) << i;
    EXPECT_NEAR(rgba[4 * i + 3], 0.25, 1e-7) << i;
  }
}

TEST(TransferFunctionTable, RefinedWidthIsTheLargestPowerOfTwoThatFits)
{
  using Table = vtkRayMarchTransferFunctionTable;
  EXPECT_EQ(Table::RefinedWidth(1024, 16384), 16384); // 16 x
  EXPECT_EQ(Table::RefinedWidth(1024, 0), 16384);     // no context limit: the class's own
  EXPECT_EQ(Table::RefinedWidth(2048, 32768), 16384); // 8 x: the class's limit
  EXPECT_EQ(Table::RefinedWidth(4096, 16384), 16384); // 4 x, the least refinement
  EXPECT_EQ(Table::RefinedWidth(8192, 16384), 8192);  // 2 x would be too little: none
  EXPECT_EQ(Table::RefinedWidth(1024, 8192), 8192);   // the context's limit: 8 x
  EXPECT_EQ(Table::RefinedWidth(1024, 2048), 1024);   // 2 x: none
  EXPECT_EQ(Table::RefinedWidth(100, 16384), 1600);   // the lab's 1 x 100 table
}

namespace
{
// GL's linear, clamp-to-edge lookup of a one-channel table at u in [0, 1].
double LinearLookup(const std::vector<double>& t, double u)
{
  const int n = static_cast<int>(t.size());
  const double p = std::min(std::max(u * n - 0.5, 0.0), n - 1.0);
  const int j = std::min(static_cast<int>(p), n - 2);
  return t[j] + (p - j) * (t[j + 1] - t[j]);
}

// GL's nearest, clamp-to-edge lookup.
double NearestLookup(const std::vector<double>& t, double u)
{
  const int n = static_cast<int>(t.size());
  return t[std::min(std::max(static_cast<int>(std::floor(u * n)), 0), n - 1)];
}
}

TEST(TransferFunctionTable, RefinedNearestLookupStaysWithinItsBoundOfTheLinearLookup)
{
  // A 1024-entry table with steps of every size (a ramp, a cliff, noise), refined 16 x: the
  // nearest lookup of the refined table differs from the linear lookup of the coarse one by
  // at most max |t(i + 1) - t(i)| / (2 k), checked at 200 001 densities, and comes within a
  // tenth of that bound somewhere (the bound is not loose).
  using Table = vtkRayMarchTransferFunctionTable;
  const int n = 1024;
  std::vector<double> coarse(n);
  unsigned state = 12345u;
  double maxStep = 0.0;
  for (int i = 0; i < n; ++i)
  {
    state = state * 1664525u + 1013904223u;
    const double noise = (state >> 8) / double(1u << 24);
    coarse[i] = i < 300 ? i / 300.0 : (i < 600 ? (i < 450 ? 0.1 : 0.9) : 0.5 + 0.3 * noise);
    if (i > 0)
    {
      maxStep = std::max(maxStep, std::abs(coarse[i] - coarse[i - 1]));
    }
  }
  const int fineWidth = Table::RefinedWidth(n, 16384);
  ASSERT_EQ(fineWidth, 16 * n);
  const std::vector<double> fine = Table::ResampleAsLinearLookup(coarse, 1, n, fineWidth);
  const double bound = maxStep / (2.0 * 16);
  double worst = 0.0;
  for (int s = 0; s <= 200000; ++s)
  {
    const double u = s / 200000.0;
    worst = std::max(worst, std::abs(NearestLookup(fine, u) - LinearLookup(coarse, u)));
  }
  EXPECT_LE(worst, bound * (1.0 + 1e-9));
  EXPECT_GT(worst, 0.9 * bound);
}

TEST(TransferFunctionTable, SoftwareRasterizersAreToldFromGPUsByTheirRendererString)
{
  // TABLE_LOOKUP_AUTOMATIC reads refined where GL_RENDERER names a software rasterizer.
  using Resources = vtkRayMarchContextResources;
  EXPECT_TRUE(Resources::NamesSoftwareRasterizer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(Resources::NamesSoftwareRasterizer("Gallium 0.4 on softpipe"));
  EXPECT_TRUE(Resources::NamesSoftwareRasterizer("Mesa DRI swrast"));
  EXPECT_TRUE(Resources::NamesSoftwareRasterizer("Google SwiftShader"));
  EXPECT_TRUE(Resources::NamesSoftwareRasterizer("GDI Generic"));
  EXPECT_FALSE(Resources::NamesSoftwareRasterizer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
  EXPECT_FALSE(
    Resources::NamesSoftwareRasterizer("AMD Radeon RX 6800 (navi21, LLVM 15.0.6, DRM 3.49)"));
  EXPECT_FALSE(Resources::NamesSoftwareRasterizer("Mesa Intel(R) UHD Graphics 620 (KBL GT2)"));
  EXPECT_FALSE(Resources::NamesSoftwareRasterizer(""));
  EXPECT_FALSE(Resources::NamesSoftwareRasterizer(nullptr));
}
