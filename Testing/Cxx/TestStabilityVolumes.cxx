// Stability family "volumes": 1x1x1, a single slice, 2x2x2, non-power-of-two, the largest 3D
// texture along one axis and one voxel beyond, spacing from 1e-6 to 1e6, anisotropy 1:20, an
// origin at 1e6, and a mirror through the prop matrix or the image's direction.
#include "TestStabilityCommon.h"

#include "vtkMatrix3x3.h"
#include "vtkRayMarchImageMetrics.h"

using namespace stability;

namespace
{
const double White[3] = { 1.0, 1.0, 1.0 };

// Alpha of the frame's centre pixel (the mean of the four around the centre).
double CentreAlpha(const Frame& frame)
{
  const int x = frame.Width / 2, y = frame.Height / 2;
  return 0.25 *
    (frame.Alpha(x, y) + frame.Alpha(x - 1, y) + frame.Alpha(x, y - 1) + frame.Alpha(x - 1, y - 1));
}

// The alpha of n samples of opacity a per unit, step ds: 1 - (1 - a)^(n ds).
double Expected(double a, int n, double step)
{
  return 1.0 - std::pow(1.0 - a, n * step);
}

// Copy `from`'s camera into `to`, moved by `offset`.
void CopyCamera(vtkCamera* from, vtkCamera* to, const double offset[3])
{
  double p[3], f[3];
  from->GetPosition(p);
  from->GetFocalPoint(f);
  for (int a = 0; a < 3; ++a)
  {
    p[a] += offset[a];
    f[a] += offset[a];
  }
  to->SetPosition(p);
  to->SetFocalPoint(f);
  to->SetViewUp(from->GetViewUp());
  to->SetViewAngle(from->GetViewAngle());
  to->SetParallelProjection(from->GetParallelProjection());
  to->SetParallelScale(from->GetParallelScale());
  to->SetClippingRange(from->GetClippingRange());
}
}

TEST(Volumes, OneVoxel)
{
  // 1 x 1 x 1: the box is the voxel's cell, [-0.5, 0.5]^3, density 0 (a constant volume),
  // coloured by the transfer function at the one value. Along z the chord is 1: at step 0.3
  // three samples (clipping range set wide, see the next test for the automatic one).
  auto image = Constant(1, 1, 1, 42.0);
  Scene scene(image, 32);
  scene.Uniform(White, 0.5);
  scene.Mapper->SetSampleDistance(0.3);
  scene.LookAlong(2, -1, 1.0, 5.0);
  scene.Renderer->GetActiveCamera()->SetClippingRange(1.0, 10.0);
  Frame frame = CheckedAlongRays(scene, "1x1x1", 8);
  EXPECT_EQ(scene.Log->Errors, "");
  EXPECT_NEAR(CentreAlpha(frame), Expected(0.5, 3, 0.3), 1e-5);
  scene.Renderer->GetActiveCamera()->ParallelProjectionOff();
  scene.Renderer->GetActiveCamera()->Azimuth(35);
  scene.Renderer->GetActiveCamera()->Elevation(20);
  scene.Renderer->GetActiveCamera()->SetClippingRange(1.0, 10.0);
  Frame oblique = CheckedAlongRays(scene, "1x1x1 oblique", 8);
  EXPECT_GT(Coverage(oblique), 0.05);
  Frame theirs = scene.FloatWith(VTKMapper(image, 0.3));
  EXPECT_EQ(theirs.GLError, static_cast<unsigned int>(GL_NO_ERROR));
  EXPECT_EQ(NonFinite(theirs), 0u);
  Report("1x1x1: centre alpha " + Fmt(CentreAlpha(frame)) + " (expected " +
    Fmt(Expected(0.5, 3, 0.3)) + "); oblique coverage ours " + Fmt(Coverage(oblique), 3) +
    ", vtkGPUVolumeRayCastMapper " + Fmt(Coverage(theirs), 3));
}

TEST(Volumes, OneVoxelThickBoxIsInsideTheAutomaticClippingRange)
{
  // A dimension of 1 gets a box one voxel thick, but the mapper's bounds (vtkVolumeMapper's,
  // the points' bounds) are flat there: vtkRenderer::ResetCameraClippingRange then puts the
  // near and far planes inside the slab and cuts the rays. With the automatic range the
  // frame must be the one with a wide range.
  auto voxel = Constant(1, 1, 1, 42.0);
  auto slice = Phantom(1, 24, 24);
  for (vtkImageData* image : { voxel.Get(), slice.Get() })
  {
    for (double distance : { 5.0, 10.0, 40.0 })
    {
      int dims[3];
      image->GetDimensions(dims);
      const std::string label = std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
        std::to_string(dims[2]) + " at distance " + Fmt(distance);
      Scene scene(image, 32);
      scene.Uniform(White, 0.5);
      scene.Mapper->SetSampleDistance(0.3);
      scene.LookAlong(dims[1] > 1 ? 0 : 2, -1, dims[1] > 1 ? 12.0 : 1.0, distance);
      Frame automatic = Checked(scene, label + ", automatic clipping range");
      double range[2];
      scene.Renderer->GetActiveCamera()->GetClippingRange(range);
      scene.Renderer->GetActiveCamera()->SetClippingRange(0.1, 100.0);
      Frame wide = Checked(scene, label + ", clipping range [0.1, 100]");
      Report(label + ": centre alpha with the automatic clipping range [" + Fmt(range[0]) + ", " +
        Fmt(range[1]) + "] " + Fmt(CentreAlpha(automatic)) + ", with [0.1, 100] " +
        Fmt(CentreAlpha(wide)));
      EXPECT_LE(MaxDifference(automatic, wide), Level) << label;
    }
  }
}

TEST(Volumes, SingleSlice)
{
  // 1 x N x N: the slice gets a box one voxel thick. Through it along x, at step 0.3: three
  // samples of the slice's classification; obliquely: bounded.
  auto image = Phantom(1, 24, 24);
  Scene scene(image, 48);
  scene.Ramp(image->GetScalarRange(), 0.8);
  scene.Mapper->SetSampleDistance(0.3);
  scene.LookAlong(0, -1, 12.0, 60.0);
  scene.Renderer->GetActiveCamera()->SetClippingRange(1.0, 200.0);
  Frame frame = CheckedAlongRays(scene, "1xNxN along x", 8);
  EXPECT_EQ(scene.Log->Errors, "");
  EXPECT_GT(Coverage(frame), 0.3);
  scene.Renderer->GetActiveCamera()->ParallelProjectionOff();
  scene.Renderer->GetActiveCamera()->Azimuth(50);
  scene.Renderer->GetActiveCamera()->SetClippingRange(1.0, 200.0);
  Frame oblique = CheckedAlongRays(scene, "1xNxN oblique", 64);
  EXPECT_GT(Coverage(oblique), 0.05);
  Frame theirs = scene.FloatWith(VTKMapper(image, 0.3));
  EXPECT_EQ(theirs.GLError, static_cast<unsigned int>(GL_NO_ERROR));
  EXPECT_EQ(NonFinite(theirs), 0u);
  Report("1x24x24: coverage along x " + Fmt(Coverage(frame), 3) + ", oblique ours " +
    Fmt(Coverage(oblique), 3) + ", vtkGPUVolumeRayCastMapper " + Fmt(Coverage(theirs), 3));
}

TEST(Volumes, TwoByTwoByTwoAndNonPowerOfTwo)
{
  // 2 x 2 x 2 (values 0..7) and a 17 x 31 x 5 phantom: bounded, and as vtkGPUVolumeRayCastMapper
  // draws them (the parity tests' tolerance: PSNR >= 40 dB, 99% within 2/255).
  vtkNew<vtkImageData> tiny;
  tiny->SetDimensions(2, 2, 2);
  tiny->SetSpacing(10, 10, 10);
  tiny->AllocateScalars(VTK_FLOAT, 1);
  for (int i = 0; i < 8; ++i)
  {
    tiny->GetPointData()->GetScalars()->SetComponent(i, 0, i);
  }
  auto odd = Phantom(17, 31, 5);
  for (vtkImageData* image : { static_cast<vtkImageData*>(tiny), odd.Get() })
  {
    int dims[3];
    image->GetDimensions(dims);
    const std::string label =
      std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]);
    Scene scene(image, 64);
    scene.Ramp(image->GetScalarRange(), 0.1);
    CheckedAlongRays(scene, label, 256);
    EXPECT_EQ(scene.Log->Errors, "") << label;
    auto ours = scene.Capture();
    auto vtk = VTKMapper(image, 0.5);
    scene.Others.emplace_back(vtk);
    scene.Volume->SetMapper(vtk);
    auto theirs = scene.Capture();
    scene.Volume->SetMapper(scene.Mapper);
    const auto m = vtkRayMarchImageMetrics::Compare(ours, theirs);
    Report(label + " vs vtkGPUVolumeRayCastMapper: " + vtkRayMarchImageMetrics::Format(m));
    // The 2 x 2 x 2 box is 20 pixels wide: its silhouette (where one mapper takes a sample
    // and the other none) is 2% of the frame.
    EXPECT_GE(m.PSNR, 40.0) << label;
    EXPECT_GE(m.Within2, dims[0] == 2 ? 0.97 : 0.99) << label;
  }
}

TEST(Volumes, LargestTextureAndOneBeyond)
{
  // N x 1 x 2 with N = GL_MAX_3D_TEXTURE_SIZE renders as one texture; N + 1 renders too, in
  // two bricks along x (issue #20), without an OpenGL error.
  Scene probe(Phantom(4), 16);
  const int maxSize = Max3DTextureSize(probe);
  ASSERT_GT(maxSize, 0);
  for (int n : { maxSize, maxSize + 1 })
  {
    vtkNew<vtkImageData> image;
    image->SetDimensions(n, 1, 2);
    image->SetSpacing(1.0 / n, 1.0, 1.0);
    image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
    for (int k = 0; k < 2; ++k)
    {
      for (int i = 0; i < n; ++i)
      {
        p[k * n + i] = static_cast<unsigned char>((i * 255) / (n - 1));
      }
    }
    Scene scene(image, 32);
    scene.Ramp(image->GetScalarRange(), 1.0);
    scene.LookAlong(1, 1, 0.6, 10.0);
    // The slab is one voxel thick in y (see OneVoxelThickBoxIsInsideTheAutomaticClippingRange).
    scene.Renderer->GetActiveCamera()->SetClippingRange(1.0, 20.0);
    const std::string label =
      "N = " + std::to_string(n) + " (limit " + std::to_string(maxSize) + ")";
    Frame frame = Checked(scene, label);
    EXPECT_EQ(scene.Log->Errors, "") << label;
    EXPECT_GT(Coverage(frame), 0.2) << label;
    EXPECT_TRUE(AlphaNonDecreasing(scene, 8)) << label;
    EXPECT_EQ(scene.Mapper->GetNumberOfBricks(), n <= maxSize ? 1 : 2) << label;
    Report(label + ": coverage " + Fmt(Coverage(frame), 3) + ", errors '" +
      scene.Log->Errors.substr(0, scene.Log->Errors.find('\n')) + "'");
  }
}

TEST(Volumes, SpacingFromOneMillionthToOneMillion)
{
  // The same 16^3 phantom at spacing s, with SampleDistance 0.5 s, ScalarOpacityUnitDistance s
  // and the camera reset (all lengths scale with s): the image is the one at s = 1, to
  // 1/255, shaded or not. vtkGPUVolumeRayCastMapper is measured the same way.
  auto base = Phantom(16);
  std::vector<Frame> reference(2), vtkReference(2);
  std::string figures;
  for (double s : { 1.0, 1e-6, 1e-3, 1e3, 1e6 })
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->ShallowCopy(base);
    image->SetSpacing(s, s, s);
    for (int shade : { 0, 1 })
    {
      Scene scene(image, 48);
      scene.Ramp(image->GetScalarRange(), 0.1);
      scene.Property->SetShade(shade);
      scene.Property->SetScalarOpacityUnitDistance(s);
      scene.Mapper->SetSampleDistance(0.5 * s);
      const std::string label = "spacing " + Fmt(s) + (shade ? ", shaded" : "");
      Frame frame = shade ? Checked(scene, label) : CheckedAlongRays(scene, label, 64);
      EXPECT_EQ(scene.Log->Errors, "") << label;
      Frame theirs = scene.FloatWith(VTKMapper(image, 0.5 * s));
      EXPECT_EQ(theirs.GLError, static_cast<unsigned int>(GL_NO_ERROR)) << label;
      if (s == 1.0)
      {
        reference[shade] = frame;
        vtkReference[shade] = theirs;
        EXPECT_GT(Coverage(frame), 0.2);
        continue;
      }
      const double ours = MaxDifference(frame, reference[shade]);
      const double vtk = MaxDifference(theirs, vtkReference[shade]);
      EXPECT_LE(ours, Level) << label;
      figures += "\n  " + label + ": max difference to s = 1: ours " + Fmt(ours * 255, 3) +
        "/255, vtkGPUVolumeRayCastMapper " + Fmt(vtk * 255, 3) + "/255 (non-finite " +
        std::to_string(NonFinite(theirs)) + ")";
    }
  }
  Report("spacing decades:" + figures);
}

TEST(Volumes, AnisotropyOneToTwenty)
{
  // A uniform block of 8 x 8 x 8 points, spacing (1, 1, 20): parallel rays along z cross 140
  // units, along x 7; at step 0.3 they hold 466 and 23 samples, whose alpha is exact for a
  // constant medium.
  {
    const double spacing[3] = { 1.0, 1.0, 20.0 };
    auto block = Constant(8, 8, 8, 3.0, VTK_FLOAT, spacing);
    Scene scene(block, 16);
    const double a = 0.01;
    scene.Uniform(White, a);
    scene.Mapper->SetSampleDistance(0.3);
    scene.LookAlong(2, -1, 1.5);
    Frame alongZ = CheckedAlongRays(scene, "1:20 along z", 512);
    EXPECT_NEAR(CentreAlpha(alongZ), Expected(a, 466, 0.3), 2e-5);
    scene.LookAlong(0, -1, 1.5);
    Frame alongX = CheckedAlongRays(scene, "1:20 along x", 32);
    EXPECT_NEAR(CentreAlpha(alongX), Expected(a, 23, 0.3), 2e-5);
    Report("anisotropy 1:20, a = 0.01: along z alpha " + Fmt(CentreAlpha(alongZ), 7) + " (exact " +
      Fmt(Expected(a, 466, 0.3), 7) + "), along x " + Fmt(CentreAlpha(alongX), 7) + " (exact " +
      Fmt(Expected(a, 23, 0.3), 7) + ")");
  }
  // The phantom at spacing (1, 1, 20) against vtkGPUVolumeRayCastMapper.
  auto phantom = Phantom(24, 24, 6);
  phantom->SetSpacing(1, 1, 20);
  Scene oblique(phantom, 64);
  oblique.Ramp(phantom->GetScalarRange(), 0.05);
  CheckedAlongRays(oblique, "1:20 phantom", 512);
  auto ours = oblique.Capture();
  auto vtk = VTKMapper(phantom, 0.5);
  oblique.Others.emplace_back(vtk);
  oblique.Volume->SetMapper(vtk);
  auto theirs = oblique.Capture();
  oblique.Volume->SetMapper(oblique.Mapper);
  const auto m = vtkRayMarchImageMetrics::Compare(ours, theirs);
  Report("1:20 phantom vs vtkGPUVolumeRayCastMapper: " + vtkRayMarchImageMetrics::Format(m));
  EXPECT_GE(m.PSNR, 40.0);
}

TEST(Volumes, OriginAtOneMillion)
{
  // The phantom at origin (1e6, 1e6, 1e6), the camera moved by the same offset: the frame is
  // the one at origin 0, to 1/255 (the ray set-up is composed in double). Shaded too.
  auto base = Phantom(24);
  auto far = vtkSmartPointer<vtkImageData>::New();
  far->ShallowCopy(base);
  const double offset[3] = { 1e6, 1e6, 1e6 };
  far->SetOrigin(offset);
  const double none[3] = { 0, 0, 0 };
  std::string figures;
  for (int shade : { 0, 1 })
  {
    Scene near(base, 64);
    Scene distant(far, 64);
    for (Scene* s : { &near, &distant })
    {
      s->Ramp(base->GetScalarRange(), 0.1);
      s->Property->SetShade(shade);
    }
    // One camera for both (the near scene's, reset and turned as every scene's).
    CopyCamera(near.Renderer->GetActiveCamera(), distant.Renderer->GetActiveCamera(), offset);
    CopyCamera(near.Renderer->GetActiveCamera(), near.Renderer->GetActiveCamera(), none);
    Frame a = Checked(near, "origin 0");
    Frame b =
      shade ? Checked(distant, "origin 1e6, shaded") : CheckedAlongRays(distant, "origin 1e6", 128);
    EXPECT_LE(MaxDifference(a, b), Level) << "shade " << shade;
    Frame va = near.FloatWith(VTKMapper(base, 0.5));
    Frame vb = distant.FloatWith(VTKMapper(far, 0.5));
    figures += "\n  " + std::string(shade ? "shaded" : "unshaded") + ": ours " +
      Fmt(MaxDifference(a, b) * 255, 3) + "/255 (" + Fmt(ShareAbove(a, b, Level), 3) +
      " of values above 1/255), vtkGPUVolumeRayCastMapper " + Fmt(MaxDifference(va, vb) * 255, 3) +
      "/255 (" + Fmt(ShareAbove(va, vb, Level), 3) + ")";
  }
  Report("origin at 1e6 vs 0, max difference:" + figures);
}

TEST(Volumes, MirrorThroughThePropMatrixAndTheDirection)
{
  // vtkVolume scale (-1, 1, 1), or the image's direction diag(-1, 1, 1): the frame equals that
  // of the mirrored volume (data reversed along x, origin -(N - 1)), which occupies the same
  // box, to 1/255; composite shaded, and VTK's isosurface (normals flip with the data).
  auto base = Phantom(24);
  auto mirrored = vtkSmartPointer<vtkImageData>::New();
  mirrored->DeepCopy(base);
  mirrored->SetOrigin(-23, 0, 0);
  vtkDataArray* from = base->GetPointData()->GetScalars();
  vtkDataArray* to = mirrored->GetPointData()->GetScalars();
  for (int k = 0; k < 24; ++k)
  {
    for (int j = 0; j < 24; ++j)
    {
      for (int i = 0; i < 24; ++i)
      {
        to->SetComponent(
          (k * 24 + j) * 24 + i, 0, from->GetComponent((k * 24 + j) * 24 + 23 - i, 0));
      }
    }
  }
  auto directed = vtkSmartPointer<vtkImageData>::New();
  directed->ShallowCopy(base);
  directed->SetDirectionMatrix(-1, 0, 0, 0, 1, 0, 0, 0, 1);
  const double* range = base->GetScalarRange();
  std::string figures;
  for (int blend : { 0, 1 })
  {
    auto setUp = [&](Scene& s)
    {
      s.Ramp(range, 0.2);
      s.Property->ShadeOn();
      s.Property->GetIsoSurfaceValues()->SetValue(0, range[0] + 0.4 * (range[1] - range[0]));
      s.Mapper->SetBlendMode(
        blend ? vtkVolumeMapper::ISOSURFACE_BLEND : vtkVolumeMapper::COMPOSITE_BLEND);
      s.Renderer->GetActiveCamera()->SetFocalPoint(-11.5, 11.5, 11.5);
      s.Renderer->GetActiveCamera()->SetPosition(-11.5 + 40, 11.5 + 30, 11.5 + 70);
      s.Renderer->GetActiveCamera()->SetViewUp(0, 1, 0);
      s.Renderer->ResetCameraClippingRange();
    };
    Scene reference(mirrored, 64);
    setUp(reference);
    Frame expected = Checked(reference, "mirrored data");
    Scene prop(base, 64);
    prop.Volume->SetScale(-1, 1, 1);
    setUp(prop);
    Frame scaled = CheckedAlongRays(prop, "scale -1", 128);
    Scene direction(directed, 64);
    setUp(direction);
    Frame flipped = CheckedAlongRays(direction, "direction -1", 128);
    EXPECT_GT(Coverage(expected), 0.01);
    EXPECT_LE(MaxDifference(scaled, expected), Level) << "blend " << blend;
    EXPECT_LE(MaxDifference(flipped, expected), Level) << "blend " << blend;
    figures += "\n  " + std::string(blend ? "isosurface" : "composite shaded") +
      ": prop scale -1 " + Fmt(MaxDifference(scaled, expected) * 255, 3) + "/255, direction -1 " +
      Fmt(MaxDifference(flipped, expected) * 255, 3) + "/255";
  }
  Report("mirror vs mirrored data, max difference:" + figures);
}
