// Stability family "opacity": alpha exactly 0 and exactly 1 everywhere, tiny alphas over
// long rays against the analytic transmittance, and the error of early ray termination.
#include "TestStabilityCommon.h"

using namespace stability;

namespace
{
// A uniform block of nx x ny x nz points with spacing (1, 1, sz); every scalar 100, so the
// table holds the transfer function at 100 in every entry.
vtkSmartPointer<vtkImageData> Block(int nx, int ny, int nz, double sz = 1.0)
{
  const double spacing[3] = { 1.0, 1.0, sz };
  return Constant(nx, ny, nz, 100.0, VTK_FLOAT, spacing);
}

// The step that puts the ray's last sample half a step before its exit: a chord L holds
// exactly n samples (the first lies one step in), never n +- 1 by rounding.
double HalfStepShort(double chord, int n)
{
  return chord / (n + 0.5);
}

// Mean of `channel` over the frame's central `half`-pixel square.
double CentreMean(const Frame& frame, int channel, int half = 4)
{
  double sum = 0.0;
  int count = 0;
  for (int y = frame.Height / 2 - half; y < frame.Height / 2 + half; ++y)
  {
    for (int x = frame.Width / 2 - half; x < frame.Width / 2 + half; ++x)
    {
      sum += frame.At(x, y, channel);
      ++count;
    }
  }
  return sum / count;
}

// Largest deviation of `channel` from `value` over the frame's central square.
double CentreSpread(const Frame& frame, int channel, double value, int half = 4)
{
  double worst = 0.0;
  for (int y = frame.Height / 2 - half; y < frame.Height / 2 + half; ++y)
  {
    for (int x = frame.Width / 2 - half; x < frame.Width / 2 + half; ++x)
    {
      worst = std::max(worst, std::abs(frame.At(x, y, channel) - value));
    }
  }
  return worst;
}
}

TEST(Opacity, ZeroEverywhereIsFullyTransparent)
{
  auto image = Phantom(32);
  const double rgb[3] = { 1.0, 0.7, 0.2 };
  for (int compositing :
    { vtkRayMarchVolumeMapper::OPACITY_CORRECTED, vtkRayMarchVolumeMapper::FIRST_ORDER })
  {
    Scene scene(image, 48);
    scene.Uniform(rgb, 0.0);
    scene.Mapper->SetCompositing(compositing);
    for (double step : { 0.01, 1.0, 30.0 })
    {
      scene.Mapper->SetSampleDistance(step);
      const std::string label =
        "alpha 0, compositing " + std::to_string(compositing) + ", step " + Fmt(step);
      Frame frame = CheckedAlongRays(scene, label, 16);
      EXPECT_EQ(*std::max_element(frame.RGBA.begin(), frame.RGBA.end()), 0.0f) << label;
      EXPECT_EQ(scene.Log->Errors, "") << label;
      EXPECT_EQ(scene.Log->Warnings, "") << label;
    }
    // A lookup table whose alpha is 0 everywhere too.
    vtkNew<vtkFloatArray> table;
    table->SetNumberOfComponents(4);
    const float entry[4] = { 1.0f, 1.0f, 1.0f, 0.0f };
    table->InsertNextTypedTuple(entry);
    table->InsertNextTypedTuple(entry);
    scene.Mapper->SetLookupTable(table);
    scene.Mapper->SetClassificationToLookupTable();
    Frame frame = Checked(scene, "lookup table alpha 0");
    EXPECT_EQ(*std::max_element(frame.RGBA.begin(), frame.RGBA.end()), 0.0f);
  }
  // vtkGPUVolumeRayCastMapper, the same property: transparent too.
  Scene scene(image, 48);
  scene.Uniform(rgb, 0.0);
  Frame theirs = scene.FloatWith(VTKMapper(image, 1.0));
  EXPECT_EQ(theirs.GLError, static_cast<unsigned int>(GL_NO_ERROR));
  EXPECT_EQ(*std::max_element(theirs.RGBA.begin(), theirs.RGBA.end()), 0.0f);
}

TEST(Opacity, OneEverywhereIsOpaqueAtTheFirstSample)
{
  // Opacity 1: the first sample's corrected opacity is exactly 1, the ray ends with alpha 1
  // and the colour of the table; first order (weight ds = 0.5) reaches 1 - 2^-n.
  auto image = Phantom(32);
  const double rgb[3] = { 1.0, 0.7, 0.2 };
  Scene scene(image, 48);
  scene.Uniform(rgb, 1.0);
  Frame frame = CheckedAlongRays(scene, "alpha 1", 16);
  size_t covered = 0;
  double worst = 0.0;
  for (size_t p = 0; p < frame.RGBA.size(); p += 4)
  {
    if (frame.RGBA[p + 3] > 0.0f)
    {
      ++covered;
      worst = std::max(worst, std::abs(frame.RGBA[p + 3] - 1.0));
      for (int c = 0; c < 3; ++c)
      {
        worst = std::max(worst, std::abs(frame.RGBA[p + c] - rgb[c]));
      }
    }
  }
  EXPECT_GT(covered, frame.Pixels() / 5);
  EXPECT_LE(worst, 1e-6) << "a covered pixel is not exactly (colour, 1)";
  EXPECT_EQ(scene.Log->Errors, "");

  scene.Mapper->SetCompositing(vtkRayMarchVolumeMapper::FIRST_ORDER);
  Frame first = CheckedAlongRays(scene, "alpha 1, first order", 16);
  // Early termination at alpha > 1 - 1/255: 8 samples of weight 1/2 give 1 - 2^-8.
  double largest = 0.0;
  for (size_t p = 3; p < first.RGBA.size(); p += 4)
  {
    largest = std::max(largest, static_cast<double>(first.RGBA[p]));
  }
  EXPECT_NEAR(largest, 1.0 - std::pow(2.0, -8), 1e-6);

  // vtkGPUVolumeRayCastMapper agrees to a level.
  scene.Mapper->SetCompositing(vtkRayMarchVolumeMapper::OPACITY_CORRECTED);
  Frame theirs = scene.FloatWith(VTKMapper(image, 0.5));
  EXPECT_EQ(theirs.GLError, static_cast<unsigned int>(GL_NO_ERROR));
  EXPECT_EQ(NonFinite(theirs), 0u);
  Report("alpha 1: max |ours - vtkGPUVolumeRayCastMapper| = " +
    Fmt(MaxDifference(frame, theirs) * 255, 3) + "/255, share above 1/255 " +
    Fmt(ShareAbove(frame, theirs, Level), 3));
}

TEST(Opacity, TinyAlphaOverLongRaysMatchesTheAnalyticTransmittance)
{
  // Parallel rays along z through a uniform block: chord L = 200, opacity a per unit distance
  // 1. Transmittance after L is (1 - a)^L; the mapper's samples cover n steps of the chord
  // (n = 2000, the last half step is not sampled), so it must give (1 - a)^(n ds) to float
  // precision, and (1 - a)^L to within one step.
  auto image = Block(6, 6, 201);
  const double chord = 200.0;
  const int n = 2000;
  const double step = HalfStepShort(chord, n);
  const double rgb[3] = { 1.0, 1.0, 1.0 };
  Scene scene(image, 16);
  scene.Mapper->VTKCompatibleOff(); // VTK leaves opacities <= 1e-4 uncorrected (column T VTK)
  scene.Mapper->SetSampleDistance(step);
  scene.LookAlong(2, -1, 1.5);
  auto vtk = VTKMapper(image, step);
  std::string table = "a | T analytic | T ours | ours - analytic | ours - discrete | T VTK";
  for (double a : { 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2 })
  {
    scene.Uniform(rgb, a);
    Frame frame = Checked(scene, "a = " + Fmt(a));
    const double transmittance = 1.0 - CentreMean(frame, 3);
    const double analytic = std::pow(1.0 - a, chord);
    const double discrete = std::pow(1.0 - a, n * step);
    EXPECT_LE(CentreSpread(frame, 3, CentreMean(frame, 3)), 1e-6) << "a = " << a;
    // Float32 compositing of 2000 samples: a relative error of a few 1e-7 per sample.
    EXPECT_NEAR(transmittance, discrete, 2e-5 + 1e-3 * (1.0 - discrete)) << "a = " << a;
    EXPECT_NEAR(transmittance, analytic, (discrete - analytic) * 1.01 + 2e-5) << "a = " << a;
    // The premultiplied colour of white is the alpha.
    EXPECT_NEAR(CentreMean(frame, 0), CentreMean(frame, 3), 1e-6);
    Frame theirs = scene.FloatWith(vtk);
    EXPECT_EQ(theirs.GLError, static_cast<unsigned int>(GL_NO_ERROR));
    const double vtkTransmittance = 1.0 - CentreMean(theirs, 3);
    table += "\n  " + Fmt(a) + " | " + Fmt(analytic, 8) + " | " + Fmt(transmittance, 8) + " | " +
      Fmt(transmittance - analytic, 3) + " | " + Fmt(transmittance - discrete, 3) + " | " +
      Fmt(vtkTransmittance, 8);
  }
  Report("transmittance over L = 200 (2000 samples, step " + Fmt(step) + "):\n  " + table);
}

TEST(Opacity, GrayscaleStepOpacityKeepsTinyDensities)
{
  // The lab's grayscale classification corrects d per step in the shader (a series where
  // 1 - pow(1 - d, r) would cancel). A block of density d = 1e-4 (the range is set by one
  // voxel at 0 and one at 1, in a corner the measured rays miss), 2000 steps.
  for (double d : { 1e-6, 1e-4, 1e-2 })
  {
    auto image = Block(8, 8, 201);
    image->GetPointData()->GetScalars()->Fill(d);
    image->SetScalarComponentFromDouble(0, 0, 0, 0, 0.0);
    image->SetScalarComponentFromDouble(7, 7, 200, 0, 1.0);
    const double chord = 200.0;
    const int n = 2000;
    const double step = HalfStepShort(chord, n);
    Scene scene(image, 16);
    scene.Mapper->SetClassificationToGrayscale();
    scene.Mapper->SetSampleDistance(step);
    scene.LookAlong(2, -1, 1.5);
    Frame frame = Checked(scene, "grayscale d = " + Fmt(d));
    const double transmittance = 1.0 - CentreMean(frame, 3);
    const double discrete = std::pow(1.0 - d, n * step);
    EXPECT_NEAR(transmittance, discrete, 5e-5 + 1e-3 * (1.0 - discrete)) << "d = " << d;
    Report("grayscale d = " + Fmt(d) + ": T " + Fmt(transmittance, 8) + ", expected " +
      Fmt(discrete, 8) + ", relative error of the opacity " +
      Fmt(((1.0 - transmittance) - (1.0 - discrete)) / (1.0 - discrete), 3));
  }
}

TEST(Opacity, EarlyTerminationErrorIsWithinOneLevel)
{
  // Parallel rays along -z through two layers: the front half (k >= 32) black, the back half
  // white, opacity a per unit, nearest interpolation. The mapper stops a ray once alpha
  // exceeds 1 - 1/255; what it then leaves out is at most the remaining transmittance, so
  // its colour and alpha must lie within 1/255 of the same samples composited to the end
  // (simulated here in double, with the mapper's sample positions and table).
  const int nz = 64;
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, nz);
  image->AllocateScalars(VTK_FLOAT, 1);
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < 4; ++j)
    {
      for (int i = 0; i < 4; ++i)
      {
        image->SetScalarComponentFromDouble(i, j, k, 0, k >= nz / 2 ? 0.0 : 1.0);
      }
    }
  }
  const double step = 0.3183098861837907; // 1 / pi: no sample near a voxel's edge
  std::string figures;
  for (int compositing :
    { vtkRayMarchVolumeMapper::OPACITY_CORRECTED, vtkRayMarchVolumeMapper::FIRST_ORDER })
  {
    for (double a : { 0.02, 0.08, 0.1656, 0.3, 0.9 })
    {
      Scene scene(image, 16);
      scene.Property->SetInterpolationTypeToNearest();
      scene.Color->RemoveAllPoints();
      scene.Color->AddRGBPoint(0.0, 0.0, 0.0, 0.0);
      scene.Color->AddRGBPoint(1.0, 1.0, 1.0, 1.0);
      scene.Opacity->RemoveAllPoints();
      scene.Opacity->AddPoint(0.0, a);
      scene.Opacity->AddPoint(1.0, a);
      scene.Mapper->SetCompositing(compositing);
      scene.Mapper->SetSampleDistance(step);
      scene.LookAlong(2, -1, 1.0);
      Frame frame = Checked(scene, "termination a = " + Fmt(a));
      // The same samples, every one of them: z = (nz - 1) - i step, i = 1, 2, ...
      const double corrected = 1.0 - std::pow(1.0 - a, step);
      const double weight = std::min(step * a, 1.0);
      double colour = 0.0, alpha = 0.0, alphaAtStop = -1.0;
      for (int i = 1;; ++i)
      {
        const double z = (nz - 1) - i * step;
        if (z < 0.0)
        {
          break;
        }
        ASSERT_GT(std::abs(z - std::floor(z) - 0.5), 1e-3) << "a sample on a voxel edge";
        const double value = std::floor(z + 0.5) >= nz / 2 ? 0.0 : 1.0;
        if (compositing == vtkRayMarchVolumeMapper::OPACITY_CORRECTED)
        {
          colour += (1.0 - alpha) * corrected * value;
          alpha += (1.0 - alpha) * corrected;
        }
        else
        {
          colour += (1.0 - alpha) * weight * value;
          alpha += (1.0 - alpha) * weight;
        }
        if (alphaAtStop < 0.0 && alpha > 1.0 - 1.0 / 255.0)
        {
          alphaAtStop = alpha;
        }
      }
      const double gotColour = CentreMean(frame, 0);
      const double gotAlpha = CentreMean(frame, 3);
      const std::string label = "compositing " + std::to_string(compositing) + ", a = " + Fmt(a);
      EXPECT_LE(std::abs(gotColour - colour), Level + 1e-5) << label;
      EXPECT_LE(std::abs(gotAlpha - alpha), Level + 1e-5) << label;
      if (alphaAtStop >= 0.0)
      {
        // Terminated: alpha passed the threshold where the simulation did.
        EXPECT_NEAR(gotAlpha, alphaAtStop, 1e-5) << label;
        EXPECT_GT(gotAlpha, 1.0 - 1.0 / 255.0) << label;
      }
      else
      {
        EXPECT_NEAR(gotAlpha, alpha, 1e-5) << label;
        EXPECT_NEAR(gotColour, colour, 1e-5) << label;
      }
      figures += "\n  " + label + ": colour " + Fmt(gotColour, 6) + " vs to the end " +
        Fmt(colour, 6) + " (" + Fmt((gotColour - colour) * 255, 3) + "/255), alpha " +
        Fmt(gotAlpha, 6) + " vs " + Fmt(alpha, 6) + (alphaAtStop >= 0.0 ? ", terminated" : "");
    }
  }
  Report("early termination against compositing to the end:" + figures);
}
