// Progressive refinement of vtkRayMarchVolumeMapper (issue #18, item 2): the accumulated
// frames are the mean of the jittered frames they stand for, every kind of change restarts
// the mean, and the mean converges towards the reference renderer's image.
#include "RayMarchTestUtilities.h"

#include "vtkRayMarchProgressiveRefinement.h"
#include "vtkRayMarchReferenceRenderer.h"
#include "vtkRayMarchVolumeMapper.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr int ImageSize = 96;
constexpr int PhantomSize = 48;

// One window (single-sampled) with the phantom, a smooth ramp of colour and opacity over its
// scalar range, an oblique camera, the step given; progressive refinement off.
struct Stage
{
  vtkSmartPointer<vtkImageData> Image = raymarch_test::Phantom(PhantomSize);
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRayMarchVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;
  vtkNew<vtkColorTransferFunction> Color;
  vtkNew<vtkPiecewiseFunction> Opacity;
  int Converged = 0; // ProgressiveRefinementConvergedEvent count
  int ConvergedFrames = -1;
  vtkNew<vtkCallbackCommand> OnConverged;

  explicit Stage(double step = 2.0)
  {
    this->Window->SetSize(ImageSize, ImageSize);
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->AddRenderer(this->Renderer);
    this->Mapper->SetInputData(this->Image);
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Mapper->SetSampleDistance(step);
    // Colour and opacity over the normalized density d (the phantom's tissue 0.15, muscle
    // 0.265, bone 0.5 to 1), linear between the points.
    const double* range = this->Image->GetScalarRange();
    const double points[][5] = { { 0.0, 0.2, 0.1, 0.1, 0.0 },
      { 0.15, 0.8, 0.4, 0.3, 0.15 },
      { 0.3, 0.3, 0.8, 0.4, 0.3 },
      { 1.0, 1.0, 1.0, 1.0, 0.8 } };
    for (const auto& p : points)
    {
      const double s = range[0] + p[0] * (range[1] - range[0]);
      this->Color->AddRGBPoint(s, p[1], p[2], p[3]);
      this->Opacity->AddPoint(s, p[4]);
    }
    this->Property->SetColor(this->Color);
    this->Property->SetScalarOpacity(this->Opacity);
    this->Property->SetInterpolationTypeToLinear();
    this->Property->SetScalarOpacityUnitDistance(2.0);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Azimuth(30);
    this->Renderer->GetActiveCamera()->Elevation(20);
    this->Renderer->ResetCameraClippingRange();
    this->OnConverged->SetClientData(this);
    this->OnConverged->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* data)
      {
        auto* self = static_cast<Stage*>(client);
        ++self->Converged;
        self->ConvergedFrames = data ? *static_cast<int*>(data) : -1;
      });
    this->Mapper->AddObserver(
      vtkRayMarchVolumeMapper::ProgressiveRefinementConvergedEvent, this->OnConverged);
  }

  /// One frame of the mapper alone into a float target: the shader's (or the mean's) own
  /// values, premultiplied, over 0. The window's own render draws no volume (hidden).
  std::vector<float> Float()
  {
    return raymarch_test::RenderVolumeToFloat(this->Window, this->Renderer, this->Volume);
  }

  /// The window's 8-bit RGB pixels after one render (read without rendering again: one
  /// frame each).
  std::vector<int> Pixels()
  {
    this->Window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    vtkImageData* image = grab->GetOutput();
    const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer());
    return std::vector<int>(p, p + 3 * image->GetNumberOfPoints());
  }

  /// The reference renderer's premultiplied RGBA of this scene (exact model, fine step).
  std::vector<float> Reference()
  {
    vtkNew<vtkRayMarchReferenceRenderer> reference;
    reference->SetSampleDistanceInVoxels(1.0 / 16.0);
    std::vector<float> rgba = raymarch_test::ReferenceRGBA(
      reference, this->Image, this->Property, this->Renderer, this->Volume, ImageSize);
    if (rgba.empty())
    {
      ADD_FAILURE() << "the reference renderer failed";
    }
    return rgba;
  }
};

double LargestDifference(const std::vector<float>& a, const std::vector<double>& b)
{
  double largest = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    largest = std::max(largest, std::abs(a[i] - b[i]));
  }
  return largest;
}

// The mean, in double, of K separate frames drawn by `render` with refinement off,
// UseJittering on and JitterRotation r_0 .. r_{K-1}, and the first of them in `first`; the
// mapper is then left ready for refinement (jitter and rotation back to off and 0:
// refinement jitters whatever they say).
template<typename Render, typename Frame>
std::vector<double> MeanOfJitteredFrames(Stage& stage, int K, Render render, Frame& first)
{
  std::vector<double> mean;
  stage.Mapper->SetUseJittering(1);
  for (int k = 0; k < K; ++k)
  {
    stage.Mapper->SetJitterRotation(vtkRayMarchProgressiveRefinement::Rotation(k));
    const Frame frame = render();
    first = k == 0 ? frame : first;
    mean.resize(frame.size(), 0.0);
    for (size_t i = 0; i < frame.size(); ++i)
    {
      mean[i] += frame[i] / static_cast<double>(K);
    }
  }
  stage.Mapper->SetUseJittering(0);
  stage.Mapper->SetJitterRotation(0.0);
  return mean;
}

double MSE(const std::vector<float>& a, const std::vector<float>& b)
{
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    sum += (static_cast<double>(a[i]) - b[i]) * (static_cast<double>(a[i]) - b[i]);
  }
  return sum / static_cast<double>(a.size());
}
}

TEST(ProgressiveRefinement, MeanOfKFramesIsTheMeanOfKJitteredRenders)
{
  // K accumulated frames against the mean, taken here in double, of K separate renders with
  // refinement off, UseJittering on and JitterRotation r_0 .. r_{K-1}; both read back in
  // float (the mapper's own values), so the only difference is float rounding of the sum.
  const int K = 8;
  Stage stage;
  stage.Volume->SetVisibility(0); // the window's render draws no volume: Float() draws it
  std::vector<float> first;
  const std::vector<double> mean = MeanOfJitteredFrames(
    stage, K, [&] { return stage.Float(); }, first);
  stage.Mapper->ProgressiveRefinementOn();
  stage.Mapper->SetProgressiveFrames(K);
  std::vector<float> progressive;
  for (int k = 0; k < K; ++k)
  {
    progressive = stage.Float();
    EXPECT_EQ(stage.Mapper->GetProgressiveFrameCount(), k + 1);
    EXPECT_EQ(stage.Converged, k == K - 1 ? 1 : 0) << "after frame " << k + 1;
  }
  EXPECT_EQ(stage.ConvergedFrames, K);
  const double difference = LargestDifference(progressive, mean);
  const double fromFirst = LargestDifference(first, mean);
  std::cout << "largest difference to the mean of " << K << " renders: " << difference
            << " (the first render alone: " << fromFirst << ")\n";
  EXPECT_LE(difference, 1e-5);
  EXPECT_GT(fromFirst, 2.0 / 255.0)
    << "the jittered frames must differ, or the test proves nothing";

  // Converged: the next frames draw the same mean, marching nothing, and fire no event.
  for (int extra = 0; extra < 2; ++extra)
  {
    EXPECT_EQ(stage.Float(), progressive);
    EXPECT_EQ(stage.Mapper->GetProgressiveFrameCount(), K);
  }
  EXPECT_EQ(stage.Converged, 1);
}

TEST(ProgressiveRefinement, AtAReducedImageSampleDistance)
{
  // ImageSampleDistance 2: each frame's rays for a 48 x 48 viewport, the float mean drawn
  // back bilinearly. The separate reduced renders pass through the 8-bit reduced target:
  // rounded by half a level, then filtered by llvmpipe in 8-bit arithmetic (its weights and
  // sums in 1/256 steps: up to a level more; measured 1.03 levels in all).
  const int K = 4;
  Stage stage;
  stage.Volume->SetVisibility(0);
  stage.Mapper->SetImageSampleDistance(2.0);
  std::vector<float> first;
  const std::vector<double> mean = MeanOfJitteredFrames(
    stage, K, [&] { return stage.Float(); }, first);
  stage.Mapper->ProgressiveRefinementOn();
  std::vector<float> progressive;
  for (int k = 0; k < K; ++k)
  {
    progressive = stage.Float();
  }
  EXPECT_EQ(stage.Mapper->GetProgressiveFrameCount(), K);
  const double difference = LargestDifference(progressive, mean);
  std::cout << "ImageSampleDistance 2: largest difference to the mean of " << K
            << " renders: " << difference << " (the first alone: " << LargestDifference(first, mean)
            << ")\n";
  EXPECT_LE(difference, 1.5 / 255.0);
  EXPECT_GT(LargestDifference(first, mean), 2.0 / 255.0);
}

TEST(ProgressiveRefinement, PreviewMarchesTheFirstStepAndIsNotCounted)
{
  // ProgressiveFirstStep 8 (the step is 2): the first frame after a change is the frame at
  // step 8 with the first rotation (0), alone; the next frame starts the mean at step 2.
  Stage stage;
  stage.Volume->SetVisibility(0);
  stage.Mapper->SetUseJittering(1);
  stage.Mapper->SetSampleDistance(8.0);
  const std::vector<float> coarse = stage.Float();
  stage.Mapper->SetSampleDistance(2.0);
  const std::vector<float> fine = stage.Float();
  stage.Mapper->SetUseJittering(0);
  stage.Mapper->ProgressiveRefinementOn();
  stage.Mapper->SetProgressiveFirstStep(8.0);
  const std::vector<float> preview = stage.Float();
  EXPECT_EQ(stage.Mapper->GetProgressiveFrameCount(), 0);
  EXPECT_DOUBLE_EQ(stage.Mapper->GetActualSampleDistance(), 8.0);
  EXPECT_LE(LargestDifference(preview, std::vector<double>(coarse.begin(), coarse.end())), 1e-6);
  const std::vector<float> firstOfMean = stage.Float();
  EXPECT_EQ(stage.Mapper->GetProgressiveFrameCount(), 1);
  EXPECT_DOUBLE_EQ(stage.Mapper->GetActualSampleDistance(), 2.0);
  EXPECT_LE(LargestDifference(firstOfMean, std::vector<double>(fine.begin(), fine.end())), 1e-6);
  EXPECT_GT(LargestDifference(coarse, std::vector<double>(fine.begin(), fine.end())), 2.0 / 255.0);
  stage.Float();
  EXPECT_EQ(stage.Mapper->GetProgressiveFrameCount(), 2);
  stage.Renderer->GetActiveCamera()->Azimuth(3.0); // a change: the preview again
  stage.Float();
  EXPECT_EQ(stage.Mapper->GetProgressiveFrameCount(), 0);
  EXPECT_DOUBLE_EQ(stage.Mapper->GetActualSampleDistance(), 8.0);
}

TEST(ProgressiveRefinement, BadFirstStepIsRefused)
{
  vtkNew<vtkRayMarchVolumeMapper> mapper;
  raymarch_test::Messages messages(mapper);
  mapper->SetProgressiveFirstStep(4.0);
  for (double bad : { -1.0, std::nan(""), HUGE_VAL })
  {
    messages.Clear();
    mapper->SetProgressiveFirstStep(bad);
    EXPECT_DOUBLE_EQ(mapper->GetProgressiveFirstStep(), 4.0) << bad;
    EXPECT_NE(messages.Errors.find("ProgressiveFirstStep must be >= 0"), std::string::npos) << bad;
  }
  mapper->SetProgressiveFrames(0);
  EXPECT_EQ(mapper->GetProgressiveFrames(), 1);
}

TEST(ProgressiveRefinement, WindowFramesRespectOpaqueGeometry)
{
  // In the window, an opaque sphere half inside the volume on a grey background: the mean
  // of K progressive frames is the mean of K jittered frames, each 8-bit (rounded twice:
  // at most one level apart), and differs from a volume that ignored the sphere.
  const int K = 4;
  Stage stage;
  stage.Renderer->SetBackground(0.3, 0.3, 0.4);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(24.0, 24.0, 40.0);
  sphere->SetRadius(12.0);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(sphereMapper);
  stage.Renderer->AddActor(actor);
  stage.Renderer->ResetCameraClippingRange();
  std::vector<int> first;
  const std::vector<double> mean = MeanOfJitteredFrames(
    stage, K, [&] { return stage.Pixels(); }, first);
  stage.Mapper->ProgressiveRefinementOn();
  std::vector<int> progressive;
  for (int k = 0; k < K; ++k)
  {
    progressive = stage.Pixels();
  }
  EXPECT_EQ(stage.Mapper->GetProgressiveFrameCount(), K);
  // Largest and mean absolute difference, in 8-bit levels, to the mean of the K frames.
  // Also how many values lie more than 2 levels away.
  auto difference = [&](const std::vector<int>& image, double& largest, int& far)
  {
    double sum = 0.0;
    largest = 0.0;
    far = 0;
    for (size_t i = 0; i < mean.size(); ++i)
    {
      largest = std::max(largest, std::abs(image[i] - mean[i]));
      sum += std::abs(image[i] - mean[i]);
      far += std::abs(image[i] - mean[i]) > 2.0;
    }
    return sum / static_cast<double>(mean.size());
  };
  double largest = 0.0, firstLargest = 0.0;
  int far = 0, firstFar = 0;
  const double average = difference(progressive, largest, far);
  const double firstAverage = difference(first, firstLargest, firstFar);
  std::cout << "window: difference to the mean of " << K << " frames: largest " << largest
            << " levels, mean " << average << " (the first frame alone: " << firstLargest << ", "
            << firstAverage << ", " << firstFar << " values more than 2 levels away)\n";
  // Each 8-bit frame is rounded where llvmpipe blends it (the fragment's colour, its alpha
  // times what lies under it, the sum: up to 1.5 levels together), the mean of the K rounded
  // frames against one rounded mean: a level or two apart, none on average.
  EXPECT_LE(largest, 2.0);
  EXPECT_LE(average, 0.25);
  EXPECT_GT(firstFar, 100) << "the frames must differ, or the test proves nothing";

  actor->SetVisibility(0); // a restart; the volume now passes where the sphere was
  std::vector<int> without;
  for (int k = 0; k < K; ++k)
  {
    without = stage.Pixels();
  }
  EXPECT_EQ(stage.Mapper->GetProgressiveFrameCount(), K);
  size_t changed = 0;
  for (size_t i = 0; i < without.size(); ++i)
  {
    changed += std::abs(without[i] - progressive[i]) > 8;
  }
  EXPECT_GT(changed, 300u) << "the sphere must show in the volume's mean";
}

TEST(ProgressiveRefinement, MultisampledWindowDrawsTheMean)
{
  // VTK's default multisampled window (8 samples): the sum is single-sampled and drawn back
  // as a full-screen quad, so the frame is the single-sampled window's mean (resolved: the
  // same value in every sample of a pixel), to the 8-bit rounding of each.
  const int K = 4;
  std::vector<int> images[2];
  for (int samples : { 0, 8 })
  {
    Stage stage;
    stage.Window->SetMultiSamples(samples);
    stage.Mapper->ProgressiveRefinementOn();
    for (int k = 0; k < K; ++k)
    {
      images[samples > 0] = stage.Pixels();
    }
    EXPECT_EQ(stage.Mapper->GetProgressiveFrameCount(), K) << samples << " samples";
    EXPECT_EQ(raymarch_test::DrainGLErrors(), 0u) << samples << " samples";
  }
  int largest = 0;
  for (size_t i = 0; i < images[0].size(); ++i)
  {
    largest = std::max(largest, std::abs(images[0][i] - images[1][i]));
  }
  std::cout << "multisampled window against single-sampled: largest difference " << largest
            << " levels\n";
  EXPECT_LE(largest, 1);
}

// Each kind of change restarts the accumulation: three still frames count 1, 2, 3, the change,
// and the next frame counts 1 again. Without a change, the count goes on (NothingChanged).
// The scene: the stage, an opaque sphere beside the volume and one clipping plane.
struct Scene
{
  Stage S;
  vtkNew<vtkSphereSource> Sphere;
  vtkNew<vtkPolyDataMapper> SphereMapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkPlane> Plane;

  Scene()
  {
    this->Sphere->SetCenter(60.0, 24.0, 24.0);
    this->Sphere->SetRadius(5.0);
    this->SphereMapper->SetInputConnection(this->Sphere->GetOutputPort());
    this->Actor->SetMapper(this->SphereMapper);
    this->S.Renderer->AddActor(this->Actor);
    this->Plane->SetOrigin(30.0, 24.0, 24.0);
    this->Plane->SetNormal(-1.0, 0.0, 0.0);
    this->S.Mapper->AddClippingPlane(this->Plane);
  }
};

struct Change
{
  std::string Name;
  std::function<void(Scene&)> Apply;
};

class ProgressiveRestart : public ::testing::TestWithParam<Change>
{
};

TEST_P(ProgressiveRestart, TheNextFrameCountsOne)
{
  Scene scene;
  scene.S.Mapper->ProgressiveRefinementOn();
  scene.S.Mapper->SetProgressiveFrames(100);
  for (int k = 1; k <= 3; ++k)
  {
    scene.S.Window->Render();
    ASSERT_EQ(scene.S.Mapper->GetProgressiveFrameCount(), k) << "still frame " << k;
  }
  GetParam().Apply(scene);
  scene.S.Window->Render();
  const int expected = GetParam().Name == "NothingChanged" ? 4 : 1;
  EXPECT_EQ(scene.S.Mapper->GetProgressiveFrameCount(), expected) << GetParam().Name;
  scene.S.Window->Render();
  EXPECT_EQ(scene.S.Mapper->GetProgressiveFrameCount(), expected + 1) << "and it accumulates again";
}

INSTANTIATE_TEST_SUITE_P(EachKind,
  ProgressiveRestart,
  ::testing::Values(Change{ "NothingChanged", [](Scene&) {} },
    Change{ "CameraMoved", [](Scene& s) { s.S.Renderer->GetActiveCamera()->Azimuth(5.0); } },
    Change{ "PropertyChanged", [](Scene& s) { s.S.Property->SetScalarOpacityUnitDistance(3.0); } },
    Change{ "TransferFunctionEdited",
      [](Scene& s) { s.S.Opacity->AddPoint(s.S.Image->GetScalarRange()[1] * 0.5, 0.2); } },
    Change{ "InputModified", [](Scene& s) { s.S.Image->Modified(); } },
    Change{ "ClippingPlaneAdded",
      [](Scene& s)
      {
        vtkNew<vtkPlane> plane;
        plane->SetOrigin(24.0, 24.0, 24.0);
        plane->SetNormal(0.0, 1.0, 0.0);
        s.S.Mapper->AddClippingPlane(plane);
      } },
    Change{ "ClippingPlaneMoved", [](Scene& s) { s.Plane->SetOrigin(26.0, 24.0, 24.0); } },
    Change{ "CroppingOn",
      [](Scene& s)
      {
        s.S.Mapper->SetCroppingRegionPlanes(8, 40, 8, 40, 8, 40);
        s.S.Mapper->CroppingOn();
      } },
    Change{ "MapperSettingChanged", [](Scene& s) { s.S.Mapper->SetSampleDistance(1.5); } },
    Change{ "WindowResized", [](Scene& s) { s.S.Window->SetSize(ImageSize - 16, ImageSize); } },
    Change{ "VolumeMoved", [](Scene& s) { s.S.Volume->SetPosition(1.0, 0.0, 0.0); } },
    Change{ "LightChanged",
      [](Scene& s)
      {
        auto* light = vtkLight::SafeDownCast(s.S.Renderer->GetLights()->GetItemAsObject(0));
        ASSERT_NE(light, nullptr);
        light->SetIntensity(0.5);
      } },
    Change{ "OpaqueActorMoved", [](Scene& s) { s.Actor->SetPosition(-2.0, 0.0, 0.0); } },
    Change{ "OpaqueActorHidden", [](Scene& s) { s.Actor->SetVisibility(0); } },
    Change{ "OpaqueActorInputChanged", [](Scene& s) { s.Sphere->SetRadius(6.0); } }),
  [](const ::testing::TestParamInfo<Change>& info) { return info.param.Name; });

TEST(ProgressiveRefinement, ErrorToTheReferenceFallsWithK)
{
  // The exact model (VTKCompatible off) at a coarse step, 2 voxels, against the reference
  // renderer at 1/16 voxel. One frame shows the step's wood grain; the mean of K frames
  // with rotations r_0 .. r_{K-1} samples each ray at K offsets of the step: its MSE should
  // fall at least as 1/K up to K = 16.
  for (int noise : { vtkRayMarchVolumeMapper::BLUE_NOISE, vtkRayMarchVolumeMapper::VTK_NOISE })
  {
    Stage stage(2.0);
    stage.Volume->SetVisibility(0);
    stage.Mapper->SetVTKCompatible(0);
    stage.Mapper->SetJitterNoise(noise);
    stage.Mapper->ProgressiveRefinementOn();
    const std::vector<float> reference = stage.Reference();
    ASSERT_FALSE(reference.empty());
    std::vector<double> mse;
    for (int k = 1; k <= 16; ++k)
    {
      const std::vector<float> frame = stage.Float();
      if ((k & (k - 1)) == 0)
      {
        mse.push_back(MSE(frame, reference));
      }
    }
    // The slope of log MSE against log K, by least squares over K = 1, 2, 4, 8, 16.
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const int n = static_cast<int>(mse.size());
    for (int i = 0; i < n; ++i)
    {
      const double x = std::log(std::pow(2.0, i)), y = std::log(mse[i]);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
    }
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    const char* name = noise == vtkRayMarchVolumeMapper::BLUE_NOISE ? "blue" : "VTK";
    std::cout << name << " noise, MSE to the reference at K = 1, 2, 4, 8, 16:";
    for (double e : mse)
    {
      std::cout << " " << e;
    }
    std::cout << "; MSE(1) / MSE(16) = " << mse.front() / mse.back() << ", exponent " << slope
              << "\n";
    EXPECT_LE(mse.back(), mse.front() / 16.0) << name << " noise";
  }
}

TEST(ProgressiveRefinement, HalvingsGoBelowTheStepsPlateau)
{
  // The mean of jittered frames at a step s converges to the offset-averaged image at s, whose
  // bias to the exact integral grows with s (compositing is not linear in the samples), most
  // at a steep opacity step: here the bone's surface, opacity 0 below d = 0.45 and 0.9 from
  // d = 0.5, per voxel. The exact model at 2 voxels: 8 frames at s (halvings 0) against 8
  // frames at each of s, s / 2, s / 4 (halvings 2). The halved mean must be well below the
  // plateau (MSE at most a quarter of it) and converge at level 2, step s / 4.
  Stage stage(2.0);
  const double* range = stage.Image->GetScalarRange();
  stage.Opacity->RemoveAllPoints();
  stage.Opacity->AddPoint(range[0] + 0.45 * (range[1] - range[0]), 0.0);
  stage.Opacity->AddPoint(range[0] + 0.5 * (range[1] - range[0]), 0.9);
  stage.Property->SetScalarOpacityUnitDistance(1.0);
  stage.Volume->SetVisibility(0);
  stage.Mapper->SetVTKCompatible(0);
  stage.Mapper->ProgressiveRefinementOn();
  stage.Mapper->SetProgressiveFrames(8);
  const std::vector<float> reference = stage.Reference();
  ASSERT_FALSE(reference.empty());
  std::vector<float> plateau;
  for (int k = 0; k < 8; ++k)
  {
    plateau = stage.Float();
  }
  EXPECT_TRUE(stage.Mapper->GetProgressiveRefinementConverged());
  stage.Mapper->SetProgressiveHalvings(2); // a setting: refinement restarts
  std::vector<float> halved;
  for (int frame = 0; frame < 24; ++frame)
  {
    halved = stage.Float();
    EXPECT_EQ(stage.Mapper->GetProgressiveLevel(), frame / 8) << frame;
    EXPECT_EQ(stage.Mapper->GetProgressiveRefinementConverged(), frame == 23) << frame;
  }
  EXPECT_DOUBLE_EQ(stage.Mapper->GetActualSampleDistance(), 0.5);
  const double msePlateau = MSE(plateau, reference);
  const double mseHalved = MSE(halved, reference);
  std::cout << "MSE to the reference: 8 frames at 2 voxels " << msePlateau
            << ", 8 frames each at 2, 1, 1/2 voxels " << mseHalved << "\n";
  EXPECT_LE(mseHalved, msePlateau / 4.0);
}
