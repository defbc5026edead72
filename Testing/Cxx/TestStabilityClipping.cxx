// Stability family "clipping": coincident planes, planes parallel to the view rays, planes
// removing everything, a plane with a zero (or NaN) normal, the camera on a plane; the camera
// inside the volume and exactly on a face.
#include "TestStabilityCommon.h"

#include "vtkRayMarchImageMetrics.h"

#include <limits>

using namespace stability;

namespace
{
vtkSmartPointer<vtkPlane> Plane(double ox, double oy, double oz, double nx, double ny, double nz)
{
  auto plane = vtkSmartPointer<vtkPlane>::New();
  plane->SetOrigin(ox, oy, oz);
  plane->SetNormal(nx, ny, nz);
  return plane;
}

// World x of the centre of pixel column `x` (any row), through the renderer's camera.
double WorldX(vtkRenderer* renderer, int x, int y)
{
  renderer->SetDisplayPoint(x + 0.5, y + 0.5, 0.5);
  renderer->DisplayToWorld();
  const double* w = renderer->GetWorldPoint();
  return w[0] / w[3];
}
}

TEST(Clipping, CoincidentPlanes)
{
  auto image = Phantom(32);
  Scene scene(image, 48);
  scene.Ramp(image->GetScalarRange(), 0.2);
  const Frame unclipped = Checked(scene, "unclipped");
  // The same plane twice cuts as it does once.
  auto a = Plane(15.3, 15.5, 15.5, 1.0, 0.2, 0.0);
  auto b = Plane(15.3, 15.5, 15.5, 1.0, 0.2, 0.0);
  scene.Mapper->VTKCompatibleOff(); // planes exactly where they are (VTK moves them)
  scene.Mapper->AddClippingPlane(a);
  const Frame once = Checked(scene, "one plane");
  scene.Mapper->AddClippingPlane(b);
  const Frame twice = CheckedAlongRays(scene, "the same plane twice", 128);
  EXPECT_LE(MaxDifference(once, twice), 1e-6);
  EXPECT_GT(Coverage(once), 0.05);
  // Opposite normals through the same point keep only the plane itself: nothing.
  scene.Mapper->RemoveAllClippingPlanes();
  scene.Mapper->AddClippingPlane(a);
  scene.Mapper->AddClippingPlane(Plane(15.3, 15.5, 15.5, -1.0, -0.2, 0.0));
  EXPECT_EQ(Coverage(CheckedAlongRays(scene, "opposite coincident planes", 64)), 0.0);
  // A plane on the box's face x = 0: facing in it keeps everything, facing out nothing.
  scene.Mapper->RemoveAllClippingPlanes();
  scene.Mapper->AddClippingPlane(Plane(0.0, 0.0, 0.0, 1.0, 0.0, 0.0));
  EXPECT_LE(MaxDifference(Checked(scene, "plane on a face, inwards"), unclipped), Level);
  scene.Mapper->RemoveAllClippingPlanes();
  scene.Mapper->AddClippingPlane(Plane(0.0, 0.0, 0.0, -1.0, 0.0, 0.0));
  EXPECT_EQ(Coverage(Checked(scene, "plane on a face, outwards")), 0.0);
  EXPECT_EQ(scene.Log->Errors, "");
}

TEST(Clipping, PlaneParallelToTheViewRays)
{
  // Parallel rays along -z, the plane x = 15.3 with normal +x (parallel to every ray): left of
  // it nothing, right of it exactly the unclipped frame. Then perspective, the plane through
  // the eye containing the view direction: the same split about the centre column.
  auto image = Phantom(32);
  std::string figures;
  for (bool parallel : { true, false })
  {
    Scene scene(image, 48);
    scene.Ramp(image->GetScalarRange(), 0.2);
    // The filtered table lookup, continuous in the density: a nearest (refined) lookup jumps
    // by up to 1/32 of a table step where a sample's position moves by float rounding (the
    // kept side then differed by 5.6e-6), which is not the plane's doing.
    scene.Mapper->SetTableLookup(vtkRayMarchVolumeMapper::TABLE_LOOKUP_FILTERED);
    double cut = 15.3;
    if (parallel)
    {
      scene.LookAlong(2, -1, 18.0);
    }
    else
    {
      vtkCamera* camera = scene.Renderer->GetActiveCamera();
      camera->SetFocalPoint(15.5, 15.5, 15.5);
      camera->SetPosition(15.5, 15.5, 90.0);
      camera->SetViewUp(0, 1, 0);
      scene.Renderer->ResetCameraClippingRange();
      cut = 15.5;
    }
    const Frame unclipped = Checked(scene, "unclipped");
    scene.Mapper->AddClippingPlane(Plane(cut, 0.0, 0.0, 1.0, 0.0, 0.0));
    const Frame clipped = CheckedAlongRays(scene, parallel ? "parallel" : "perspective", 128);
    double worstKept = 0.0, worstRemoved = 0.0;
    const int y = clipped.Height / 2;
    for (int x = 0; x < clipped.Width; ++x)
    {
      // The pixel's ray at the volume's depth (perspective: its x there).
      const double wx = WorldX(scene.Renderer, x, y);
      const double side = parallel ? wx - cut : (x + 0.5) - clipped.Width / 2.0;
      if (std::abs(side) < (parallel ? 0.2 : 0.6))
      {
        continue;
      }
      for (int row = 0; row < clipped.Height; ++row)
      {
        for (int c = 0; c < 4; ++c)
        {
          const double got = clipped.At(x, row, c);
          if (side < 0)
          {
            worstRemoved = std::max(worstRemoved, std::abs(got));
          }
          else
          {
            worstKept = std::max(worstKept, std::abs(got - unclipped.At(x, row, c)));
          }
        }
      }
    }
    EXPECT_EQ(worstRemoved, 0.0) << (parallel ? "parallel" : "perspective");
    EXPECT_LE(worstKept, 1e-6) << (parallel ? "parallel" : "perspective");
    figures += std::string(parallel ? " parallel" : " perspective") + ": removed side max " +
      Fmt(worstRemoved) + ", kept side max |difference| " + Fmt(worstKept) + ";";
  }
  Report("plane parallel to the rays:" + figures);
}

TEST(Clipping, PlanesRemovingEverything)
{
  auto image = Phantom(32);
  Scene scene(image, 32);
  scene.Ramp(image->GetScalarRange(), 0.2);
  for (int count : { 1, 8 })
  {
    scene.Mapper->RemoveAllClippingPlanes();
    for (int i = 0; i < count; ++i)
    {
      scene.Mapper->AddClippingPlane(Plane(100.0 + i, 0.0, 0.0, 1.0, 0.1 * i, 0.0));
    }
    const Frame frame = CheckedAlongRays(scene, std::to_string(count) + " planes beyond", 16);
    EXPECT_EQ(Coverage(frame), 0.0);
    EXPECT_EQ(scene.Log->Errors, "");
  }
  // The wedge: both planes' removed sides cover the box.
  scene.Mapper->RemoveAllClippingPlanes();
  scene.Mapper->AddClippingPlane(Plane(100.0, 0.0, 0.0, 1.0, 0.0, 0.0));
  scene.Mapper->AddClippingPlane(Plane(0.0, 100.0, 0.0, 0.0, 1.0, 0.0));
  scene.Mapper->SetClipMode(vtkRayMarchVolumeMapper::CLIP_WEDGE);
  EXPECT_EQ(Coverage(CheckedAlongRays(scene, "wedge removing all", 16)), 0.0);
  scene.Mapper->SetClipMode(vtkRayMarchVolumeMapper::CLIP_ALL_PLANES);
  // A ninth plane is refused.
  scene.Mapper->RemoveAllClippingPlanes();
  for (int i = 0; i < 9; ++i)
  {
    scene.Mapper->AddClippingPlane(Plane(-100.0 - i, 0.0, 0.0, 1.0, 0.0, 0.0));
  }
  const Frame nine = Checked(scene, "nine planes");
  EXPECT_NE(scene.Log->Errors.find("at most 8 clipping planes"), std::string::npos)
    << scene.Log->Errors;
  EXPECT_EQ(Coverage(nine), 0.0);
}

TEST(Clipping, ZeroOrNaNNormal)
{
  // A plane with normal (0, 0, 0) (vtkPlane does not normalize) or NaN: it has no side. The
  // mapper keeps everything (every test against the plane is false), draws no NaN and says
  // nothing: documented in docs/stability.md. Either an error or the unclipped frame passes.
  auto image = Phantom(32);
  Scene scene(image, 32);
  scene.Ramp(image->GetScalarRange(), 0.2);
  const Frame unclipped = Checked(scene, "unclipped");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::string figures;
  for (double n : { 0.0, nan })
  {
    scene.Mapper->RemoveAllClippingPlanes();
    scene.Log->Clear();
    scene.Mapper->AddClippingPlane(Plane(15.5, 15.5, 15.5, n, n, n));
    const Frame frame = CheckedAlongRays(scene, "normal " + Fmt(n), 128);
    const bool refused = scene.Log->Errors.find("normal") != std::string::npos;
    EXPECT_TRUE(refused || MaxDifference(frame, unclipped) <= 1e-6)
      << "normal " << n << ": neither refused nor ignored";
    // vtkGPUVolumeRayCastMapper with the same plane.
    auto vtk = VTKMapper(image, 0.5);
    vtk->AddClippingPlane(scene.Mapper->GetClippingPlanes()->GetItem(0));
    Frame theirs = scene.FloatWith(vtk);
    figures += "\n  normal (" + Fmt(n) + ", " + Fmt(n) + ", " + Fmt(n) + "): ours " +
      (refused ? "refused" : "keeps everything") + " (max difference to unclipped " +
      Fmt(MaxDifference(frame, unclipped)) + ", errors '" + scene.Log->Errors +
      "'); vtkGPUVolumeRayCastMapper: non-finite " + std::to_string(NonFinite(theirs)) +
      ", coverage " + Fmt(Coverage(theirs), 3) + " (unclipped " + Fmt(Coverage(unclipped), 3) + ")";
  }
  Report("degenerate plane normals:" + figures);
}

TEST(Clipping, CameraOnAPlane)
{
  // Planes through the eye: facing the view direction keeps all the volume (in front), facing
  // back removes it all, an oblique one cuts it.
  auto image = Phantom(32);
  Scene scene(image, 48);
  scene.Ramp(image->GetScalarRange(), 0.2);
  const Frame unclipped = Checked(scene, "unclipped");
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  double eye[3], dop[3];
  camera->GetPosition(eye);
  camera->GetDirectionOfProjection(dop);
  scene.Mapper->AddClippingPlane(Plane(eye[0], eye[1], eye[2], dop[0], dop[1], dop[2]));
  EXPECT_LE(MaxDifference(CheckedAlongRays(scene, "eye plane, forwards", 128), unclipped), Level);
  scene.Mapper->RemoveAllClippingPlanes();
  scene.Mapper->AddClippingPlane(Plane(eye[0], eye[1], eye[2], -dop[0], -dop[1], -dop[2]));
  EXPECT_EQ(Coverage(CheckedAlongRays(scene, "eye plane, backwards", 16)), 0.0);
  scene.Mapper->RemoveAllClippingPlanes();
  // Through the eye and the focal point: the plane contains the central ray.
  double up[3], right[3];
  camera->GetViewUp(up);
  vtkMath::Cross(dop, up, right);
  scene.Mapper->AddClippingPlane(Plane(eye[0], eye[1], eye[2], right[0], right[1], right[2]));
  const Frame oblique = CheckedAlongRays(scene, "eye plane, oblique", 128);
  EXPECT_GT(Coverage(oblique), 0.0);
  EXPECT_LT(Coverage(oblique), Coverage(unclipped));
  EXPECT_EQ(scene.Log->Errors, "");
}

TEST(Clipping, CameraInsideTheVolumeAndOnAFace)
{
  // The camera at the centre of the phantom, and exactly on its face z = 31 looking in, out
  // and along the face; bounded, and as vtkGPUVolumeRayCastMapper draws them.
  auto image = Phantom(32);
  struct View
  {
    const char* Name;
    double Eye[3];
    double Focal[3];
  };
  const View views[] = { { "inside", { 15.5, 15.5, 15.5 }, { 15.5, 15.5, 0.0 } },
    { "on the face, looking in", { 15.5, 15.5, 31.0 }, { 15.5, 15.5, 0.0 } },
    { "on the face, looking out", { 15.5, 15.5, 31.0 }, { 15.5, 15.5, 60.0 } },
    { "on the face, looking along it", { 15.5, 15.5, 31.0 }, { 40.0, 15.5, 31.0 } } };
  std::string figures;
  for (const View& view : views)
  {
    Scene scene(image, 48);
    scene.Ramp(image->GetScalarRange(), 0.2);
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(view.Eye);
    camera->SetFocalPoint(view.Focal);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(60);
    scene.Renderer->ResetCameraClippingRange();
    const Frame ours = CheckedAlongRays(scene, view.Name, 128);
    EXPECT_EQ(scene.Log->Errors, "") << view.Name;
    const auto ours8 = scene.Capture();
    auto vtk = VTKMapper(image, 0.5);
    scene.Others.emplace_back(vtk);
    scene.Volume->SetMapper(vtk);
    const auto theirs8 = scene.Capture();
    scene.Volume->SetMapper(scene.Mapper);
    const auto m = vtkRayMarchImageMetrics::Compare(ours8, theirs8);
    figures += "\n  " + std::string(view.Name) + ": coverage " + Fmt(Coverage(ours), 3) +
      "; vs vtkGPUVolumeRayCastMapper " + vtkRayMarchImageMetrics::Format(m);
    if (std::string(view.Name) == "on the face, looking out")
    {
      EXPECT_EQ(Coverage(ours), 0.0);
    }
    else
    {
      EXPECT_GT(Coverage(ours), 0.2) << view.Name;
      EXPECT_GE(m.PSNR, 35.0) << view.Name;
    }
  }
  Report("camera inside and on a face:" + figures);
}
