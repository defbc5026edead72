// Stability family "camera": field of view 1 and 170 degrees, the near plane inside the
// volume, parallel projection with rays exactly along each axis (and pixel rays exactly on
// the box's faces).
#include "TestStabilityCommon.h"

#include "vtkRayMarchImageMetrics.h"

using namespace stability;

namespace
{
const double White[3] = { 1.0, 1.0, 1.0 };

// vtkRenderer::ResetCamera sets the view angle back to 30 degrees: place the camera as it
// does (distance r / sin(angle / 2), r the bounds' radius) for `angle`.
void ResetCameraForAngle(vtkRenderer* renderer, double angle)
{
  renderer->ResetCamera();
  double bounds[6];
  renderer->ComputeVisiblePropBounds(bounds);
  const double radius = 0.5 *
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetViewAngle(angle);
  // (vtkCamera::SetDistance moves the focal point; the camera is what must move.)
  const double distance = radius / std::sin(vtkMath::RadiansFromDegrees(angle) / 2.0);
  double focal[3], dop[3];
  camera->GetFocalPoint(focal);
  camera->GetDirectionOfProjection(dop);
  camera->SetPosition(
    focal[0] - distance * dop[0], focal[1] - distance * dop[1], focal[2] - distance * dop[2]);
  renderer->ResetCameraClippingRange();
}

// 8-bit comparison of our mapper and vtkGPUVolumeRayCastMapper in the scene as it is.
vtkRayMarchImageMetrics::Result CompareWithVTK(Scene& scene, vtkImageData* image, double step)
{
  const auto ours = scene.Capture();
  auto vtk = VTKMapper(image, step);
  scene.Others.emplace_back(vtk);
  scene.Volume->SetMapper(vtk);
  const auto theirs = scene.Capture();
  scene.Volume->SetMapper(scene.Mapper);
  return vtkRayMarchImageMetrics::Compare(ours, theirs);
}
}

TEST(Camera, FieldOfViewOneAndOneHundredSeventyDegrees)
{
  // A uniform block of 16^3 points (15 units); the camera on the z axis through its centre,
  // reset for the view angle (distance r / sin(angle / 2): 115 r at 1 degree, 1.004 r at 170).
  // An odd window puts a pixel centre on the axis: its ray crosses 15 units, 21 samples of
  // step 0.7, alpha 1 - (1 - a)^(21 * 0.7). And the phantom against vtkGPUVolumeRayCastMapper.
  auto block = Constant(16, 16, 16, 5.0);
  auto phantom = Phantom(32);
  const double a = 0.05;
  std::string figures;
  for (double angle : { 1.0, 170.0 })
  {
    Scene scene(block, 33);
    scene.Uniform(White, a);
    scene.Mapper->SetSampleDistance(0.7);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetFocalPoint(7.5, 7.5, 7.5);
    camera->SetPosition(7.5, 7.5, 50.0);
    camera->SetViewUp(0, 1, 0);
    ResetCameraForAngle(scene.Renderer, angle);
    const std::string label = "view angle " + Fmt(angle);
    const Frame frame = CheckedAlongRays(scene, label, 64);
    const double expected = 1.0 - std::pow(1.0 - a, 21 * 0.7);
    EXPECT_NEAR(frame.Alpha(16, 16), expected, 1e-5) << label;
    EXPECT_EQ(scene.Log->Errors, "") << label;
    Frame theirs = scene.FloatWith(VTKMapper(block, 0.7));
    EXPECT_EQ(NonFinite(theirs), 0u);

    Scene other(phantom, 48);
    other.Ramp(phantom->GetScalarRange(), 0.1);
    if (angle < 90.0)
    {
      ResetCameraForAngle(other.Renderer, angle);
      other.Renderer->GetActiveCamera()->Azimuth(25);
      other.Renderer->GetActiveCamera()->Elevation(15);
    }
    else
    {
      // Inside the box, two units in front of the body (z = 29.45): the body fills what
      // it can of the frame (its silhouette spans about 35 degrees of the 170).
      vtkCamera* wide = other.Renderer->GetActiveCamera();
      wide->SetFocalPoint(15.5, 15.5, 15.5);
      wide->SetPosition(17.0, 16.0, 31.5);
      wide->SetViewUp(0, 1, 0);
      wide->SetViewAngle(angle);
    }
    other.Renderer->ResetCameraClippingRange();
    const Frame wideFrame = CheckedAlongRays(other, label + " phantom", 256);
    EXPECT_GT(Coverage(wideFrame), angle < 90.0 ? 0.15 : 0.02) << label;
    const Frame vtkFrame = other.FloatWith(VTKMapper(phantom, 0.5));
    const double versus = MaxDifference(wideFrame, vtkFrame);
    EXPECT_LE(versus, 2 * Level) << label;
    figures += "\n  " + label + ": centre alpha " + Fmt(frame.Alpha(16, 16), 7) + " (exact " +
      Fmt(expected, 7) + "; vtkGPUVolumeRayCastMapper " + Fmt(theirs.Alpha(16, 16), 7) +
      "), camera distance " + Fmt(camera->GetDistance(), 5) + " (view angle " +
      Fmt(camera->GetViewAngle()) + "); phantom: coverage " + Fmt(Coverage(wideFrame), 3) +
      ", max |ours - vtkGPUVolumeRayCastMapper| " + Fmt(versus * 255, 3) + "/255";
  }
  Report("field of view:" + figures);
}

TEST(Camera, NearPlaneInsideTheVolume)
{
  // The camera outside the phantom, the near plane through its middle: rays start on the near
  // plane pushed in by max(0.001 (far - near), 1.19e-4), as VTK does; so the frame equals the
  // one with the near plane in front of the volume and a clipping plane on that pushed-in
  // plane (normal along the view direction), to 1/255. And as vtkGPUVolumeRayCastMapper.
  auto image = Phantom(32);
  Scene scene(image, 48);
  scene.Ramp(image->GetScalarRange(), 0.2);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(15.5, 15.5, 15.5);
  camera->SetPosition(15.5 + 40.0, 15.5 + 20.0, 15.5 + 50.0);
  camera->SetViewUp(0, 1, 0);
  const double distance = camera->GetDistance();
  const double range[2] = { distance - 3.0, distance + 60.0 };
  camera->SetClippingRange(range[0], range[1]);
  const Frame cut = CheckedAlongRays(scene, "near plane inside", 256);
  EXPECT_EQ(scene.Log->Errors, "");
  const auto m = CompareWithVTK(scene, image, 0.5);
  double eye[3], dop[3];
  camera->GetPosition(eye);
  camera->GetDirectionOfProjection(dop);
  const double cap = range[0] + std::max(0.001 * (range[1] - range[0]), 1.1920929e-4);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(eye[0] + cap * dop[0], eye[1] + cap * dop[1], eye[2] + cap * dop[2]);
  plane->SetNormal(dop);
  // The exact plane (VTKCompatible moves planes towards the faces by up to half a voxel; the
  // near cap it does not move, so the two frames match only where both are exact).
  scene.Mapper->VTKCompatibleOff();
  const Frame cutExact = CheckedAlongRays(scene, "near plane inside, exact model", 256);
  scene.Mapper->AddClippingPlane(plane);
  camera->SetClippingRange(1.0, range[1]);
  const Frame clipped = Checked(scene, "near plane in front, clipping plane inside");
  EXPECT_LE(MaxDifference(cutExact, clipped), Level);
  EXPECT_GT(Coverage(cut), 0.2);
  EXPECT_GE(m.PSNR, 40.0);
  Report("near plane inside the volume (exact model): vs the clipping plane at the same depth " +
    Fmt(MaxDifference(cutExact, clipped) * 255, 3) + "/255; vs vtkGPUVolumeRayCastMapper " +
    vtkRayMarchImageMetrics::Format(m));
}

TEST(Camera, ParallelProjectionAlongEachAxis)
{
  // A uniform block of 9^3 points (box [0, 8]^3), parallel rays along +-x, +-y, +-z: every ray
  // is parallel to four faces (the slab test's zero direction components). An odd window and
  // half-unit pixels put pixel rays exactly on the faces x = 0 and x = 8 (and y): they must be
  // either missed or the interior value, never NaN. Interior rays: 11 samples of step 0.7.
  auto block = Constant(9, 9, 9, 5.0);
  const double a = 0.1;
  const double interior = 1.0 - std::pow(1.0 - a, 11 * 0.7);
  std::string figures;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int sign : { -1, 1 })
    {
      Scene scene(block, 33);
      scene.Uniform(White, a);
      scene.Mapper->SetSampleDistance(0.7);
      scene.LookAlong(axis, sign, 33 * 0.5 / 2.0, 30.0);
      const std::string label = "axis " + std::to_string(axis) + (sign > 0 ? " +" : " -");
      const Frame frame = CheckedAlongRays(scene, label, 16);
      int onFace = 0, inside = 0;
      double worst = 0.0;
      for (int y = 0; y < frame.Height; ++y)
      {
        for (int x = 0; x < frame.Width; ++x)
        {
          // Pixel centre offset from the focal point in units: (x - 16) / 2.
          const int u = std::abs(x - 16), v = std::abs(y - 16);
          const double alpha = frame.Alpha(x, y);
          if (u < 8 && v < 8)
          {
            ++inside;
            worst = std::max(worst, std::abs(alpha - interior));
          }
          else if ((u == 8 && v <= 8) || (v == 8 && u <= 8))
          {
            ++onFace;
            EXPECT_TRUE(alpha == 0.0f || std::abs(alpha - interior) < 1e-5)
              << label << " face pixel (" << x << ", " << y << ") alpha " << alpha;
          }
          else
          {
            EXPECT_EQ(alpha, 0.0f) << label << " outside pixel (" << x << ", " << y << ")";
          }
        }
      }
      EXPECT_LE(worst, 1e-5) << label;
      figures += " " + label + ": max |interior - exact| " + Fmt(worst, 3) + ";";
      (void)onFace;
      (void)inside;
    }
  }
  Report("parallel rays along the axes (exact " + Fmt(interior, 7) + "):" + figures);
  // The phantom along z against vtkGPUVolumeRayCastMapper.
  auto phantom = Phantom(32);
  Scene scene(phantom, 48);
  scene.Ramp(phantom->GetScalarRange(), 0.1);
  scene.LookAlong(2, -1, 17.0);
  CheckedAlongRays(scene, "phantom along -z", 128);
  const auto m = CompareWithVTK(scene, phantom, 0.5);
  EXPECT_GE(m.PSNR, 40.0);
  Report("phantom, parallel along -z, vs vtkGPUVolumeRayCastMapper: " +
    vtkRayMarchImageMetrics::Format(m));
}
