// Stability family "skipping": empty-space skipping at the extremes gives exactly the frame
// without it (it only leaps samples in blocks the classification leaves transparent, on the
// same sample lattice): steps from 1e-4 voxel (the cap cuts the rays) to ten times the
// volume, spacings from 1e-6 to 1e6, the origin at 1e6, the near plane inside the volume, a
// one-voxel slab, parallel projection, empty runs inside the volume, and a volume where
// every block is empty, and one where none is.
#include "TestStabilityCommon.h"

#include "vtkRayMarchOccupancyGrid.h"
#include "vtkVolumeProperty.h"

#include <string>

using namespace stability;

namespace
{
// Transparent below 30 % of the range (the phantom's air and fat), then a ramp to
// `opacity`: whole blocks are empty, as skipping needs.
void AirTransparent(Scene& scene, const double range[2], double opacity = 0.2)
{
  scene.Ramp(range, opacity);
  scene.Opacity->RemoveAllPoints();
  scene.Opacity->AddPoint(range[0], 0.0);
  scene.Opacity->AddPoint(range[0] + 0.3 * (range[1] - range[0]), 0.0);
  scene.Opacity->AddPoint(range[1], opacity);
}

// Whether the scene's last frame drew the skipping shader.
bool DrewSkippingShader(const Scene& scene)
{
  return std::string(scene.Mapper->GetLastFragmentShaderSource()).find("in_occupancy") !=
    std::string::npos;
}

// The frame with skipping off and on, both ways (the ray's bounds only, and interior leaps
// too): each checked (no OpenGL error, bounded), no error message, and the largest
// difference between the frame without skipping and either with it returned.
double SkippingDifference(Scene& scene, const std::string& label, double* emptyShare = nullptr)
{
  // The leaps themselves at every step, where AutomaticEmptySpaceSkipping would leave them
  // out (they cannot pay at large steps; the image is the same either way).
  scene.Mapper->AutomaticEmptySpaceSkippingOff();
  scene.Mapper->EmptySpaceSkippingOff();
  const Frame plain = Checked(scene, label + ", skipping off", 0);
  double difference = 0.0;
  for (bool interior : { true, false })
  {
    const std::string way = interior ? ", interior leaps" : ", bounds only";
    scene.Mapper->SetInteriorEmptySpaceSkipping(interior);
    scene.Mapper->EmptySpaceSkippingOn();
    const Frame skipped = Checked(scene, label + ", skipping on" + way, 0);
    const std::string source = scene.Mapper->GetLastFragmentShaderSource();
    EXPECT_NE(source.find("in_occupancy"), std::string::npos)
      << label << way << ": the skipping shader was not used";
    EXPECT_EQ(source.find("#define RAYMARCH_SKIP_INTERIOR") != std::string::npos, interior)
      << label << way;
    if (emptyShare)
    {
      *emptyShare = scene.Mapper->GetEmptyBlockShare();
    }
    scene.Mapper->EmptySpaceSkippingOff();
    difference = std::max(difference, MaxDifference(plain, skipped));
  }
  scene.Mapper->InteriorEmptySpaceSkippingOff(); // the defaults
  scene.Mapper->AutomaticEmptySpaceSkippingOn();
  EXPECT_EQ(scene.Log->Errors, "") << label;
  return difference;
}
}

TEST(Skipping, StepsFromATenThousandthOfAVoxelToTenVolumes)
{
  // Phantom 24^3; at 1e-4 voxel the default cap (1000) cuts the rays, and the sample index of
  // a block's far face is far beyond any int before it is clamped.
  auto image = Phantom(24);
  Scene scene(image, 48);
  AirTransparent(scene, image->GetScalarRange());
  std::string figures;
  const std::pair<double, int> settings[] = {
    { 1e-4, 1000 }, { 0.01, 0 }, { 0.5, 0 }, { 3.0, 0 }, { 7.0, 0 }, { 400.0, 0 }
  };
  for (const auto& [step, cap] : settings)
  {
    scene.Mapper->SetSampleDistance(step);
    scene.Mapper->SetMaximumNumberOfSamples(cap);
    double empty = 0.0;
    const std::string label = "step " + Fmt(step) + " voxel, cap " + std::to_string(cap);
    const double difference = SkippingDifference(scene, label, &empty);
    EXPECT_EQ(difference, 0.0) << label;
    figures += "\n  " + label + ": max |on - off| " + Fmt(difference * 255, 3) + "/255, " +
      Fmt(100 * empty, 3) + " % of blocks empty";
  }
  Report("skipping vs not, steps:" + figures);
}

TEST(Skipping, SpacingOriginSlabAndCamerasAtTheExtremes)
{
  auto base = Phantom(24);
  std::string figures;
  auto check = [&figures](Scene& scene, const std::string& label)
  {
    const double difference = SkippingDifference(scene, label);
    EXPECT_EQ(difference, 0.0) << label;
    figures += "\n  " + label + ": " + Fmt(difference * 255, 3) + "/255";
  };
  for (double s : { 1e-6, 1e6 })
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->ShallowCopy(base);
    image->SetSpacing(s, s, s);
    Scene scene(image, 48);
    AirTransparent(scene, image->GetScalarRange());
    scene.Property->SetScalarOpacityUnitDistance(s);
    scene.Mapper->SetSampleDistance(0.5 * s);
    check(scene, "spacing " + Fmt(s));
  }
  {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->ShallowCopy(base);
    image->SetOrigin(1e6, 1e6, 1e6);
    Scene scene(image, 48);
    AirTransparent(scene, image->GetScalarRange());
    check(scene, "origin 1e6");
  }
  {
    // The near plane through the middle of the volume: rays start inside it.
    Scene scene(base, 48);
    AirTransparent(scene, base->GetScalarRange());
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetFocalPoint(11.5, 11.5, 11.5);
    camera->SetPosition(11.5 + 30.0, 11.5 + 15.0, 11.5 + 40.0);
    camera->SetViewUp(0, 1, 0);
    camera->SetClippingRange(camera->GetDistance() - 2.0, camera->GetDistance() + 50.0);
    check(scene, "near plane inside");
  }
  {
    // A slab one voxel thick (24 x 24 x 1), seen obliquely and along its normal.
    auto slab = Phantom(24, 24, 1);
    Scene scene(slab, 48);
    AirTransparent(scene, slab->GetScalarRange());
    check(scene, "24 x 24 x 1 slab, oblique");
    scene.LookAlong(2, 1, 14.0);
    check(scene, "24 x 24 x 1 slab, along z, parallel");
  }
  {
    Scene scene(base, 48);
    AirTransparent(scene, base->GetScalarRange());
    scene.LookAlong(0, -1, 14.0);
    check(scene, "along -x, parallel (rays parallel to block faces)");
  }
  Report("skipping vs not, geometry:" + figures);
}

TEST(Skipping, SamplesOnTheBoxFacesAreKept)
{
  // Only the first and last slices along z are occupied (a CT cut by the volume's edge), the
  // rest is empty; parallel rays along z with steps that divide the box's 23 voxels, so a
  // ray's first and last samples lie on the box's faces (within rounding). Those samples
  // must be taken as without skipping.
  const int n = 24;
  auto image = Layers(n, [n](int k) { return (k == 0 || k == n - 1) ? 1000.0 : 0.0; });
  Scene scene(image, 32);
  scene.Opacity->RemoveAllPoints();
  scene.Opacity->AddPoint(0.0, 0.0);
  scene.Opacity->AddPoint(500.0, 0.0);
  scene.Opacity->AddPoint(1000.0, 0.3);
  std::string figures;
  for (int sign : { 1, -1 })
  {
    scene.LookAlong(2, sign, 10.0);
    for (double step : { 0.5, 1.0, 23.0 / 16, 23.0 / 4, 23.0, 0.23, 23.0 / 7, 23.0 / 3, 2.3 })
    {
      scene.Mapper->SetSampleDistance(step);
      const std::string label =
        std::string(sign > 0 ? "+z" : "-z") + ", step " + Fmt(step) + " voxel";
      double empty = 0.0;
      const double difference = SkippingDifference(scene, label, &empty);
      EXPECT_EQ(difference, 0.0) << label;
      figures += "\n  " + label + ": " + Fmt(difference * 255, 3) + "/255 (" + Fmt(100 * empty, 3) +
        " % of blocks empty)";
    }
  }
  Report("skipping vs not, occupied box faces:" + figures);
}

TEST(Skipping, InteriorEmptyRunsAreLeaptWithoutChangingTheImage)
{
  // Three occupied slabs (k in [3, 5], [28, 29], [60, 61] of 64: blocks 0, 3 and 7 of 8 along
  // z) with empty runs of two and three blocks between them (Chebyshev distances up to 2): a
  // ray leaps out of each empty block's cube inside the volume and lands back on its lattice
  // before the next slab. Along +-z (rays parallel to the cube faces), obliquely, at steps
  // that do and do not divide a block, and shaded (the gradient reads the neighbours of each
  // sample kept).
  const int n = 64;
  auto image = Layers(n,
    [](int k)
    { return (k >= 3 && k <= 5) || k == 28 || k == 29 || k == 60 || k == 61 ? 1000.0 : 0.0; });
  Scene scene(image, 48);
  scene.Opacity->RemoveAllPoints();
  scene.Opacity->AddPoint(0.0, 0.0);
  scene.Opacity->AddPoint(500.0, 0.0);
  scene.Opacity->AddPoint(1000.0, 0.3);
  std::string figures;
  auto check = [&](const std::string& view)
  {
    for (double step : { 0.5, 1.0, 2.3, 23.0 / 7, 7.0 })
    {
      for (int shade : { 0, 1 })
      {
        scene.Property->SetShade(shade);
        scene.Mapper->SetSampleDistance(step);
        const std::string label =
          view + ", step " + Fmt(step) + " voxel" + (shade ? ", shaded" : "");
        double empty = 0.0;
        const double difference = SkippingDifference(scene, label, &empty);
        EXPECT_EQ(difference, 0.0) << label;
        EXPECT_EQ(empty, 5.0 / 8) << label; // blocks 1, 2 and 4 to 6 along z are empty
        figures += "\n  " + label + ": " + Fmt(difference * 255, 3) + "/255";
      }
    }
  };
  check("oblique");
  scene.LookAlong(2, 1, 40.0);
  check("+z, parallel");
  scene.LookAlong(2, -1, 40.0);
  check("-z, parallel");
  Report("skipping vs not, interior empty runs:" + figures);
}

TEST(Skipping, EveryBlockEmptyDrawsNothingAndSaysWhy)
{
  // Opacity 0 everywhere: every block is empty, every ray leaps its whole length; the frame
  // is transparent black, as without skipping.
  auto image = Phantom(24);
  Scene scene(image, 48);
  const double black[3] = { 1, 1, 1 };
  scene.Uniform(black, 0.0);
  double empty = 0.0;
  EXPECT_EQ(SkippingDifference(scene, "opacity 0", &empty), 0.0);
  EXPECT_EQ(empty, 1.0);
  scene.Mapper->EmptySpaceSkippingOn();
  const Frame frame = scene.Float();
  EXPECT_EQ(Coverage(frame), 0.0);
  Report("every block empty: " + Fmt(100 * empty, 3) + " % of blocks empty, coverage " +
    Fmt(Coverage(frame), 3));
}

TEST(Skipping, NoEmptyBlockDrawsWithoutTheSkippingShader)
{
  // Opaque enough everywhere (the phantom's air too): no block is empty, so skipping has
  // nothing to leap and the shader without it draws the same frame; once the air is
  // transparent again the skipping shader is back.
  auto image = Phantom(24);
  Scene scene(image, 48);
  const double* range = image->GetScalarRange();
  scene.Ramp(range, 0.2);
  scene.Opacity->RemoveAllPoints();
  scene.Opacity->AddPoint(range[0], 0.01);
  scene.Opacity->AddPoint(range[1], 0.2);
  scene.Mapper->SetSampleDistance(0.5);
  scene.Mapper->EmptySpaceSkippingOff();
  const Frame plain = Checked(scene, "no block empty, skipping off", 0);
  for (bool interior : { false, true })
  {
    scene.Mapper->SetInteriorEmptySpaceSkipping(interior);
    scene.Mapper->EmptySpaceSkippingOn();
    const Frame skipped = Checked(scene, "no block empty, skipping on", 0);
    EXPECT_EQ(scene.Mapper->GetEmptyBlockShare(), 0.0);
    EXPECT_FALSE(DrewSkippingShader(scene))
      << "interior " << interior << ": the skipping shader drew with nothing to skip";
    EXPECT_EQ(MaxDifference(plain, skipped), 0.0) << "interior " << interior;
  }
  scene.Mapper->InteriorEmptySpaceSkippingOff();
  AirTransparent(scene, range);
  Checked(scene, "air transparent, skipping on", 0);
  EXPECT_GT(scene.Mapper->GetEmptyBlockShare(), 0.0);
  EXPECT_TRUE(DrewSkippingShader(scene))
    << "the skipping shader did not come back when blocks were empty";
  EXPECT_EQ(scene.Log->Errors, "");
}

TEST(Skipping, TheLeapsAreLeftOutWhereTheyCannotPay)
{
  // AutomaticEmptySpaceSkipping (default on): on an unshaded frame whose empty blocks hold
  // under one sample a block crossed (E B / step < 1) the shader without skipping draws; at
  // twice that many samples the skipping shader does; shaded, the leaps are kept at any step
  // (a lit sample costs several bare ones). The image is the same in every case.
  auto image = Phantom(32);
  Scene scene(image, 48);
  AirTransparent(scene, image->GetScalarRange());
  scene.Mapper->SetSampleDistance(0.5);
  Checked(scene, "the empty share", 0);
  const double share = scene.Mapper->GetEmptyBlockShare();
  ASSERT_GT(share, 0.05);
  const double B = vtkRayMarchOccupancyGrid::BlockSize;
  auto usesSkipping = [&scene]
  {
    const bool inShader = DrewSkippingShader(scene);
    EXPECT_EQ(inShader, scene.Mapper->GetLastFrameSkippedEmptySpace());
    return inShader;
  };
  for (bool shaded : { false, true })
  {
    scene.Property->SetShade(shaded);
    for (double samplesPerBlock : { 0.5, 2.0 })
    {
      // The phantom's spacing is 1: the step in voxels is the sample distance.
      const double step = share * B / samplesPerBlock;
      scene.Mapper->SetSampleDistance(step);
      const std::string label = std::string(shaded ? "shaded" : "unshaded") +
        ", E B / step = " + std::to_string(samplesPerBlock);
      scene.Mapper->EmptySpaceSkippingOff();
      const Frame plain = Checked(scene, label + ", skipping off", 0);
      scene.Mapper->EmptySpaceSkippingOn();
      const Frame automatic = Checked(scene, label + ", automatic", 0);
      const bool leapt = usesSkipping();
      EXPECT_EQ(leapt, shaded || samplesPerBlock >= 1.0) << label;
      scene.Mapper->AutomaticEmptySpaceSkippingOff();
      const Frame always = Checked(scene, label + ", leaping wherever a block is empty", 0);
      EXPECT_TRUE(usesSkipping()) << label;
      scene.Mapper->AutomaticEmptySpaceSkippingOn();
      EXPECT_EQ(MaxDifference(plain, automatic), leapt ? MaxDifference(plain, always) : 0.0)
        << label;
      EXPECT_LE(MaxDifference(plain, always), 1e-6) << label;
    }
  }
  EXPECT_EQ(scene.Log->Errors, "");
}

TEST(Skipping, BlocksAreClassifiedAtTheDensityTheShaderReads)
{
  // 8-bit data, 0 with a cube of 200 (the middle block of a 40^3 grid), an opacity step at 200.5:
  // VTK 9.1 reads 8-bit values as k v, k = 256 / 255 (200.78, past the step), and so does
  // ours under VTKCompatible (the default). The occupancy grid once normalized the blocks'
  // ranges by the scalar range (200 / 255, before the step) and marked the cube's blocks
  // empty: skipping then dropped the cube that the frame without it shows.
  auto image = Constant(40, 40, 40, 0.0, VTK_UNSIGNED_CHAR);
  auto* v = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int z = 16; z < 24; ++z)
    for (int y = 16; y < 24; ++y)
      for (int x = 16; x < 24; ++x)
      {
        v[x + 40 * (y + 40 * z)] = 200;
      }
  image->Modified();
  v[0] = 255; // the range [0, 255]
  Scene scene(image, 48);
  const double range[2] = { 0.0, 255.0 };
  scene.Ramp(range, 0.8);
  scene.Opacity->RemoveAllPoints();
  scene.Opacity->AddPoint(0.0, 0.0);
  scene.Opacity->AddPoint(200.4, 0.0);
  scene.Opacity->AddPoint(200.6, 0.8);
  scene.Opacity->AddPoint(255.0, 0.8);
  for (int lookup : { vtkRayMarchVolumeMapper::TABLE_LOOKUP_FILTERED,
         vtkRayMarchVolumeMapper::TABLE_LOOKUP_REFINED })
  {
    scene.Mapper->SetTableLookup(lookup);
    const std::string label = lookup == vtkRayMarchVolumeMapper::TABLE_LOOKUP_REFINED
      ? "refined lookup"
      : "filtered lookup";
    const Frame shown = Checked(scene, label + ", the defaults (skipping on)", 0);
    EXPECT_GT(Coverage(shown), 0.005) << label << ": the cube is not drawn";
    double share = 0.0;
    EXPECT_EQ(SkippingDifference(scene, label, &share), 0.0) << label;
    EXPECT_GT(share, 0.0) << label;
  }
  EXPECT_EQ(scene.Log->Errors, "");
}
