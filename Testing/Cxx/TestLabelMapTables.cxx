// The label map's tables hold what vtkGPUVolumeRayCastMapper 9.1's do: one row per label up
// to the largest with a function, row 0 unused, each row the label's functions (or the
// property's) sampled as VTK's GetTable, the opacity not corrected.
#include "vtkRayMarchLabelMapTables.h"

#include "vtkColorTransferFunction.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <vector>

namespace
{
constexpr int W = vtkRayMarchLabelMapTables::Width;
const double Range[2] = { -100.0, 300.0 };

// Entry i's scalar: VTK's GetTable positions.
double At(int i)
{
  return Range[0] + i * (Range[1] - Range[0]) / (W - 1);
}
}

TEST(LabelMapTables, RowsFollowTheLargestLabel)
{
  vtkNew<vtkVolumeProperty> property;
  EXPECT_EQ(vtkRayMarchLabelMapTables::LargestLabel(property), 0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(Range[0], 0.0);
  opacity->AddPoint(Range[1], 0.8);
  property->SetLabelScalarOpacity(3, opacity);
  EXPECT_EQ(vtkRayMarchLabelMapTables::LargestLabel(property), 3);
  std::vector<float> rgba;
  vtkRayMarchLabelMapTables::BakeColorOpacity(property, Range, rgba);
  ASSERT_EQ(rgba.size(), static_cast<size_t>(4 * 4 * W));
  for (int i = 0; i < 4 * W; ++i)
  {
    ASSERT_EQ(rgba[i], 0.0f) << "row 0 is unused";
  }
}

TEST(LabelMapTables, EachLabelReadsItsOwnFunctionsOrTheProperty)
{
  vtkNew<vtkVolumeProperty> property;
  vtkNew<vtkColorTransferFunction> defaultColor;
  defaultColor->AddRGBPoint(Range[0], 0.0, 0.0, 1.0);
  defaultColor->AddRGBPoint(Range[1], 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> defaultOpacity;
  defaultOpacity->AddPoint(Range[0], 0.0);
  defaultOpacity->AddPoint(Range[1], 1.0);
  property->SetColor(defaultColor);
  property->SetScalarOpacity(defaultOpacity);
  property->SetScalarOpacityUnitDistance(0.25); // a step's correction VTK does not bake here
  vtkNew<vtkColorTransferFunction> red;
  red->AddRGBPoint(Range[0], 1.0, 0.0, 0.0);
  vtkNew<vtkPiecewiseFunction> half;
  half->AddPoint(Range[0], 0.5);
  property->SetLabelColor(1, red);
  property->SetLabelScalarOpacity(2, half);
  std::vector<float> rgba;
  vtkRayMarchLabelMapTables::BakeColorOpacity(property, Range, rgba);
  ASSERT_EQ(rgba.size(), static_cast<size_t>(3 * 4 * W));
  for (int i : { 0, 1, W / 3, W - 1 })
  {
    const float* one = &rgba[(1 * W + i) * 4];
    const float* two = &rgba[(2 * W + i) * 4];
    const double x = At(i);
    const double t = (x - Range[0]) / (Range[1] - Range[0]);
    // Label 1: its colour, the property's opacity as it is.
    EXPECT_FLOAT_EQ(one[0], 1.0f);
    EXPECT_FLOAT_EQ(one[1], 0.0f);
    EXPECT_NEAR(one[3], t, 1e-6);
    // Label 2: the property's colour, its own opacity.
    EXPECT_NEAR(two[0], t, 1e-6);
    EXPECT_NEAR(two[2], 1.0, 1e-6);
    EXPECT_FLOAT_EQ(two[3], 0.5f);
  }
}

TEST(LabelMapTables, GradientOpacityRowsAreOneWithoutAFunction)
{
  vtkNew<vtkVolumeProperty> property;
  EXPECT_FALSE(vtkRayMarchLabelMapTables::HasGradientOpacity(property));
  vtkNew<vtkPiecewiseFunction> ramp;
  ramp->AddPoint(0.0, 0.0);
  ramp->AddPoint(100.0, 1.0); // VTK's magnitudes run over [0, (max - min) / 4] = [0, 100]
  property->SetLabelGradientOpacity(2, ramp);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(Range[0], 0.3);
  property->SetLabelScalarOpacity(1, opacity);
  EXPECT_TRUE(vtkRayMarchLabelMapTables::HasGradientOpacity(property));
  std::vector<float> values;
  vtkRayMarchLabelMapTables::BakeGradientOpacity(property, Range, values);
  ASSERT_EQ(values.size(), static_cast<size_t>(3 * W));
  for (int i : { 0, W / 2, W - 1 })
  {
    EXPECT_EQ(values[i], 0.0f);
    EXPECT_EQ(values[W + i], 1.0f) << "label 1 has no gradient opacity";
    EXPECT_NEAR(values[2 * W + i], static_cast<double>(i) / (W - 1), 1e-6);
  }

  // A function that is 1 everywhere changes nothing: no gradient needed for it.
  vtkNew<vtkVolumeProperty> flat;
  vtkNew<vtkPiecewiseFunction> one;
  one->AddPoint(0.0, 1.0);
  flat->SetLabelGradientOpacity(1, one);
  EXPECT_FALSE(vtkRayMarchLabelMapTables::HasGradientOpacity(flat));
}
