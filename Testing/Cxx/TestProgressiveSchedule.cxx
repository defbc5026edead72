// vtkRayMarchProgressiveRefinement, the schedule of progressive refinement (issue #18): the
// golden-ratio rotations, the frame count, convergence, restarts and the preview frame.
#include "vtkRayMarchProgressiveRefinement.h"

#include <gtest/gtest.h>

TEST(ProgressiveSchedule, RotationsAreTheGoldenRatioSequence)
{
  // r_k = fract(k phi), worked by hand: 0, 0.618034, 0.236068, 0.854102, 0.472136.
  const double expected[] = {
    0.0, 0.618033988749895, 0.23606797749979, 0.854101966249685, 0.47213595499958
  };
  for (int k = 0; k < 5; ++k)
  {
    EXPECT_NEAR(vtkRayMarchProgressiveRefinement::Rotation(k), expected[k], 1e-12) << k;
  }
}

TEST(ProgressiveSchedule, MarchesCountsConvergesAndRestarts)
{
  vtkRayMarchProgressiveRefinement schedule;
  for (int k = 0; k < 3; ++k)
  {
    const auto plan = schedule.Next(false, 3, false);
    EXPECT_EQ(plan.What, vtkRayMarchProgressiveRefinement::Kind::March) << k;
    EXPECT_EQ(plan.Clear, k == 0) << k;
    EXPECT_EQ(plan.Divisor, k + 1) << k;
    EXPECT_EQ(plan.Converges, k == 2) << k;
    EXPECT_DOUBLE_EQ(plan.Rotation, vtkRayMarchProgressiveRefinement::Rotation(k)) << k;
    schedule.Commit(plan);
    EXPECT_EQ(schedule.GetFrameCount(), k + 1);
  }
  auto plan = schedule.Next(false, 3, false);
  EXPECT_EQ(plan.What, vtkRayMarchProgressiveRefinement::Kind::Show);
  EXPECT_EQ(plan.Divisor, 3);
  EXPECT_FALSE(plan.Converges);
  schedule.Commit(plan);
  EXPECT_EQ(schedule.GetFrameCount(), 3);

  plan = schedule.Next(true, 3, false); // a change
  EXPECT_TRUE(plan.Restarted);
  EXPECT_EQ(plan.What, vtkRayMarchProgressiveRefinement::Kind::March);
  EXPECT_TRUE(plan.Clear);
  EXPECT_EQ(plan.Divisor, 1);
  schedule.Commit(plan);
  EXPECT_EQ(schedule.GetFrameCount(), 1);

  // A plan not committed (the frame failed) changes nothing; Reset restarts.
  schedule.Next(false, 3, false);
  EXPECT_EQ(schedule.GetFrameCount(), 1);
  EXPECT_FALSE(schedule.Next(false, 3, false).Restarted);
  schedule.Reset();
  EXPECT_TRUE(schedule.Next(false, 3, false).Restarted);
}

TEST(ProgressiveSchedule, PreviewComesFirstAndIsNotCounted)
{
  vtkRayMarchProgressiveRefinement schedule;
  auto plan = schedule.Next(false, 2, true);
  EXPECT_EQ(plan.What, vtkRayMarchProgressiveRefinement::Kind::Preview);
  EXPECT_TRUE(plan.Clear);
  EXPECT_EQ(plan.Divisor, 1);
  schedule.Commit(plan);
  EXPECT_EQ(schedule.GetFrameCount(), 0);
  plan = schedule.Next(false, 2, true);
  EXPECT_EQ(plan.What, vtkRayMarchProgressiveRefinement::Kind::March);
  EXPECT_TRUE(plan.Clear); // the preview is not part of the mean
  EXPECT_DOUBLE_EQ(plan.Rotation, 0.0);
  schedule.Commit(plan);
  EXPECT_EQ(schedule.GetFrameCount(), 1);
}
