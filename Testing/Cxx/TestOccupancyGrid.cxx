// Empty-space skipping's CPU side: block ranges with their apron, and which blocks are empty.
#include "vtkRayMarchOccupancyGrid.h"

#include "vtkFloatArray.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <vector>

namespace
{
// A 20 x 9 x 1 ramp v = i (index along x): blocks of 8 along x cover i in [0, 8), [8, 16),
// [16, 20), each with one more voxel on each side.
vtkNew<vtkFloatArray> Ramp(const int dims[3])
{
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(dims[0] * dims[1] * dims[2]);
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    values->SetValue(id, static_cast<float>(id % dims[0]));
  }
  return values;
}
}

TEST(OccupancyGrid, BlockRangesIncludeTheApron)
{
  const int dims[3] = { 20, 9, 1 };
  auto values = Ramp(dims);
  const double range[2] = { 0, 19 };
  std::array<int, 3> blocks{};
  std::vector<float> minMax;
  vtkRayMarchOccupancyGrid::ComputeBlockRanges(values, dims, range, blocks, minMax);
  EXPECT_EQ(blocks[0], 3);
  EXPECT_EQ(blocks[1], 2);
  EXPECT_EQ(blocks[2], 1);
  ASSERT_EQ(minMax.size(), 2u * 6u);
  // Block 0: i in [0, 9] (apron 8, 9), block 1: [7, 17], block 2: [15, 19].
  EXPECT_FLOAT_EQ(minMax[0], 0.0f);
  EXPECT_FLOAT_EQ(minMax[1], 9.0f / 19);
  EXPECT_FLOAT_EQ(minMax[2], 7.0f / 19);
  EXPECT_FLOAT_EQ(minMax[3], 17.0f / 19);
  EXPECT_FLOAT_EQ(minMax[4], 15.0f / 19);
  EXPECT_FLOAT_EQ(minMax[5], 1.0f);
}

TEST(OccupancyGrid, EmptyOnlyWhereEveryReachableEntryIsTransparent)
{
  // A table of 10 entries, opaque only in entry 6 (densities [0.6, 0.7)).
  std::vector<float> table(40, 0.0f);
  table[4 * 6 + 3] = 0.5f;
  // Blocks over [0, 0.3], [0.45, 0.55], [0.62, 0.65], [0.85, 1.0], [0.55, 0.58]; the test
  // reaches one entry further on each side than a lookup can (rounding margin).
  const std::vector<float> minMax = {
    0.0f, 0.3f, 0.45f, 0.55f, 0.62f, 0.65f, 0.85f, 1.0f, 0.55f, 0.58f
  };
  const auto nearest = vtkRayMarchOccupancyGrid::Classify(minMax, &table, false);
  EXPECT_EQ(nearest[0], 0);
  EXPECT_EQ(nearest[1], 1); // entries 4..5 plus one each side reach 6: kept (conservative)
  EXPECT_EQ(nearest[2], 1);
  EXPECT_EQ(nearest[3], 0);
  EXPECT_EQ(nearest[4], 1);
  // Linear filtering reaches half an entry further down.
  const auto linear = vtkRayMarchOccupancyGrid::Classify(minMax, &table, true);
  EXPECT_EQ(linear[0], 0);
  EXPECT_EQ(linear[2], 1);
  EXPECT_EQ(linear[3], 0);
  // Grayscale: empty only where the density is 0 throughout.
  const std::vector<float> gray = { 0.0f, 0.0f, 0.0f, 1e-6f };
  const auto g = vtkRayMarchOccupancyGrid::Classify(gray, nullptr, false);
  EXPECT_EQ(g[0], 0);
  EXPECT_EQ(g[1], 1);
}

TEST(OccupancyGrid, NonFiniteAndConstantVolumes)
{
  const int dims[3] = { 4, 4, 4 };
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfTuples(64);
  values->Fill(3.0f);
  values->SetValue(5, std::numeric_limits<float>::quiet_NaN());
  std::array<int, 3> blocks{};
  std::vector<float> minMax;
  const double constant[2] = { 3.0, 3.0 };
  vtkRayMarchOccupancyGrid::ComputeBlockRanges(values, dims, constant, blocks, minMax);
  ASSERT_EQ(minMax.size(), 2u);
  EXPECT_EQ(minMax[0], 0.0f);
  EXPECT_EQ(minMax[1], 0.0f);
}

TEST(OccupancyGrid, ChebyshevDistanceToTheNearestOccupiedBlock)
{
  // A row of 7 blocks, block 2 occupied: |b - 2|.
  const auto row =
    vtkRayMarchOccupancyGrid::ChebyshevDistances({ 0, 0, 1, 0, 0, 0, 0 }, { { 7, 1, 1 } });
  EXPECT_EQ(row, (std::vector<unsigned char>{ 2, 1, 0, 1, 2, 3, 4 }));
  // 4 x 3 x 2 blocks, only block (0, 0, 0) occupied: max(x, y, z), the chessboard metric
  // (a diagonal step counts one).
  std::vector<unsigned char> corner(24, 0);
  corner[0] = 1;
  const auto cube = vtkRayMarchOccupancyGrid::ChebyshevDistances(corner, { { 4, 3, 2 } });
  for (int z = 0; z < 2; ++z)
  {
    for (int y = 0; y < 3; ++y)
    {
      for (int x = 0; x < 4; ++x)
      {
        EXPECT_EQ(cube[x + 4 * (y + 3 * z)], std::max(x, std::max(y, z))) << x << y << z;
      }
    }
  }
  // The nearer of two occupied blocks wins; nothing occupied: 255 everywhere (no limit).
  const auto two =
    vtkRayMarchOccupancyGrid::ChebyshevDistances({ 1, 0, 0, 0, 0, 1 }, { { 6, 1, 1 } });
  EXPECT_EQ(two, (std::vector<unsigned char>{ 0, 1, 2, 2, 1, 0 }));
  const auto none = vtkRayMarchOccupancyGrid::ChebyshevDistances({ 0, 0, 0 }, { { 3, 1, 1 } });
  EXPECT_EQ(none, (std::vector<unsigned char>{ 255, 255, 255 }));
}

TEST(OccupancyGrid, ChebyshevDistancesAreCappedAt255)
{
  // 300 blocks in a row, block 0 occupied: 254 is the largest distance stored as itself;
  // farther blocks hold 255, and every block within 254 of them is empty, as a leap assumes.
  std::vector<unsigned char> occupied(300, 0);
  occupied[0] = 1;
  const auto d = vtkRayMarchOccupancyGrid::ChebyshevDistances(occupied, { { 300, 1, 1 } });
  EXPECT_EQ(d[254], 254);
  EXPECT_EQ(d[255], 255);
  EXPECT_EQ(d[299], 255);
}

TEST(OccupancyGrid, LeapsPayWhereTheEmptyBlocksHoldASampleABlock)
{
  // E B / step >= 1, B = 8: at a 4-voxel step half the blocks must be empty, at 1 voxel an
  // eighth; nothing to leap never pays.
  using Grid = vtkRayMarchOccupancyGrid;
  EXPECT_TRUE(Grid::LeapsPay(0.5, 4.0));
  EXPECT_FALSE(Grid::LeapsPay(0.49, 4.0));
  EXPECT_FALSE(Grid::LeapsPay(0.203, 4.0)); // the trunk CT under ct-bone-skin
  EXPECT_FALSE(Grid::LeapsPay(0.203, 2.0));
  EXPECT_TRUE(Grid::LeapsPay(0.203, 1.0));
  EXPECT_TRUE(Grid::LeapsPay(0.541, 4.0)); // the head CT
  EXPECT_TRUE(Grid::LeapsPay(0.125, 1.0));
  EXPECT_FALSE(Grid::LeapsPay(0.0, 0.01));
}
