// Stability family "isosurface value": at the data's minimum and maximum, exactly on a voxel
// value (a plateau), in a flat region (zero gradient at the hit), and on features thinner
// than the step (the miss rate of the phantom's plate and rod).
#include "TestStabilityCommon.h"

using namespace stability;

namespace
{
// The phantom's scalar of normalized density d (short: [-1024, 3071]).
double Scalar(vtkImageData* image, double d)
{
  const double* r = image->GetScalarRange();
  return r[0] + d * (r[1] - r[0]);
}

// An isosurface scene: colour c, opacity `alpha` everywhere, Shade on.
void IsoScene(Scene& scene, double iso, int model, double alpha)
{
  const double colour[3] = { 1.0, 0.8, 0.6 };
  scene.Uniform(colour, alpha);
  scene.Property->ShadeOn();
  scene.Property->GetIsoSurfaceValues()->SetValue(0, iso);
  scene.Mapper->SetBlendModeToIsoSurface();
  scene.Mapper->SetIsoSurfaceModel(model);
}

// Share of pixels with alpha 1 (a hit, when nothing before it is opaque).
double HitShare(const Frame& frame)
{
  return Coverage(frame, 0.999f);
}

// Among the pixels `reference` hits, the share `frame` misses.
double MissRate(const Frame& reference, const Frame& frame)
{
  size_t should = 0, missed = 0;
  for (size_t p = 3; p < frame.RGBA.size(); p += 4)
  {
    if (reference.RGBA[p] > 0.5f)
    {
      ++should;
      missed += frame.RGBA[p] <= 0.5f;
    }
  }
  return should ? static_cast<double>(missed) / should : 0.0;
}
}

TEST(IsoSurface, AtTheDataMinimum)
{
  // VTK's model: crossings are strict (the density must pass the value). At the minimum
  // nothing can pass it in exact arithmetic; VTK's float rounding (texel * scale + bias)
  // puts air a hair below it, so its first tissue sample "crosses" and it draws the body's
  // outline. Ours computes air's density exactly (0): either it draws the same or it says
  // that the value is at the end of the range. The lab's model hits at the first sample of
  // every ray (d >= 0).
  auto image = Phantom(32);
  const double iso = Scalar(image, 0.0);
  Scene scene(image, 48);
  IsoScene(scene, iso, vtkRayMarchVolumeMapper::VTK_ISOSURFACE, 1.0);
  Frame vtkModel = CheckedAlongRays(scene, "VTK model, iso at the minimum", 128);
  IsoScene(scene, iso, vtkRayMarchVolumeMapper::LAB_ISOSURFACE, 0.0);
  Frame lab = CheckedAlongRays(scene, "lab model, iso at the minimum", 128);
  EXPECT_EQ(scene.Log->Errors, "");
  IsoScene(scene, iso, vtkRayMarchVolumeMapper::VTK_ISOSURFACE, 1.0);
  auto vtk = VTKMapper(image, 0.5);
  vtk->SetBlendModeToIsoSurface();
  Frame theirs = scene.FloatWith(vtk);
  EXPECT_EQ(theirs.GLError, static_cast<unsigned int>(GL_NO_ERROR));
  EXPECT_EQ(NonFinite(theirs), 0u);
  if (std::abs(HitShare(vtkModel) - HitShare(theirs)) > 0.01)
  {
    EXPECT_NE(
      scene.Log->Warnings.find("at or beyond the end of the data's range"), std::string::npos)
      << "ours draws " << HitShare(vtkModel) << " of the pixels, VTK's " << HitShare(theirs)
      << ", and no warning";
  }
  EXPECT_GT(HitShare(lab), 0.2);
  Report("iso at the data minimum: VTK model hits " + Fmt(HitShare(vtkModel), 3) + ", lab model " +
    Fmt(HitShare(lab), 3) + ", vtkGPUVolumeRayCastMapper " + Fmt(HitShare(theirs), 3) +
    " (share of pixels)");
}

TEST(IsoSurface, AtTheDataMaximumIsDrawnOrWarned)
{
  // The bone core is a plateau at the data's maximum (d = 1). The lab's model must hit it
  // (density >= threshold where the data is at the maximum); VTK's model, whose crossings are
  // strict, either draws it or says why it cannot (a warning naming the iso value): an empty
  // frame without a word is a failure of the matrix.
  auto image = Phantom(32);
  const double iso = Scalar(image, 1.0);
  Scene scene(image, 48);
  IsoScene(scene, iso, vtkRayMarchVolumeMapper::LAB_ISOSURFACE, 0.0);
  Frame lab = CheckedAlongRays(scene, "lab model, iso at the maximum", 128);
  IsoScene(scene, iso, vtkRayMarchVolumeMapper::VTK_ISOSURFACE, 1.0);
  Frame vtkModel = CheckedAlongRays(scene, "VTK model, iso at the maximum", 128);
  auto vtk = VTKMapper(image, 0.5);
  vtk->SetBlendModeToIsoSurface();
  Frame theirs = scene.FloatWith(vtk);
  EXPECT_EQ(NonFinite(theirs), 0u);
  Report("iso at the data maximum: VTK model hits " + Fmt(HitShare(vtkModel), 3) + ", lab model " +
    Fmt(HitShare(lab), 3) + ", vtkGPUVolumeRayCastMapper " + Fmt(HitShare(theirs), 3) +
    "; warnings: '" + scene.Log->Warnings + "'");
  EXPECT_GT(HitShare(lab), 0.002) << "the lab's threshold at the maximum never hits the core";
  if (HitShare(vtkModel) == 0.0)
  {
    EXPECT_NE(scene.Log->Warnings.find("iso"), std::string::npos)
      << "iso value " << iso << " (the maximum): an empty frame and no warning";
  }
}

namespace
{
// The phantom at 48^3 with VTK's isosurface at `iso` (rendered by ours, or by VTK's mapper).
Frame PlateauFrame(vtkImageData* image, double iso, bool vtkMapper)
{
  Scene scene(image, 48);
  IsoScene(scene, iso, vtkRayMarchVolumeMapper::VTK_ISOSURFACE, 1.0);
  if (!vtkMapper)
  {
    return CheckedAlongRays(scene, "iso " + Fmt(iso), 256);
  }
  auto vtk = VTKMapper(image, 0.5);
  vtk->SetBlendModeToIsoSurface();
  Frame theirs = scene.FloatWith(vtk);
  EXPECT_EQ(NonFinite(theirs), 0u);
  return theirs;
}
}

TEST(IsoSurface, ExactlyOnAVoxelValueIsDeterministic)
{
  // The bone sphere is a plateau at d = 0.6 (scalar 1433 exactly); its core is d = 1. With the
  // iso value exactly 1433, whether a ray entering the plateau "crosses" it is decided by the
  // float rounding of the density there: the frame must not be speckled (all rays decide the
  // same way), so it equals either the frame at 1432.5 (the sphere drawn) or at 1433.5 (the
  // core) on all but 1% of the values.
  auto image = Phantom(48);
  const double value = Scalar(image, 0.6);
  ASSERT_EQ(value, 1433.0);
  const Frame below = PlateauFrame(image, value - 0.5, false);
  const Frame on = PlateauFrame(image, value, false);
  const Frame above = PlateauFrame(image, value + 0.5, false);
  const double likeBelow = ShareAbove(on, below, 2 * Level);
  const double likeAbove = ShareAbove(on, above, 2 * Level);
  EXPECT_GT(HitShare(below), 1.5 * HitShare(above)) << "the sphere should look larger";
  EXPECT_LE(std::min(likeBelow, likeAbove), 0.01) << "speckle on the plateau";
  Report("iso exactly on the plateau value 1433: hits " + Fmt(HitShare(on), 4) +
    " (1432.5: " + Fmt(HitShare(below), 4) + ", 1433.5: " + Fmt(HitShare(above), 4) +
    "); values differing by > 2/255 from 1432.5's frame " + Fmt(likeBelow, 3) + ", from 1433.5's " +
    Fmt(likeAbove, 3));
}

TEST(IsoSurface, ExactlyOnAVoxelValueMatchesVTK)
{
  // The same iso value in vtkGPUVolumeRayCastMapper (whose crossing test this model copies):
  // both mappers must decide the plateau alike (<= 1% of values differing by > 2/255).
  auto image = Phantom(48);
  const Frame ours = PlateauFrame(image, 1433.0, false);
  const Frame theirs = PlateauFrame(image, 1433.0, true);
  const double differing = ShareAbove(ours, theirs, 2 * Level);
  Report("iso 1433 on the plateau: ours hits " + Fmt(HitShare(ours), 4) +
    ", vtkGPUVolumeRayCastMapper hits " + Fmt(HitShare(theirs), 4) +
    ", values differing by > 2/255: " + Fmt(differing, 3));
  EXPECT_LE(differing, 0.01) << "the two mappers decide the plateau differently";
}

TEST(IsoSurface, InAFlatRegion)
{
  // A constant block in a one-voxel shell of air, iso value half-way: at a large step the hit
  // sample lies in the flat interior, where the gradient is zero at every h. VTK's model then
  // lights only the ambient term, the lab's lights as if facing the light: never NaN.
  auto image = raymarch_test::ShelledBlock(16, 5.0);
  for (int model :
    { vtkRayMarchVolumeMapper::VTK_ISOSURFACE, vtkRayMarchVolumeMapper::LAB_ISOSURFACE })
  {
    Scene scene(image, 32);
    IsoScene(scene, 2.5, model, model == vtkRayMarchVolumeMapper::VTK_ISOSURFACE ? 1.0 : 0.0);
    for (double step : { 0.5, 3.0 })
    {
      for (double h : { 1.0, 0.25, 1e-4 })
      {
        scene.Mapper->SetSampleDistance(step);
        scene.Mapper->SetGradientStep(h);
        const std::string label =
          "flat, model " + std::to_string(model) + ", step " + Fmt(step) + ", h " + Fmt(h);
        Frame frame = Checked(scene, label);
        // VTK's model needs two samples to see a crossing: at step 3 the first one already
        // lies past the one-voxel shell on most rays, which then show nothing (documented).
        if (step < 1.0 || model == vtkRayMarchVolumeMapper::LAB_ISOSURFACE)
        {
          EXPECT_GT(HitShare(frame), 0.2) << label;
        }
        Report(label + ": hits " + Fmt(HitShare(frame), 3));
      }
    }
    EXPECT_TRUE(AlphaNonDecreasing(scene, 64));
  }
  // A constant volume with the iso value at its value: no crossing in VTK's model (empty);
  // in the lab's, every first sample hits, lit with colour c (zero normal: facing the light).
  auto constant = Constant(16, 16, 16, 5.0);
  Scene scene(constant, 32);
  IsoScene(scene, 5.0, vtkRayMarchVolumeMapper::VTK_ISOSURFACE, 1.0);
  EXPECT_EQ(Coverage(Checked(scene, "constant, VTK model")), 0.0);
  IsoScene(scene, 5.0, vtkRayMarchVolumeMapper::LAB_ISOSURFACE, 0.0);
  Frame lab = Checked(scene, "constant, lab model");
  EXPECT_GT(HitShare(lab), 0.2);
  double worst = 0.0;
  for (size_t p = 0; p < lab.RGBA.size(); p += 4)
  {
    if (lab.RGBA[p + 3] > 0.0f)
    {
      worst = std::max(worst,
        std::abs(lab.RGBA[p] - 1.0) + std::abs(lab.RGBA[p + 1] - 0.8) +
          std::abs(lab.RGBA[p + 2] - 0.6));
    }
  }
  EXPECT_LE(worst, 1e-5);
}

TEST(IsoSurface, ThinFeaturesMissRate)
{
  // The phantom's plate (0.70 <= v <= 0.72: one voxel of 64, d = 0.5) seen face-on, and its
  // rod (radius 0.015: under one voxel, d = 0.5) seen from the side; iso value d = 0.4, VTK's
  // model, parallel projection along the axis. A clipping plane keeps only the feature. The
  // rays that should hit are those the step of 1/16 voxel hits; the miss rate is the share
  // of them a larger step misses. Without jitter every ray has the same phase (all or none
  // miss); with jitter the phases spread and the rate follows 1 - (width / step).
  auto image = Phantom(64);
  const double iso = Scalar(image, 0.4);
  std::string figures;
  struct Feature
  {
    const char* Name;
    int Axis;
    double PlaneY;
    double NormalY;
  };
  for (const Feature& feature :
    { Feature{ "plate", 1, 0.6 * 63, 1.0 }, Feature{ "rod", 0, 0.33 * 63, -1.0 } })
  {
    Scene scene(image, 64);
    IsoScene(scene, iso, vtkRayMarchVolumeMapper::VTK_ISOSURFACE, 1.0);
    scene.Property->ShadeOff();
    vtkNew<vtkPlane> keep;
    keep->SetOrigin(0, feature.PlaneY, 0);
    keep->SetNormal(0, feature.NormalY, 0);
    scene.Mapper->AddClippingPlane(keep);
    scene.LookAlong(feature.Axis, -1, 32.0);
    scene.Mapper->SetSampleDistance(1.0 / 16.0);
    const Frame reference = Checked(scene, std::string(feature.Name) + " reference");
    EXPECT_GT(HitShare(reference), 0.005) << feature.Name;
    figures += std::string("\n  ") + feature.Name + " (" +
      Fmt(HitShare(reference) * reference.Pixels(), 4) + " rays hit at 1/16 voxel):";
    for (bool jitter : { false, true })
    {
      scene.Mapper->SetUseJittering(jitter);
      figures += jitter ? "\n    jittered:" : "\n    plain:   ";
      for (double step : { 0.25, 0.5, 1.0, 2.0, 4.0 })
      {
        scene.Mapper->SetSampleDistance(step);
        Frame frame = Checked(scene, std::string(feature.Name) + " step " + Fmt(step));
        const double miss = MissRate(reference, frame);
        if (step <= 0.25)
        {
          EXPECT_LE(miss, 0.02) << feature.Name << " step " << step << " jitter " << jitter;
        }
        figures += " step " + Fmt(step) + ": " + Fmt(100 * miss, 3) + "%";
      }
    }
    scene.Mapper->SetUseJittering(0);
    EXPECT_TRUE(AlphaNonDecreasing(scene, 256)) << feature.Name;
  }
  Report("miss rate of thin features (iso d = 0.4):" + figures);
}

TEST(IsoSurface, ManyCrossingsAlongARayMatchVTK)
{
  // Stripes along z (density 0.5 + 0.5 sin, 12 periods in 48 voxels): every ray seen along z
  // crosses the iso value 0.5 about 24 times, each crossing composited with opacity 0.12 and
  // shaded. Our VTK model shades its hits after the marching loop, 8 at a time (the loop
  // pauses when its buffer is full): every crossing's colour must count, as in
  // vtkGPUVolumeRayCastMapper (<= 1 % of values differing by > 2/255), where 8 crossings of
  // 0.12 would give at most 1 - 0.88^8 = 0.64.
  const int n = 48;
  const double pi = 3.14159265358979323846;
  auto image =
    Layers(n, [n, pi](int k) { return 0.5 + 0.5 * std::sin(2.0 * pi * 12.0 * (k + 0.3) / n); });
  Scene scene(image, 48);
  IsoScene(scene, 0.5, vtkRayMarchVolumeMapper::VTK_ISOSURFACE, 0.12);
  scene.LookAlong(2, 1, 20.0);
  scene.Mapper->SetSampleDistance(0.25);
  const Frame ours = Checked(scene, "24 crossings a ray", 0);
  EXPECT_EQ(scene.Log->Errors, "");
  auto vtk = VTKMapper(image, 0.25);
  vtk->SetBlendModeToIsoSurface();
  const Frame theirs = scene.FloatWith(vtk);
  // Centre pixel: alpha of about 24 crossings, and a colour above what 8 could give.
  const size_t centre = 4 * (static_cast<size_t>(24) * 48 + 24);
  const double alpha = ours.RGBA[centre + 3];
  EXPECT_GT(alpha, 1.0 - std::pow(0.88, 16)) << "fewer than 16 crossings composited";
  // The headlight looks along the stripes' normals: each crossing's shaded red is 1
  // (diffuse 1, N.L = 1), so red equals alpha when every crossing's colour counts.
  EXPECT_GT(ours.RGBA[centre], 1.0 - std::pow(0.88, 8) + 0.1)
    << "the colour holds no more than 8 crossings";
  const double difference = MaxDifference(ours, theirs);
  const double share = ShareAbove(ours, theirs, 2 * Level);
  Report("24 crossings a ray: centre alpha " + Fmt(alpha, 4) + ", red " +
    Fmt(ours.RGBA[centre], 4) + "; against vtkGPUVolumeRayCastMapper max " +
    Fmt(difference * 255, 3) + "/255, values differing by > 2/255: " + Fmt(share, 4));
  EXPECT_LE(share, 0.01);
}
