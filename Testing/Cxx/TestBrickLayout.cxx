// vtkRayMarchBrickLayout: bricks that fit, own every cell exactly once, store their overlap,
// and come back to front for any camera.
#include "vtkRayMarchBrickLayout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace
{
// Whether brick `a` is drawn before `b` in `order`.
bool Before(const std::vector<int>& order, int a, int b)
{
  const auto ia = std::find(order.begin(), order.end(), a);
  const auto ib = std::find(order.begin(), order.end(), b);
  return ia < ib;
}
}

TEST(BrickLayout, BricksFitOwnEveryCellOnceAndStoreTheirOverlap)
{
  const int extent[6] = { 0, 99, -5, 34, 10, 10 }; // 100 x 40 x 1 points
  vtkRayMarchBrickLayout layout;
  std::string error;
  ASSERT_TRUE(layout.Split(extent, 32, 3, error)) << error;
  // 99 cells in at most 32 - 1 - 6 = 25 owned cells a brick: 4; 39 cells: 2; 0 cells: 1.
  EXPECT_EQ(layout.GetGrid()[0], 4);
  EXPECT_EQ(layout.GetGrid()[1], 2);
  EXPECT_EQ(layout.GetGrid()[2], 1);
  std::map<std::array<int, 3>, int> owners;
  for (const auto& brick : layout.GetBricks())
  {
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_LE(brick.Stored[2 * a + 1] - brick.Stored[2 * a] + 1, 32);
      EXPECT_GE(brick.Stored[2 * a], extent[2 * a]);
      EXPECT_LE(brick.Stored[2 * a + 1], extent[2 * a + 1]);
      // The overlap beyond a shared face, none beyond the volume's.
      const int below = brick.Owned[2 * a] == extent[2 * a] ? 0 : 3;
      const int above = brick.Owned[2 * a + 1] == extent[2 * a + 1] ? 0 : 3;
      EXPECT_EQ(brick.Owned[2 * a] - brick.Stored[2 * a], below);
      EXPECT_EQ(brick.Stored[2 * a + 1] - brick.Owned[2 * a + 1], above);
    }
    for (int i = brick.Owned[0]; i < brick.Owned[1]; ++i)
    {
      for (int j = brick.Owned[2]; j < brick.Owned[3]; ++j)
      {
        ++owners[{ { i, j, 10 } }];
      }
    }
  }
  EXPECT_EQ(owners.size(), 99u * 39u);
  for (const auto& cell : owners)
  {
    EXPECT_EQ(cell.second, 1);
  }
}

TEST(BrickLayout, AVolumeThatFitsIsOneBrick)
{
  const int extent[6] = { 0, 31, 0, 31, 0, 31 };
  vtkRayMarchBrickLayout layout;
  std::string error;
  ASSERT_TRUE(layout.Split(extent, 32, 3, error)) << error;
  ASSERT_EQ(layout.GetBricks().size(), 1u);
  EXPECT_EQ(layout.GetBricks()[0].Stored, (std::array<int, 6>{ { 0, 31, 0, 31, 0, 31 } }));
}

TEST(BrickLayout, ABrickTooSmallForItsOverlapIsRefused)
{
  const int extent[6] = { 0, 63, 0, 63, 0, 63 };
  vtkRayMarchBrickLayout layout;
  std::string error;
  EXPECT_FALSE(layout.Split(extent, 7, 3, error));
  EXPECT_NE(error.find("at least 8 points"), std::string::npos) << error;
  EXPECT_TRUE(layout.GetBricks().empty());
  EXPECT_TRUE(layout.Split(extent, 8, 3, error)) << error;
}

// Of two face neighbours, the one on the far side of their shared face from the camera is
// drawn first (perspective: the eye's side of the face; parallel: the view direction's).
TEST(BrickLayout, NeighboursComeBackToFront)
{
  const int extent[6] = { 0, 60, 0, 60, 0, 60 };
  vtkRayMarchBrickLayout layout;
  std::string error;
  ASSERT_TRUE(layout.Split(extent, 20, 2, error)) << error;
  const auto& bricks = layout.GetBricks();
  const std::vector<std::array<double, 3>> eyes = { { { -30.0, 25.0, 70.0 } },
    { { 30.0, 30.0, 30.0 } },
    { { 10.0, 200.0, -50.0 } },
    { { 59.0, 1.0, 33.0 } } };
  for (bool parallel : { false, true })
  {
    for (const auto& eye : eyes)
    {
      const auto order = layout.BackToFront(eye.data(), parallel);
      ASSERT_EQ(order.size(), bricks.size());
      for (size_t a = 0; a < bricks.size(); ++a)
      {
        for (size_t b = 0; b < bricks.size(); ++b)
        {
          for (int axis = 0; axis < 3; ++axis)
          {
            // b directly above a along `axis`, sharing the face at Owned[2 axis + 1] of a.
            auto grid = bricks[a].Grid;
            ++grid[axis];
            if (bricks[b].Grid != grid)
            {
              continue;
            }
            const double face = bricks[a].Owned[2 * axis + 1];
            // The camera sees b through the face when it is below it (or looks up).
            const bool cameraBelow = parallel ? eye[axis] > 0.0 : eye[axis] < face;
            if (parallel && eye[axis] == 0.0)
            {
              continue;
            }
            EXPECT_EQ(Before(order, static_cast<int>(b), static_cast<int>(a)), cameraBelow)
              << "eye " << eye[0] << " " << eye[1] << " " << eye[2] << " parallel " << parallel
              << " axis " << axis;
          }
        }
      }
    }
  }
}

TEST(BrickLayout, TheOverlapCoversTheGradientAndTheStepBefore)
{
  EXPECT_EQ(vtkRayMarchBrickLayout::OverlapFor(1.0, 0.5), 2);
  EXPECT_EQ(vtkRayMarchBrickLayout::OverlapFor(1.025, 1.0), 3);
  EXPECT_EQ(vtkRayMarchBrickLayout::OverlapFor(1.0, 4.5), 6);
}
