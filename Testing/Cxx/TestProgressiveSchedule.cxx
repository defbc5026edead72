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

TEST(ProgressiveSchedule, HalvingsStartANewMeanAtEachLevel)
{
  // Two frames a level, two halvings: levels 0, 1, 2 of two frames each, each level's first
  // frame clearing the sum and starting the rotations again; the sixth frame converges.
  vtkRayMarchProgressiveRefinement schedule;
  for (int frame = 0; frame < 6; ++frame)
  {
    const auto plan = schedule.Next(false, 2, false, 2);
    const int k = frame % 2;
    EXPECT_EQ(plan.What, vtkRayMarchProgressiveRefinement::Kind::March) << frame;
    EXPECT_EQ(plan.Level, frame / 2) << frame;
    EXPECT_EQ(plan.Clear, k == 0) << frame;
    EXPECT_EQ(plan.Divisor, k + 1) << frame;
    EXPECT_DOUBLE_EQ(plan.Rotation, vtkRayMarchProgressiveRefinement::Rotation(k)) << frame;
    EXPECT_EQ(plan.Converges, frame == 5) << frame;
    schedule.Commit(plan);
    EXPECT_EQ(schedule.GetLevel(), frame / 2);
    EXPECT_EQ(schedule.IsConverged(), frame == 5);
  }
  auto plan = schedule.Next(false, 2, false, 2);
  EXPECT_EQ(plan.What, vtkRayMarchProgressiveRefinement::Kind::Show);
  EXPECT_EQ(plan.Level, 2);
  EXPECT_EQ(plan.Divisor, 2);
  schedule.Commit(plan);
  EXPECT_TRUE(schedule.IsConverged());
  // A change goes back to level 0.
  plan = schedule.Next(true, 2, false, 2);
  EXPECT_EQ(plan.Level, 0);
  EXPECT_TRUE(plan.Clear);
  schedule.Commit(plan);
  EXPECT_FALSE(schedule.IsConverged());
}
