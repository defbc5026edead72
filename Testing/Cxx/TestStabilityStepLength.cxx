// Stability family "step length": SampleDistance from 1e-4 voxel (the sample cap truncates
// the rays: one warning, no hang) to ten times the volume, in both compositing models.
#include "TestStabilityCommon.h"

#include <chrono>

using namespace stability;

namespace
{
// The box diagonal of an n^3 volume of unit spacing, as the mapper's sample cap sees it.
double Diagonal(int n)
{
  return std::sqrt(3.0) * (n - 1);
}

double Seconds(std::chrono::steady_clock::time_point since)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}
}

TEST(StepLength, TenThousandthOfAVoxelIsCappedWithOneWarning)
{
  // 1e-4 voxel on a 16^3 phantom: 259 809 samples on the diagonal; the default cap (1000)
  // cuts the rays, the mapper warns once per (cap, step) and the frame finishes at once.
  auto image = Phantom(16);
  Scene scene(image, 32);
  scene.Mapper->SetMaximumNumberOfSamples(1000);
  scene.Mapper->SetSampleDistance(1e-4);
  const auto start = std::chrono::steady_clock::now();
  Frame first = Checked(scene, "step 1e-4, cap 1000", 0);
  Checked(scene, "step 1e-4, cap 1000, again", 0);
  const double seconds = Seconds(start);
  const double needed = std::ceil(Diagonal(16) / 1e-4) + 1.0;
  std::ostringstream expected;
  expected << "rays are cut at 1000 samples but the longest needs " << needed;
  EXPECT_EQ(Messages::Count(scene.Log->Warnings, expected.str()), 1u) << scene.Log->Warnings;
  EXPECT_EQ(Messages::Count(scene.Log->Warnings, "rays are cut"), 1u) << scene.Log->Warnings;
  EXPECT_EQ(scene.Log->Errors, "");
  EXPECT_LT(seconds, 30.0);
  EXPECT_TRUE(AlphaNonDecreasing(scene, 512));
  Report("step 1e-4 voxel, cap 1000: two frames in " + Fmt(seconds, 3) + " s, coverage " +
    Fmt(Coverage(first), 3));

  // Marching every ray to its end (cap 0) at 1e-4 voxel: alpha only grows from the truncated
  // frame, and either the image converges to the one at a 500 times larger step or the
  // mapper says the rays are cut (HardSampleLimit): never a silently shortened ray.
  scene.Mapper->SetMaximumNumberOfSamples(0);
  scene.Log->Clear();
  const auto fullStart = std::chrono::steady_clock::now();
  Frame full = Checked(scene, "step 1e-4, every sample", 0);
  const double fullSeconds = Seconds(fullStart);
  double worstDrop = 0.0;
  for (size_t p = 3; p < full.RGBA.size(); p += 4)
  {
    worstDrop = std::max(worstDrop, static_cast<double>(first.RGBA[p] - full.RGBA[p]));
  }
  EXPECT_LE(worstDrop, 1e-6) << "the truncated ray holds more alpha than the whole ray";
  const bool warned = scene.Log->Warnings.find("rays are cut") != std::string::npos;
  scene.Mapper->SetSampleDistance(0.05);
  Frame coarse = Checked(scene, "step 0.05");
  const double difference = MaxDifference(full, coarse);
  EXPECT_TRUE(warned || difference < 2 * Level)
    << "rays silently shortened: max difference to step 0.05 is " << difference * 255 << "/255";
  Report("step 1e-4 voxel, every sample (" + Fmt(needed, 7) + " on the diagonal): " +
    Fmt(fullSeconds, 3) + " s; max |1e-4 - 0.05 voxel| = " + Fmt(difference * 255, 3) +
    "/255; truncation warned: " + (warned ? "yes" : "no"));
}

TEST(StepLength, TenThousandthOfAVoxelConvergesBelowTheSampleLimit)
{
  // A 4^3 phantom: 51 963 samples of 1e-4 voxel on the diagonal, under HardSampleLimit: every
  // ray is marched to its end, without a warning, and the image is the one at 0.05 voxel.
  auto image = Phantom(4);
  Scene scene(image, 24);
  scene.Ramp(image->GetScalarRange(), 0.3);
  scene.Mapper->SetMaximumNumberOfSamples(0);
  scene.Mapper->SetSampleDistance(1e-4);
  Frame fine = Checked(scene, "4^3, step 1e-4", 0);
  EXPECT_EQ(scene.Log->Warnings, "");
  scene.Mapper->SetSampleDistance(0.05);
  Frame coarse = Checked(scene, "4^3, step 0.05");
  EXPECT_GT(Coverage(coarse), 0.1);
  EXPECT_LT(MaxDifference(fine, coarse), 2 * Level);
  Report("4^3 at 1e-4 voxel vs 0.05 voxel: max difference " +
    Fmt(MaxDifference(fine, coarse) * 255, 3) + "/255");
}

namespace
{
// Parallel rays through a uniform block holding n samples (the chord is (n + 0.5) steps) of
// optical depth 3: how many samples the frame holds, from its transmittance (n - 0.77 when
// every one is taken: the half step at the chord's end), and the warnings. A driver that
// stops shader loops early (llvmpipe counts the passes of all of a fragment's loops, the
// nested loop's outer ones and any loop before the marching one included) would leave out
// the last samples.
double SamplesAlongUniformRays(int n, std::string& warnings)
{
  const double step = 1e-3;
  const double chord = (n + 0.5) * step;
  // A thin column (1e-3 across) so that its diagonal, which sets the sample cap, is the chord.
  const double spacing[3] = { 1e-3 / 3.0, 1e-3 / 3.0, chord / 8.0 };
  auto block = Constant(4, 4, 9, 1.0, VTK_FLOAT, spacing);
  Scene scene(block, 8);
  const double a = 1.0 - std::exp(-3.0 / chord);
  const double white[3] = { 1.0, 1.0, 1.0 };
  scene.Uniform(white, a);
  scene.Mapper->SetSampleDistance(step);
  scene.LookAlong(2, -1, 3e-4);
  Frame frame = Checked(scene, "n = " + std::to_string(n), 0);
  warnings = scene.Log->Warnings;
  const double got = frame.Alpha(4, 4);
  const double samples = std::log(1.0 - got) / std::log(1.0 - a) / step;
  Report("rays of " + std::to_string(n) + " samples: alpha " + Fmt(got, 8) + ", expected " +
    Fmt(1.0 - std::pow(1.0 - a, n * step), 8) + " (the frame holds " + Fmt(samples, 7) +
    " samples)");
  return samples;
}
} // namespace

TEST(StepLength, RaysJustUnderTheSampleLimitAreNotCutSilently)
{
  // n = HardSampleLimit - 5: no warning, and alpha 1 - (1 - a)^(n ds).
  const int n = vtkRayMarchVolumeMapper::HardSampleLimit - 5;
  std::string warnings;
  const double samples = SamplesAlongUniformRays(n, warnings);
  EXPECT_EQ(warnings, "");
  EXPECT_NEAR(samples, n, 3.0) << "samples left out without a warning";
}

TEST(StepLength, RaysOneSampleUnderTheSampleLimitKeepEverySample)
{
  // n = HardSampleLimit - 1: the cap (the longest ray, the box's diagonal, needs one more)
  // warns, but these rays fit under it and take every sample. Two loops before the marching
  // loop (raySampleCount's first version) cost them their last sample: n - 1.76.
  const int n = vtkRayMarchVolumeMapper::HardSampleLimit - 1;
  std::string warnings;
  const double samples = SamplesAlongUniformRays(n, warnings);
  EXPECT_NE(warnings.find("rays are cut"), std::string::npos) << warnings;
  EXPECT_NEAR(samples, n, 1.0) << "samples left out under the cap";
}

TEST(StepLength, HardSampleLimitStopsAnUnboundedRequest)
{
  // MaximumNumberOfSamples 0 asks for every sample, but 2e-5 voxel on the 16^3 diagonal would
  // be 1.3 million: HardSampleLimit caps it, with a warning that names the cap.
  auto image = Phantom(16);
  Scene scene(image, 16);
  scene.Mapper->SetMaximumNumberOfSamples(0);
  scene.Mapper->SetSampleDistance(2e-5);
  const auto start = std::chrono::steady_clock::now();
  Checked(scene, "step 2e-5, cap 0", 0);
  const double seconds = Seconds(start);
  const std::string text =
    "rays are cut at " + std::to_string(vtkRayMarchVolumeMapper::HardSampleLimit) + " samples";
  EXPECT_EQ(Messages::Count(scene.Log->Warnings, text), 1u) << scene.Log->Warnings;
  EXPECT_LT(seconds, 60.0);
  const std::string& warning = scene.Log->Warnings;
  const size_t body = warning.find("rays are cut");
  Report("step 2e-5 voxel, cap 0 -> HardSampleLimit " +
    std::to_string(vtkRayMarchVolumeMapper::HardSampleLimit) + ": " + Fmt(seconds, 3) +
    " s; warning: '" +
    (body == std::string::npos ? std::string()
                               : warning.substr(body, warning.find('\n', body) - body)) +
    "'");
}

TEST(StepLength, OneVoxelWholeVolumeTenTimesAreBounded)
{
  // Steps of one voxel, the volume's extent (31 voxels: only the longest, oblique rays take
  // a sample) and ten times that (no ray takes one), in both compositing models and both
  // classifications that have a step-dependent opacity.
  auto image = Phantom(32);
  for (int compositing :
    { vtkRayMarchVolumeMapper::OPACITY_CORRECTED, vtkRayMarchVolumeMapper::FIRST_ORDER })
  {
    for (int classification :
      { vtkRayMarchVolumeMapper::TRANSFER_FUNCTION, vtkRayMarchVolumeMapper::GRAYSCALE })
    {
      Scene scene(image, 48);
      scene.Mapper->SetCompositing(compositing);
      scene.Mapper->SetClassification(classification);
      scene.Ramp(image->GetScalarRange(), 0.3);
      for (double step : { 1.0, 31.0, 310.0 })
      {
        scene.Mapper->SetSampleDistance(step);
        const std::string label = "compositing " + std::to_string(compositing) +
          ", classification " + std::to_string(classification) + ", step " + Fmt(step);
        Frame frame = CheckedAlongRays(scene, label, 64);
        EXPECT_EQ(scene.Log->Errors, "") << label;
        // At 310 voxels no sample lies inside: the first is one whole step in.
        if (step > Diagonal(32))
        {
          EXPECT_EQ(Coverage(frame), 0.0) << label;
        }
        else if (step == 1.0)
        {
          EXPECT_GT(Coverage(frame), 0.2) << label;
        }
        Report(label + ": coverage " + Fmt(Coverage(frame), 3));
      }
    }
  }
}

TEST(StepLength, FirstOrderIsBoundedAtEveryStep)
{
  // The lab's first-order model with a dense classification: the weight ds * alpha exceeds
  // 1 at large steps and is clamped, so nothing leaves [0, 1] (1e-4 voxel capped at 1000).
  auto image = Phantom(32);
  Scene scene(image, 48);
  scene.Mapper->SetCompositing(vtkRayMarchVolumeMapper::FIRST_ORDER);
  scene.Mapper->SetMaximumNumberOfSamples(1000);
  scene.Ramp(image->GetScalarRange(), 1.0);
  for (int classification : { vtkRayMarchVolumeMapper::TRANSFER_FUNCTION,
         vtkRayMarchVolumeMapper::GRAYSCALE,
         vtkRayMarchVolumeMapper::LOOKUP_TABLE })
  {
    vtkNew<vtkFloatArray> table;
    table->SetNumberOfComponents(4);
    for (int i = 0; i < 8; ++i)
    {
      const float v = i / 7.0f;
      const float rgba[4] = { 1.0f, v, 1.0f - v, v };
      table->InsertNextTypedTuple(rgba);
    }
    scene.Mapper->SetLookupTable(table);
    scene.Mapper->SetClassification(classification);
    for (double step : { 1e-4, 1.0, 31.0, 310.0 })
    {
      scene.Mapper->SetSampleDistance(step);
      const std::string label =
        "first order, classification " + std::to_string(classification) + ", step " + Fmt(step);
      CheckedAlongRays(scene, label, 64);
      EXPECT_EQ(scene.Log->Errors, "") << label;
    }
  }
}

TEST(StepLength, PreIntegrationIsBoundedAtEveryStep)
{
  // Pre-integration scales the segments at a ray's two ends to their length (opacity
  // 1 - exp(-T)^f, with exp(-T) the whole step's transmittance, stored beside the table):
  // from 1e-4 voxel (capped at 1000 samples) to ten times the volume, where every ray is one
  // such segment, jitter off and on (a first segment of any fraction of a step, 0 included),
  // on a dense classification: bounded, alpha non-decreasing along the rays, no error.
  auto image = Phantom(32);
  Scene scene(image, 48);
  scene.Mapper->PreIntegrationOn();
  scene.Mapper->SetMaximumNumberOfSamples(1000);
  scene.Ramp(image->GetScalarRange(), 1.0);
  for (bool jitter : { false, true })
  {
    scene.Mapper->SetUseJittering(jitter);
    for (double step : { 1e-4, 1.0, 31.0, 310.0 })
    {
      scene.Mapper->SetSampleDistance(step);
      const std::string label =
        std::string("pre-integrated") + (jitter ? ", jitter" : "") + ", step " + Fmt(step);
      Frame frame = CheckedAlongRays(scene, label, 64);
      EXPECT_EQ(scene.Log->Errors, "") << label;
      EXPECT_EQ(NonFinite(frame), 0u) << label;
      EXPECT_NE(std::string(scene.Mapper->GetLastFragmentShaderSource()).find("in_preIntegrated"),
        std::string::npos)
        << label;
      if (step == 310.0)
      {
        EXPECT_NE(
          scene.Log->Warnings.find("each ray is one pre-integrated segment"), std::string::npos)
          << label << ": warnings '" << scene.Log->Warnings << "'";
      }
      Report(label + ": coverage " + Fmt(Coverage(frame), 3));
    }
  }
}

TEST(StepLength, ConvergesAsTheStepShrinks)
{
  // Opacity-corrected compositing is consistent: halving the step changes the image less and
  // less (successive max differences shrink, the last below 1/255).
  auto image = Phantom(32);
  Scene scene(image, 48);
  scene.Ramp(image->GetScalarRange(), 0.2);
  std::vector<Frame> frames;
  std::string figures;
  for (double step : { 2.0, 1.0, 0.5, 0.25, 0.125, 0.0625 })
  {
    scene.Mapper->SetSampleDistance(step);
    frames.push_back(Checked(scene, "step " + Fmt(step)));
  }
  std::vector<double> differences;
  for (size_t i = 1; i < frames.size(); ++i)
  {
    differences.push_back(MaxDifference(frames[i - 1], frames[i]));
    figures += " " + Fmt(differences.back() * 255, 3);
  }
  Report("max difference (levels) between steps 2/1/0.5/0.25/0.125/0.0625:" + figures);
  EXPECT_LT(differences.back(), differences.front());
  EXPECT_LT(differences.back(), Level);
}

TEST(StepLength, TenTimesTheVolumeIsNotSilentlyBlack)
{
  // A step longer than every ray: the first sample lies one whole step past the entry, far
  // outside the box (VTK's rule takes it there: it reads the box's edge, here empty), so the
  // frame is empty. A silently black image is a failure of the stability matrix: the mapper
  // must say why (a warning naming SampleDistance).
  auto image = Phantom(32);
  Scene scene(image, 48);
  scene.Ramp(image->GetScalarRange(), 0.3);
  scene.Mapper->SetSampleDistance(10 * 31.0);
  Frame frame = Checked(scene, "step 310");
  ASSERT_EQ(Coverage(frame), 0.0);
  EXPECT_NE(scene.Log->Warnings.find("SampleDistance"), std::string::npos)
    << "an empty frame without a word; warnings: '" << scene.Log->Warnings << "'";
  // vtkGPUVolumeRayCastMapper, for comparison: the same (its first sample is a step in).
  auto vtk = VTKMapper(image, 10 * 31.0);
  Frame theirs = scene.FloatWith(vtk);
  EXPECT_EQ(theirs.GLError, static_cast<unsigned int>(GL_NO_ERROR));
  EXPECT_EQ(NonFinite(theirs), 0u);
  Report("step 310 (10 x the volume): our coverage " + Fmt(Coverage(frame)) +
    ", vtkGPUVolumeRayCastMapper coverage " + Fmt(Coverage(theirs)));
}
