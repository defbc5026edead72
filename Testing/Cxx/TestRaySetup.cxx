// Ray set-up: texel-centre convention, the box, the composed matrices and the planes.
#include "vtkRayMarchRaySetup.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"

#include <gtest/gtest.h>

#include <array>

namespace
{
vtkNew<vtkImageData> Grid(const int dims[3], const double spacing[3], const double origin[3])
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetSpacing(spacing[0], spacing[1], spacing[2]);
  image->SetOrigin(origin[0], origin[1], origin[2]);
  return image;
}

void LookAtBox(vtkCamera* camera, const double center[3], double distance)
{
  camera->SetFocalPoint(center[0], center[1], center[2]);
  camera->SetPosition(center[0] + 0.3 * distance, center[1] - distance, center[2] + 0.2 * distance);
  camera->SetViewUp(0, 0, 1);
  camera->SetClippingRange(0.1 * distance, 3 * distance);
}
}

TEST(RaySetup, TexelCentresAndTheBox)
{
  const int dims[3] = { 10, 20, 5 };
  const double spacing[3] = { 0.5, 2.0, 3.0 };
  const double origin[3] = { -4, 7, 100 };
  auto image = Grid(dims, spacing, origin);
  vtkNew<vtkMatrix4x4> identity;
  vtkNew<vtkCamera> camera;
  const double center[3] = { -4 + 2.25, 7 + 19, 100 + 6 };
  LookAtBox(camera, center, 100);
  vtkRayMarchRaySetup rays;
  ASSERT_TRUE(rays.Compute(image, identity, camera, 1.0, nullptr));
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_DOUBLE_EQ(rays.BoxMinTC[a], 0.5 / dims[a]);
    EXPECT_DOUBLE_EQ(rays.BoxMaxTC[a], 1.0 - 0.5 / dims[a]);
  }
  // Point (i, j, k) sits at the centre of its texel, (i + 0.5) / N.
  const int ijk[3] = { 3, 17, 4 };
  const std::array<double, 3> mc = { origin[0] + ijk[0] * spacing[0],
    origin[1] + ijk[1] * spacing[1],
    origin[2] + ijk[2] * spacing[2] };
  const auto tc = vtkRayMarchRaySetup::TransformPoint(rays.MCToTC, mc);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(tc[a], (ijk[a] + 0.5) / dims[a], 1e-12);
  }
  // The diagonal of the point box.
  EXPECT_NEAR(rays.BoxDiagonalMC, std::sqrt(4.5 * 4.5 + 38.0 * 38.0 + 12.0 * 12.0), 1e-9);
  // TC -> MC lengths: one texel along x is one spacing times N / N.
  EXPECT_NEAR(rays.TCToMC[0], dims[0] * spacing[0], 1e-12);
  EXPECT_NEAR(rays.TCToMC[4], dims[1] * spacing[1], 1e-12);
  EXPECT_NEAR(rays.TCToMC[8], dims[2] * spacing[2], 1e-12);
}

TEST(RaySetup, NDCToTCInvertsTheCameraEvenFarFromTheOrigin)
{
  const int dims[3] = { 16, 16, 16 };
  const double spacing[3] = { 1, 1, 1 };
  const double origin[3] = { 1e6, -1e6, 1e6 };
  auto image = Grid(dims, spacing, origin);
  vtkNew<vtkMatrix4x4> modelToWorld;
  modelToWorld->SetElement(0, 3, 25.0); // a translated volume
  vtkNew<vtkCamera> camera;
  const double center[3] = { 1e6 + 25 + 7.5, -1e6 + 7.5, 1e6 + 7.5 };
  LookAtBox(camera, center, 60);
  vtkRayMarchRaySetup rays;
  ASSERT_TRUE(rays.Compute(image, modelToWorld, camera, 1.5, nullptr));
  // Project a world point with the camera, come back through NDCToTC.
  const double world[4] = { 1e6 + 25 + 3, -1e6 + 11, 1e6 + 5, 1 };
  double ndc[4];
  camera->GetCompositeProjectionTransformMatrix(1.5, -1, 1)->MultiplyPoint(world, ndc);
  const auto tc = vtkRayMarchRaySetup::TransformPoint(
    rays.NDCToTC, { ndc[0] / ndc[3], ndc[1] / ndc[3], ndc[2] / ndc[3] });
  EXPECT_NEAR(tc[0], (3 + 0.5) / 16, 1e-6);
  EXPECT_NEAR(tc[1], (11 + 0.5) / 16, 1e-6);
  EXPECT_NEAR(tc[2], (5 + 0.5) / 16, 1e-6);
  // The box is in front of the camera: its projection lies within the viewport.
  EXPECT_GT(rays.ScreenRectNDC[0], -1.0);
  EXPECT_LT(rays.ScreenRectNDC[2], 1.0);
  EXPECT_EQ(rays.NearCapNDC, -1.0);
}

TEST(RaySetup, CameraInsideTheBoxCoversTheViewportAndPushesTheNearPlane)
{
  const int dims[3] = { 32, 32, 32 };
  const double spacing[3] = { 1, 1, 1 };
  const double origin[3] = { 0, 0, 0 };
  auto image = Grid(dims, spacing, origin);
  vtkNew<vtkMatrix4x4> identity;
  vtkNew<vtkCamera> camera;
  camera->SetPosition(15, 10, 15);
  camera->SetFocalPoint(15, 20, 15);
  camera->SetClippingRange(0.5, 100.5);
  vtkRayMarchRaySetup rays;
  ASSERT_TRUE(rays.Compute(image, identity, camera, 1.0, nullptr));
  EXPECT_EQ(rays.ScreenRectNDC[0], -1.0);
  EXPECT_EQ(rays.ScreenRectNDC[3], 1.0);
  // The cap lies 0.001 (far - near) = 0.1 beyond the near plane: depth 0.6 in NDC.
  double cap[4] = { 15, 10.6, 15, 1 }, ndc[4];
  camera->GetCompositeProjectionTransformMatrix(1.0, -1, 1)->MultiplyPoint(cap, ndc);
  EXPECT_NEAR(rays.NearCapNDC, ndc[2] / ndc[3], 1e-9);
  EXPECT_GT(rays.NearCapNDC, -1.0);
}

TEST(RaySetup, ClippingPlanesKeepTheSideTheNormalPointsTo)
{
  const int dims[3] = { 11, 11, 11 };
  const double spacing[3] = { 1, 1, 1 };
  const double origin[3] = { 0, 0, 0 };
  auto image = Grid(dims, spacing, origin);
  vtkNew<vtkMatrix4x4> modelToWorld;
  modelToWorld->SetElement(1, 3, -3.0);
  vtkNew<vtkCamera> camera;
  const double center[3] = { 5, 2, 5 };
  LookAtBox(camera, center, 50);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(4, 0, 0); // world x = 4
  plane->SetNormal(1, 0, 0);
  vtkNew<vtkPlaneCollection> planes;
  planes->AddItem(plane);
  vtkRayMarchRaySetup rays;
  ASSERT_TRUE(rays.Compute(image, modelToWorld, camera, 1.0, planes));
  ASSERT_EQ(rays.ClippingPlanesTC.size(), 1u);
  const auto& p = rays.ClippingPlanesTC[0];
  auto value = [&](double x)
  {
    const auto tc = vtkRayMarchRaySetup::TransformPoint(rays.MCToTC, { x, 5, 5 });
    return p[0] * tc[0] + p[1] * tc[1] + p[2] * tc[2] + p[3];
  };
  EXPECT_GT(value(6), 0.0); // kept
  EXPECT_LT(value(2), 0.0); // removed
  EXPECT_NEAR(value(4), 0.0, 1e-12);
}
