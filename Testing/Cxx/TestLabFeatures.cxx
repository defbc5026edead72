// The lab's features in vtkRayMarchVolumeMapper, proven by properties that must hold and,
// where VTK has the same feature, by comparison with vtkGPUVolumeRayCastMapper.
#include "RayMarchTestUtilities.h"

#include "vtkRayMarchImageMetrics.h"
#include "vtkRayMarchNoiseTexture.h"
#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchReferenceRenderer.h"
#include "vtkRayMarchTissuePreset.h"
#include "vtkRayMarchVolumeMapper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace
{
constexpr int ImageSize = 128;

using raymarch_test::Phantom;

// A window, a renderer looking obliquely at the volume, one volume.
struct Stage
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRayMarchVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;
  vtkNew<vtkVolumeProperty> Property;

  explicit Stage(vtkImageData* image)
  {
    this->Window->SetSize(ImageSize, ImageSize);
    this->Window->SetMultiSamples(0);
    this->Window->SetOffScreenRendering(1);
    this->Window->AddRenderer(this->Renderer);
    this->Mapper->SetInputData(image);
    this->Mapper->SetMaximumNumberOfSamples(0);
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Mapper->SetSampleDistance(0.5);
    this->Property->SetInterpolationTypeToLinear();
    vtkRayMarchTissuePreset::ApplyToProperty(this->Property, image->GetScalarRange());
    this->Property->SetScalarOpacityUnitDistance(20.0);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
    this->Renderer->ResetCamera();
    this->Renderer->GetActiveCamera()->Azimuth(30);
    this->Renderer->GetActiveCamera()->Elevation(20);
    this->Renderer->ResetCameraClippingRange();
  }

  std::vector<float> Float()
  {
    return raymarch_test::RenderVolumeToFloat(this->Window, this->Renderer, this->Volume);
  }

  /// vtkRayMarchReferenceRenderer's premultiplied RGBA of this stage's scene (its camera,
  /// volume matrix, property and the mapper's clipping planes), with LinearScalarStepInVoxels
  /// @p linearScalarStep (0: the data itself); empty, with a test failure, when it fails.
  std::vector<float> Reference(vtkImageData* image, double linearScalarStep = 0.0)
  {
    vtkNew<vtkRayMarchReferenceRenderer> reference;
    reference->SetClippingPlanes(this->Mapper->GetClippingPlanes());
    reference->SetLinearScalarStepInVoxels(linearScalarStep);
    std::vector<float> rgba = raymarch_test::ReferenceRGBA(
      reference, image, this->Property, this->Renderer, this->Volume, ImageSize);
    if (rgba.empty())
    {
      ADD_FAILURE() << "the reference renderer failed";
    }
    return rgba;
  }
};

// RMSE over all channels of two float images.
double RMSE(const std::vector<float>& a, const std::vector<float>& b)
{
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    sum += (a[i] - b[i]) * (a[i] - b[i]);
  }
  return std::sqrt(sum / a.size());
}

// Every value finite, in [0, 1], and colour never above alpha (premultiplied).
::testing::AssertionResult Bounded(const std::vector<float>& rgba)
{
  for (size_t p = 0; p < rgba.size(); p += 4)
  {
    for (int c = 0; c < 4; ++c)
    {
      const float v = rgba[p + c];
      if (!std::isfinite(v) || v < 0.0f || v > 1.0f)
      {
        return ::testing::AssertionFailure() << "pixel " << p / 4 << " channel " << c << " = " << v;
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      if (rgba[p + c] > rgba[p + 3] + 1e-5f)
      {
        return ::testing::AssertionFailure()
          << "pixel " << p / 4 << " colour " << rgba[p + c] << " above alpha " << rgba[p + 3];
      }
    }
  }
  return ::testing::AssertionSuccess();
}

double CoveredShare(const std::vector<float>& rgba)
{
  size_t covered = 0;
  for (size_t p = 3; p < rgba.size(); p += 4)
  {
    covered += rgba[p] > 0.0f;
  }
  return static_cast<double>(covered) / (rgba.size() / 4);
}
}

TEST(LabFeatures, TissueTableHasTheLabsBands)
{
  auto table = vtkRayMarchTissuePreset::CreateLookupTable();
  ASSERT_EQ(table->GetNumberOfTuples(), 100);
  ASSERT_EQ(table->GetNumberOfComponents(), 4);
  for (int i = 0; i < 100; ++i)
  {
    double rgba[4];
    table->GetTuple(i, rgba);
    if (i < 25) // skin [0, 0.25): red, 0.5
    {
      EXPECT_EQ(rgba[0], 1.0);
      EXPECT_EQ(rgba[1], 0.0);
      EXPECT_EQ(rgba[3], 0.5);
    }
    else if (i < 28) // muscle [0.25, 0.28): green, 0.7
    {
      EXPECT_EQ(rgba[0], 0.0);
      EXPECT_EQ(rgba[1], 1.0);
      EXPECT_FLOAT_EQ(rgba[3], 0.7f);
    }
    else // bone: white, 1
    {
      EXPECT_EQ(rgba[0] + rgba[1] + rgba[2], 3.0);
      EXPECT_EQ(rgba[3], 1.0);
    }
  }
}

TEST(LabFeatures, PresetPropertyStepsAtTheBandEdges)
{
  vtkNew<vtkVolumeProperty> property;
  const double range[2] = { -1024, 3071 };
  vtkRayMarchTissuePreset::ApplyToProperty(property, range);
  auto at = [&](double d) { return range[0] + d * (range[1] - range[0]); };
  double rgb[3];
  property->GetRGBTransferFunction()->GetColor(at(0.2499), rgb);
  EXPECT_NEAR(rgb[0], 1.0, 1e-6);
  property->GetRGBTransferFunction()->GetColor(at(0.2501), rgb);
  EXPECT_NEAR(rgb[1], 1.0, 1e-6);
  property->GetRGBTransferFunction()->GetColor(at(0.2801), rgb);
  EXPECT_NEAR(rgb[0] + rgb[1] + rgb[2], 3.0, 1e-6);
  EXPECT_NEAR(property->GetScalarOpacity()->GetValue(at(0.1)), 0.5, 1e-9);
  EXPECT_NEAR(property->GetScalarOpacity()->GetValue(at(0.2501)), 0.7, 1e-9);
  EXPECT_NEAR(property->GetScalarOpacity()->GetValue(at(0.2799)), 0.7, 1e-9);
  EXPECT_NEAR(property->GetScalarOpacity()->GetValue(at(0.2801)), 1.0, 1e-9);
}

TEST(LabFeatures, LookupTableMatchesThePresetInBothMappers)
{
  // The lab's 1 x 100 table (nearest) in our mapper against the same preset as a property,
  // in our mapper and in vtkGPUVolumeRayCastMapper.
  auto image = Phantom(64);
  Stage stage(image);
  stage.Mapper->SetClassificationToLookupTable();
  stage.Mapper->SetLookupTable(vtkRayMarchTissuePreset::CreateLookupTable());
  auto table = raymarch_test::Capture(stage.Window);
  stage.Mapper->SetClassificationToTransferFunction();
  auto property = raymarch_test::Capture(stage.Window);
  vtkNew<vtkGPUVolumeRayCastMapper> vtk;
  vtk->SetInputData(image);
  vtk->SetAutoAdjustSampleDistances(0);
  vtk->SetSampleDistance(0.5);
  stage.Volume->SetMapper(vtk);
  auto vtkImage = raymarch_test::Capture(stage.Window);

  const auto ours = vtkRayMarchImageMetrics::Compare(table, property);
  const auto theirs = vtkRayMarchImageMetrics::Compare(table, vtkImage);
  std::cout << "lookup table vs property (ours): " << vtkRayMarchImageMetrics::Format(ours) << "\n"
            << "lookup table vs property (VTK):  " << vtkRayMarchImageMetrics::Format(theirs)
            << "\n";
  // Same bands, same steps: only where a sample lands within 1e-6 of an edge, or between two
  // entries of VTK's table, can they differ.
  EXPECT_GE(ours.PSNR, 40.0);
  EXPECT_GE(ours.Within2, 0.99);
  EXPECT_GE(theirs.PSNR, 40.0);
  EXPECT_GE(theirs.Within2, 0.99);
  EXPECT_GT(ours.Coverage, 0.2);
}

TEST(LabFeatures, LinearTableFilteringBlursTheEdgesNearestKeepsThem)
{
  auto image = Phantom(64);
  Stage stage(image);
  stage.Mapper->SetClassificationToLookupTable();
  stage.Mapper->SetLookupTable(vtkRayMarchTissuePreset::CreateLookupTable());
  stage.Mapper->SetLookupTableInterpolation(VTK_NEAREST_INTERPOLATION);
  auto nearest = stage.Float();
  stage.Mapper->SetLookupTableInterpolation(VTK_LINEAR_INTERPOLATION);
  auto linear = stage.Float();
  EXPECT_TRUE(Bounded(nearest));
  EXPECT_TRUE(Bounded(linear));
  EXPECT_GT(RMSE(nearest, linear), 1e-4) << "the filtering setting changed nothing";
}

TEST(LabFeatures, FirstOrderCompositingIsBoundedAtAnyStep)
{
  auto image = Phantom(48);
  for (int classification :
    { vtkRayMarchVolumeMapper::GRAYSCALE, vtkRayMarchVolumeMapper::LOOKUP_TABLE })
  {
    Stage stage(image);
    stage.Mapper->SetClassification(classification);
    stage.Mapper->SetLookupTable(vtkRayMarchTissuePreset::CreateLookupTable());
    stage.Mapper->SetCompositing(vtkRayMarchVolumeMapper::FIRST_ORDER);
    stage.Property->SetScalarOpacityUnitDistance(1.0);
    for (double step : { 0.05, 0.5, 2.0, 8.0, 40.0, 500.0 })
    {
      stage.Mapper->SetSampleDistance(step);
      auto rgba = stage.Float();
      EXPECT_TRUE(Bounded(rgba)) << "classification " << classification << " step " << step;
      if (step <= 40.0)
      {
        EXPECT_GT(CoveredShare(rgba), 0.1) << "step " << step;
      }
    }
  }
}

TEST(LabFeatures, JitteredFramesAverageTowardsTheSmallStepImage)
{
  // Smooth colours, large step: wood-grain aliasing without jitter. The mean of K frames,
  // each jittered by blue noise rotated by k * golden ratio, approaches the image at a
  // 16 times smaller step as K grows.
  auto image = Phantom(64);
  Stage stage(image);
  const double* range = image->GetScalarRange();
  auto s = [&](double d) { return range[0] + d * (range[1] - range[0]); };
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(s(0.0), 0.9, 0.5, 0.3);
  color->AddRGBPoint(s(1.0), 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(s(0.0), 0.0);
  opacity->AddPoint(s(0.1), 0.05);
  opacity->AddPoint(s(1.0), 0.3);
  stage.Property->SetColor(color);
  stage.Property->SetScalarOpacity(opacity);
  stage.Property->SetScalarOpacityUnitDistance(1.0);

  stage.Mapper->SetSampleDistance(0.125);
  const auto reference = stage.Float();
  stage.Mapper->SetSampleDistance(2.0);
  const auto plain = stage.Float();
  stage.Mapper->UseJitteringOn();
  std::vector<double> errors;
  std::vector<double> mean(reference.size(), 0.0);
  const double golden = 0.6180339887498949;
  int frames = 0;
  for (int k : { 1, 4, 16 })
  {
    for (; frames < k; ++frames)
    {
      stage.Mapper->SetJitterRotation(std::fmod(frames * golden, 1.0));
      const auto frame = stage.Float();
      for (size_t i = 0; i < frame.size(); ++i)
      {
        mean[i] += frame[i];
      }
    }
    std::vector<float> average(mean.size());
    for (size_t i = 0; i < mean.size(); ++i)
    {
      average[i] = static_cast<float>(mean[i] / frames);
    }
    errors.push_back(RMSE(average, reference));
  }
  std::cout << "RMSE to the small-step image: no jitter " << RMSE(plain, reference)
            << ", jitter K=1 " << errors[0] << ", K=4 " << errors[1] << ", K=16 " << errors[2]
            << "\n";
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
  EXPECT_LT(errors[2], 0.5 * errors[0]);
  EXPECT_LT(errors[2], RMSE(plain, reference));
}

TEST(LabFeatures, JitterNoiseKinds)
{
  auto image = Phantom(48);
  Stage stage(image);
  stage.Mapper->SetSampleDistance(1.5);
  const auto plain = stage.Float();
  stage.Mapper->UseJitteringOn();
  stage.Mapper->SetJitterNoise(vtkRayMarchVolumeMapper::BLUE_NOISE);
  const auto blue = stage.Float();
  stage.Mapper->SetJitterNoise(vtkRayMarchVolumeMapper::WHITE_NOISE);
  const auto white = stage.Float();
  EXPECT_GT(RMSE(blue, plain), 1e-3);
  EXPECT_GT(RMSE(white, blue), 1e-3);
  // A user image that is constant (just below 1) offsets every ray by one step, less 2^-24:
  // the same as no jitter.
  vtkNew<vtkImageData> user;
  user->SetDimensions(8, 8, 1);
  user->AllocateScalars(VTK_FLOAT, 1);
  user->GetPointData()->GetScalars()->Fill(1.0);
  stage.Mapper->SetJitterNoise(vtkRayMarchVolumeMapper::USER_NOISE);
  stage.Mapper->SetJitterNoiseImage(user);
  const auto constant = stage.Float();
  EXPECT_LT(RMSE(constant, plain), 1e-4);
  // A 3D image is refused with an error, and nothing is drawn.
  vtkNew<vtkImageData> volume;
  volume->SetDimensions(4, 4, 4);
  volume->AllocateScalars(VTK_FLOAT, 1);
  stage.Mapper->SetJitterNoiseImage(volume);
  testing::internal::CaptureStderr();
  const auto refused = stage.Float();
  const std::string messages = testing::internal::GetCapturedStderr();
  EXPECT_NE(messages.find("jitter noise image must be a 2D"), std::string::npos) << messages;
  EXPECT_EQ(CoveredShare(refused), 0.0);
}

TEST(LabFeatures, IsoSurfaceModels)
{
  auto image = Phantom(64);
  Stage stage(image);
  const double* range = image->GetScalarRange();
  stage.Property->GetIsoSurfaceValues()->SetValue(0, range[0] + 0.45 * (range[1] - range[0]));
  stage.Property->ShadeOn();
  stage.Mapper->SetBlendModeToIsoSurface();
  stage.Mapper->SetIsoSurfaceModel(vtkRayMarchVolumeMapper::LAB_ISOSURFACE);
  const auto lab = stage.Float();
  EXPECT_TRUE(Bounded(lab));
  // The lab's hit makes the pixel opaque: rays through the bone sphere (d >= 0.45 in its
  // core and shell) end with alpha 1; the centre pixel looks at it.
  const size_t centre = 4 * (static_cast<size_t>(ImageSize / 2) * ImageSize + ImageSize / 2);
  EXPECT_FLOAT_EQ(lab[centre + 3], 1.0f);
  stage.Mapper->SetIsoSurfaceModel(vtkRayMarchVolumeMapper::VTK_ISOSURFACE);
  const auto vtk = stage.Float();
  EXPECT_TRUE(Bounded(vtk));
  EXPECT_GT(RMSE(lab, vtk), 1e-2);
  // The gradient step changes the shading.
  stage.Mapper->SetGradientStep(3.0);
  EXPECT_GT(RMSE(stage.Float(), vtk), 1e-4);
}

TEST(LabFeatures, ZeroGradientNeverGivesNaN)
{
  // A constant block in a one-voxel shell of air: past the step at the shell, samples (and
  // with a small h their central differences) lie in the flat interior, gradient zero.
  auto image = raymarch_test::ShelledBlock(16, 5.0);
  for (int model :
    { vtkRayMarchVolumeMapper::LAB_ISOSURFACE, vtkRayMarchVolumeMapper::VTK_ISOSURFACE })
  {
    Stage stage(image);
    stage.Property->GetIsoSurfaceValues()->SetValue(0, 2.0);
    stage.Property->ShadeOn();
    stage.Mapper->SetBlendModeToIsoSurface();
    stage.Mapper->SetIsoSurfaceModel(model);
    for (double h : { 1.0, 1e-4 })
    {
      stage.Mapper->SetGradientStep(h);
      const auto rgba = stage.Float();
      EXPECT_TRUE(Bounded(rgba)) << "model " << model << " h " << h;
      EXPECT_GT(CoveredShare(rgba), 0.1);
    }
  }
}

TEST(LabFeatures, WedgeRemovesOnlyWhatIsBehindBothPlanes)
{
  // The wedge with two planes equals rendering, unclipped, a copy of the volume whose
  // voxels behind both planes are air (up to the half voxel at the cut).
  auto image = Phantom(64);
  vtkNew<vtkPlane> a, b;
  a->SetOrigin(31.5, 31.5, 40);
  a->SetNormal(0.3, 0, -1);
  b->SetOrigin(31.5, 31.5, 40);
  b->SetNormal(-0.3, 0.2, -1);
  // Removed where both n.(x - o) < 0: the top of the phantom, a wedge.
  auto masked = vtkSmartPointer<vtkImageData>::New();
  masked->DeepCopy(image);
  vtkDataArray* scalars = masked->GetPointData()->GetScalars();
  const double air = image->GetScalarRange()[0];
  for (vtkIdType id = 0; id < masked->GetNumberOfPoints(); ++id)
  {
    double x[3];
    masked->GetPoint(id, x);
    if (a->EvaluateFunction(x) < 0 && b->EvaluateFunction(x) < 0)
    {
      scalars->SetComponent(id, 0, air);
    }
  }
  // Air is transparent here (the lab's preset colours it).
  auto airClear = [](Stage& stage)
  {
    const double* range = stage.Mapper->GetInput()->GetScalarRange();
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(range[0], 0.0);
    opacity->AddPoint(range[0] + 0.1 * (range[1] - range[0]), 0.3);
    opacity->AddPoint(range[1], 1.0);
    stage.Property->SetScalarOpacity(opacity);
  };
  Stage clipped(image);
  airClear(clipped);
  clipped.Mapper->AddClippingPlane(a);
  clipped.Mapper->AddClippingPlane(b);
  clipped.Mapper->SetClipMode(vtkRayMarchVolumeMapper::CLIP_WEDGE);
  auto wedge = raymarch_test::Capture(clipped.Window);
  // One plane alone, in VTK's mode, removes more than the wedge does.
  clipped.Mapper->RemoveAllClippingPlanes();
  clipped.Mapper->AddClippingPlane(a);
  clipped.Mapper->SetClipMode(vtkRayMarchVolumeMapper::CLIP_ALL_PLANES);
  auto onePlane = raymarch_test::Capture(clipped.Window);
  Stage reference(masked);
  airClear(reference);
  auto expected = raymarch_test::Capture(reference.Window);
  const auto m = vtkRayMarchImageMetrics::Compare(wedge, expected);
  std::cout << "wedge vs masked volume: " << vtkRayMarchImageMetrics::Format(m) << "\n";
  EXPECT_GE(m.PSNR, 30.0);
  EXPECT_GE(m.Within2, 0.95);
  EXPECT_LT(vtkRayMarchImageMetrics::Compare(onePlane, expected).PSNR, m.PSNR - 3.0);
  if (::testing::Test::HasFailure())
  {
    // The three images, to look at.
    const std::string dir = raymarch_test::OutputDirectory();
    raymarch_test::WritePNG(wedge, dir + "/Lab-wedge.png");
    raymarch_test::WritePNG(expected, dir + "/Lab-wedge-expected.png");
    raymarch_test::WritePNG(onePlane, dir + "/Lab-wedge-one-plane.png");
  }
  // The wedge needs two planes.
  clipped.Mapper->SetClipMode(vtkRayMarchVolumeMapper::CLIP_WEDGE);
  testing::internal::CaptureStderr();
  raymarch_test::Capture(clipped.Window);
  EXPECT_NE(
    testing::internal::GetCapturedStderr().find("needs two clipping planes"), std::string::npos);
}

TEST(LabFeatures, SwitchingFeaturesAtRunTimeMatchesFreshMappers)
{
  // One mapper toggled through settings renders what a fresh mapper with those settings does.
  auto image = Phantom(48);
  auto apply = [](vtkRayMarchVolumeMapper* m, int variant)
  {
    m->SetClassification(variant % 3);
    m->SetLookupTable(vtkRayMarchTissuePreset::CreateLookupTable());
    m->SetCompositing((variant / 3) % 2);
    m->SetUseJittering((variant / 2) % 2);
  };
  Stage toggled(image);
  for (int variant : { 0, 5, 1, 4, 2, 3, 0 })
  {
    apply(toggled.Mapper, variant);
    const auto a = toggled.Float();
    Stage fresh(image);
    apply(fresh.Mapper, variant);
    const auto b = fresh.Float();
    EXPECT_EQ(RMSE(a, b), 0.0) << "variant " << variant;
  }
}

namespace
{
// A sphere as a signed distance field, f = R - |x - c| (voxels), whose zero level is the
// sphere of radius R exactly; trilinear interpolation keeps it to about h^2 / (8 R).
vtkSmartPointer<vtkImageData> DistanceSphere(int n, double radius)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_FLOAT, 1);
  const double c = 0.5 * (n - 1);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
        image->SetScalarComponentFromDouble(i, j, k, 0, radius - r);
      }
    }
  }
  return image;
}

// Mean and largest |distance to the centre - R| of the surface points the depth buffer
// holds, and how many pixels hit.
struct HitError
{
  double Mean = 0, Max = 0;
  int Hits = 0;
};

HitError MeasureHits(Stage& stage, const std::vector<float>& depth, double center, double radius)
{
  HitError e;
  vtkMatrix4x4* worldToNDC =
    stage.Renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(1.0, -1, 1);
  vtkNew<vtkMatrix4x4> ndcToWorld;
  vtkMatrix4x4::Invert(worldToNDC, ndcToWorld);
  for (int y = 0; y < ImageSize; ++y)
  {
    for (int x = 0; x < ImageSize; ++x)
    {
      const float z = depth[static_cast<size_t>(y) * ImageSize + x];
      if (z >= 1.0f)
      {
        continue;
      }
      double ndc[4] = {
        2.0 * (x + 0.5) / ImageSize - 1.0, 2.0 * (y + 0.5) / ImageSize - 1.0, 2.0 * z - 1.0, 1.0
      };
      double world[4];
      ndcToWorld->MultiplyPoint(ndc, world);
      double r2 = 0;
      for (int a = 0; a < 3; ++a)
      {
        const double d = world[a] / world[3] - center;
        r2 += d * d;
      }
      const double error = std::abs(std::sqrt(r2) - radius);
      e.Mean += error;
      e.Max = std::max(e.Max, error);
      ++e.Hits;
    }
  }
  e.Mean /= std::max(e.Hits, 1);
  return e;
}
}

TEST(LabFeatures, RefinedIsoSurfaceHitsLieWithinASixteenthOfTheStep)
{
  // The sphere R = 20 voxels in a 48^3 field; step 2 voxels, so VTK's unrefined hits can be
  // up to 2 voxels off. Four bisections: at most step / 32 from the interpolated crossing.
  const int n = 48;
  const double radius = 20.0, step = 2.0;
  auto image = DistanceSphere(n, radius);
  for (int model :
    { vtkRayMarchVolumeMapper::VTK_ISOSURFACE, vtkRayMarchVolumeMapper::LAB_ISOSURFACE })
  {
    Stage stage(image);
    stage.Property->GetIsoSurfaceValues()->SetValue(0, 0.0);
    stage.Property->ShadeOn();
    stage.Mapper->SetBlendModeToIsoSurface();
    stage.Mapper->SetIsoSurfaceModel(model);
    stage.Mapper->SetSampleDistance(step);
    stage.Mapper->RenderIsoSurfaceDepthOn();
    // Nearly clear in front of the surface, so that the lab's rays reach it.
    stage.Mapper->SetClassificationToGrayscale();
    stage.Property->SetScalarOpacityUnitDistance(1000.0);
    std::vector<float> depth;
    stage.Float(); // settle the camera clipping range before reading its matrices
    raymarch_test::RenderVolumeToFloat(stage.Window, stage.Renderer, stage.Volume, &depth);
    const HitError plain = MeasureHits(stage, depth, 0.5 * (n - 1), radius);
    stage.Mapper->SetIsoSurfaceRefinementSteps(4);
    raymarch_test::RenderVolumeToFloat(stage.Window, stage.Renderer, stage.Volume, &depth);
    const HitError refined = MeasureHits(stage, depth, 0.5 * (n - 1), radius);
    std::cout << "model " << model << ", step " << step << " voxels: unrefined hit error mean "
              << plain.Mean << " max " << plain.Max << "; 4 bisections mean " << refined.Mean
              << " max " << refined.Max << " (" << refined.Hits << " hits)\n";
    EXPECT_GT(refined.Hits, ImageSize * ImageSize / 10); // the sphere covers about 18%
    EXPECT_EQ(refined.Hits, plain.Hits);
    EXPECT_GT(plain.Mean, 0.25 * step) << "the unrefined hits should be off by about half a step";
    EXPECT_LE(refined.Max, step / 16.0);
  }
}

TEST(LabFeatures, PreIntegrationKeepsTheMuscleBandAtLargeSteps)
{
  // A linear ramp of density along z (0 to 1 over 64 voxels, 0.016 a voxel) seen from the
  // front, and a transfer function with opacity only in the lab's muscle band, 0.25 to
  // 0.28: 1.9 voxels thick. At a 2-voxel step post-classification sees the band on some
  // rays and misses it on others (aliasing); pre-integration integrates across every step.
  // Error against the same mapper at a 1/16-voxel step (post-classified, converged).
  const int n = 64;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_FLOAT, 1);
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        image->SetScalarComponentFromDouble(i, j, k, 0, static_cast<double>(k) / (n - 1));
      }
    }
  }
  vtkNew<vtkFloatArray> band;
  band->SetNumberOfComponents(4);
  for (int i = 0; i < 100; ++i)
  {
    const bool muscle = i >= 25 && i < 28;
    band->InsertNextTuple4(0.2, 1.0, 0.3, muscle ? 0.9 : 0.0);
  }
  Stage stage(image);
  stage.Mapper->SetClassificationToLookupTable();
  stage.Mapper->SetLookupTable(band);
  stage.Property->SetScalarOpacityUnitDistance(1.0);
  vtkCamera* camera = stage.Renderer->GetActiveCamera();
  camera->SetFocalPoint(31.5, 31.5, 31.5);
  camera->SetPosition(31.5 + 20, 31.5 - 10, 31.5 - 150); // rays across the ramp, obliquely
  camera->SetViewUp(0, 1, 0);
  stage.Renderer->ResetCameraClippingRange();

  stage.Mapper->SetSampleDistance(1.0 / 16);
  const auto reference = stage.Float();
  stage.Mapper->SetSampleDistance(2.0);
  const auto post = stage.Float();
  stage.Mapper->PreIntegrationOn();
  const auto pre = stage.Float();
  EXPECT_NE(std::string(stage.Mapper->GetLastFragmentShaderSource()).find("in_preIntegrated"),
    std::string::npos);
  EXPECT_TRUE(Bounded(pre));
  EXPECT_GT(CoveredShare(reference), 0.3);
  const double postError = RMSE(post, reference), preError = RMSE(pre, reference);
  std::cout << "thin band, step 2 voxels, RMSE to the 1/16-voxel image: post-classified "
            << postError << ", pre-integrated " << preError << "\n";
  EXPECT_LE(preError, 0.5 * postError);
  // At the reference's own small step, pre-integration agrees with post-classification.
  stage.Mapper->SetSampleDistance(1.0 / 16);
  EXPECT_LT(RMSE(stage.Float(), reference), 0.01);
}

TEST(LabFeatures, PreIntegrationMatchesItsExactIntegral)
{
  // The reference renderer with LinearScalarStepInVoxels L integrates the straight line between the
  // data's values at points L apart from each ray's entry: what pre-integration computes with
  // samples L apart (the mapper's lie at the entry plus whole steps, without jitter), with no
  // table. On the phantom under the lab's preset at a 2-voxel step, with the ray's end
  // segments, a clipping plane that moves the entry, and the camera inside the volume, the
  // mapper's image must match it; post-classification at the same step must not. A plane
  // that ends the rays ends the pre-integral exactly there, though the loop takes one sample
  // past it (as VTK's does): that sample's segment is cut at the plane. With the
  // camera inside, the mapper's rays start on VTK's near cap, 0.001 (far - near) beyond the
  // near plane where the reference's start: the slab between is missing and the sample
  // lattice shifted by its depth (the error grows with far: 0.018 at far = 120, 0.042 at
  // 1000, measured), hence the looser bound there.
  auto image = Phantom(64);
  Stage stage(image);
  stage.Property->SetScalarOpacityUnitDistance(8.0);
  stage.Mapper->SetSampleDistance(2.0);
  stage.Mapper->VTKCompatibleOff(); // the reference's planes are exact (VTK moves them)
  struct Case
  {
    const char* Name;
    double Plane; // 0: none; +1 or -1: the plane below keeps the far or the near half
    bool Inside;
    double Bound;    // largest pre-integrated RMSE, as a share of post-classified's
    double Absolute; // and in itself: 5 x what llvmpipe measured (the table's filtering)
  };
  for (const Case& c : { Case{ "oblique", 0.0, false, 0.25, 0.002 },
         Case{ "plane keeping the far half (moves the entry)", 1.0, false, 0.25, 0.009 },
         Case{ "plane keeping the near half (ends the rays)", -1.0, false, 0.25, 0.0065 },
         Case{ "camera inside", 0.0, true, 0.5, 0.035 } })
  {
    vtkCamera* camera = stage.Renderer->GetActiveCamera();
    stage.Mapper->RemoveAllClippingPlanes();
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(31.5, 31.5, 31.5);
    plane->SetNormal(0.3 * c.Plane, -0.5 * c.Plane, 0.8 * c.Plane);
    if (c.Plane != 0.0)
    {
      stage.Mapper->AddClippingPlane(plane);
    }
    stage.Renderer->ResetCamera();
    camera->Azimuth(30);
    camera->Elevation(20);
    if (c.Inside)
    {
      camera->SetPosition(40.0, 28.0, 45.0); // inside the body, looking at the bone sphere
      camera->SetFocalPoint(31.5, 31.5, 31.5);
    }
    stage.Renderer->ResetCameraClippingRange();
    stage.Mapper->PreIntegrationOn();
    const auto pre = stage.Float();
    stage.Mapper->PreIntegrationOff();
    const auto post = stage.Float();

    const std::vector<float> reference = stage.Reference(image, 2.0);
    ASSERT_GT(CoveredShare(reference), 0.2) << c.Name;
    const double preError = RMSE(pre, reference), postError = RMSE(post, reference);
    std::cout << c.Name << ", 2 voxels, RMSE to the exact pre-integral: pre-integrated " << preError
              << ", post-classified " << postError << "\n";
    EXPECT_TRUE(Bounded(pre)) << c.Name;
    EXPECT_LT(preError, c.Bound * postError) << c.Name;
    EXPECT_LT(preError, c.Absolute) << c.Name;
  }
}

TEST(LabFeatures, PreIntegrationIntegratesTheWholeRay)
{
  // A constant medium, whose every ray's transmittance is exp(-tau L), L its chord (the
  // reference renderer: exact for it). Post-classification at a 4-voxel step counts whole
  // steps only (L rounded to the lattice: the wood grain at the box's faces); pre-integration
  // takes the segments at the two ends for their length, the first one shorter than a step
  // under jitter, and a ray shorter than its first sample's distance as one segment: exact
  // at any step. A thin medium (alpha 0.03 a voxel) and a dense one (0.97: a step's opacity
  // rounds to 1 in the half-float table, so its end segments need the stored transmittance).
  const int n = 48;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  image->AllocateScalars(VTK_FLOAT, 1);
  image->GetPointData()->GetScalars()->Fill(0.5);
  Stage stage(image);
  stage.Mapper->SetSampleDistance(4.0);
  for (double alpha : { 0.03, 0.97 })
  {
    vtkNew<vtkColorTransferFunction> color;
    color->AddRGBPoint(0.0, 0.8, 0.5, 0.2);
    color->AddRGBPoint(1.0, 0.8, 0.5, 0.2);
    vtkNew<vtkPiecewiseFunction> opacity;
    opacity->AddPoint(0.0, alpha);
    opacity->AddPoint(1.0, alpha);
    stage.Property->SetColor(color);
    stage.Property->SetScalarOpacity(opacity);
    stage.Property->SetScalarOpacityUnitDistance(1.0);
    stage.Window->Render();

    const std::vector<float> reference = stage.Reference(image);
    ASSERT_GT(CoveredShare(reference), 0.3);
    auto largestAlphaError = [&](const std::vector<float>& image)
    {
      double largest = 0.0;
      for (size_t p = 3; p < image.size(); p += 4)
      {
        largest = std::max(largest, static_cast<double>(std::abs(image[p] - reference[p])));
      }
      return largest;
    };
    for (bool jitter : { false, true })
    {
      stage.Mapper->SetUseJittering(jitter);
      stage.Mapper->PreIntegrationOff();
      const double post = largestAlphaError(stage.Float());
      stage.Mapper->PreIntegrationOn();
      const double pre = largestAlphaError(stage.Float());
      const std::string label =
        "alpha " + std::to_string(alpha) + " a voxel, step 4 voxels" + (jitter ? ", jitter" : "");
      std::cout << "constant medium, " << label << ": largest alpha error post-classified " << post
                << ", pre-integrated " << pre << "\n";
      EXPECT_GT(post, 0.03) << label << ": the lattice must show";
      // Rays stop once their alpha passes 1 - 1/255 (early termination, as VTK's): in the
      // dense medium that leaves up to 1/255 of alpha untaken.
      EXPECT_LT(pre, alpha < 0.5 ? 1e-3 : 1.0 / 255 + 1e-3) << label;
    }
  }
}
