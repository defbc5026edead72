// A volume that fits one texture renders the same drawn in bricks (MaximumBrickSize): each
// brick on the whole's sample lattice, drawn back to front over the frame. Both images are
// the mapper's own float output (RenderVolumeToFloat), compared in RGB on 0..255 (>= 60 dB,
// issue #20); each case checks that the volume was bricked, so none passes by drawing it
// whole.
#include "RayMarchTestUtilities.h"
#include "TestPhantomFloatStage.h"

#include "vtkRayMarchImageMetrics.h"
#include "vtkRayMarchVolumeMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkOutlineSource.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
constexpr int PhantomSize = raymarch_test::PhantomFloatStage::PhantomSize;
constexpr double MinimumPSNR = 60.0;

// PSNR (RGB, on 0..255) between two premultiplied float images.
double FloatPSNR(const std::vector<float>& a, const std::vector<float>& b)
{
  double squared = 0.0;
  size_t count = 0;
  for (size_t p = 0; p + 3 < a.size() && p + 3 < b.size(); p += 4)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double d = 255.0 * (static_cast<double>(a[p + c]) - b[p + c]);
      squared += d * d;
      ++count;
    }
  }
  const double rmse = count ? std::sqrt(squared / count) : 255.0;
  return rmse > 0.0 ? 20.0 * std::log10(255.0 / rmse) : 1000.0;
}

// The share of pixels with some colour (that the scene draws something to compare).
double LitShare(const std::vector<float>& image)
{
  size_t lit = 0;
  for (size_t p = 0; p + 3 < image.size(); p += 4)
  {
    lit += image[p] + image[p + 1] + image[p + 2] > 1e-3f ? 1 : 0;
  }
  return static_cast<double>(lit) / (image.size() / 4);
}

struct BrickStage : raymarch_test::PhantomFloatStage
{
  vtkNew<vtkRayMarchVolumeMapper> Mapper;
  vtkNew<vtkVolume> Volume;

  BrickStage()
  {
    this->Mapper->SetInputData(this->Image);
    this->Mapper->SetAutoAdjustSampleDistances(0);
    this->Mapper->SetSampleDistance(0.7);
    this->Volume->SetMapper(this->Mapper);
    this->Volume->SetProperty(this->Property);
    this->Renderer->AddVolume(this->Volume);
  }

  std::vector<float> Render(int brickSize)
  {
    this->Mapper->SetMaximumBrickSize(brickSize);
    return raymarch_test::RenderVolumeToFloat(this->Window, this->Renderer, this->Volume);
  }

  // The PSNR of the volume in bricks of `brickSize` points against one texture, after
  // checking that it was drawn in more than one brick without an error or a warning.
  double BrickedPSNR(int brickSize, const std::string& what)
  {
    raymarch_test::Messages messages(this->Mapper);
    const auto whole = this->Render(0);
    EXPECT_EQ(this->Mapper->GetNumberOfBricks(), 1) << what;
    const auto bricked = this->Render(brickSize);
    EXPECT_GT(this->Mapper->GetNumberOfBricks(), 1) << what;
    EXPECT_TRUE(messages.Errors.empty()) << what << ": " << messages.Errors;
    EXPECT_TRUE(messages.Warnings.empty()) << what << ": " << messages.Warnings;
    EXPECT_GT(LitShare(whole), 0.05) << what << ": the scene draws next to nothing";
    const double psnr = FloatPSNR(whole, bricked);
    std::cout << what << ", " << this->Mapper->GetNumberOfBricks() << " bricks of " << brickSize
              << " points: " << psnr << " dB\n";
    return psnr;
  }

  // A plane near the data's centre (1.3 along x from it) keeping the side `normal` points to,
  // added to the mapper's clipping planes.
  vtkPlane* AddPlane(double nx, double ny, double nz)
  {
    double centre[3];
    this->Image->GetCenter(centre);
    vtkNew<vtkPlane> plane;
    plane->SetOrigin(centre[0] + 1.3, centre[1], centre[2]);
    plane->SetNormal(nx, ny, nz);
    this->Mapper->AddClippingPlane(plane);
    return plane; // the mapper's collection holds it
  }

  // The window's 8-bit images (as users see them: its own samples, other actors), one
  // texture against bricks of `brickSize` points, after checking that it was bricked.
  vtkRayMarchImageMetrics::Result BrickedWindow(int brickSize, const std::string& what)
  {
    raymarch_test::Messages messages(this->Mapper);
    this->Mapper->SetMaximumBrickSize(0);
    auto whole = raymarch_test::Capture(this->Window);
    this->Mapper->SetMaximumBrickSize(brickSize);
    auto bricked = raymarch_test::Capture(this->Window);
    EXPECT_GT(this->Mapper->GetNumberOfBricks(), 1) << what;
    EXPECT_TRUE(messages.Errors.empty()) << what << ": " << messages.Errors;
    const auto result = vtkRayMarchImageMetrics::Compare(whole, bricked);
    std::cout << what << ", bricks of " << brickSize << ": "
              << vtkRayMarchImageMetrics::Format(result) << "\n";
    EXPECT_TRUE(result.Valid) << what << ": " << result.Error;
    return result;
  }
};
}

TEST(Bricks, CompositeMatchesOneTexture)
{
  BrickStage stage;
  EXPECT_GE(stage.BrickedPSNR(32, "composite"), MinimumPSNR);
  EXPECT_GE(stage.BrickedPSNR(16, "composite"), MinimumPSNR);
}

// Without a texture barrier (RAYMARCH_NO_TEXTURE_BARRIER: as in a context without one) the
// bricks are drawn back to front, each over those behind: a ray then ends only within its
// brick, and the bricks behind where it ends add up to 1/255 of their light.
TEST(Bricks, WithoutATextureBarrierBricksAreDrawnBackToFront)
{
  setenv("RAYMARCH_NO_TEXTURE_BARRIER", "1", 1);
  BrickStage stage;
  const double backToFront = stage.BrickedPSNR(24, "composite, back to front");
  stage.Property->ShadeOn();
  const double shaded = stage.BrickedPSNR(24, "shaded composite, back to front");
  unsetenv("RAYMARCH_NO_TEXTURE_BARRIER");
  EXPECT_GE(backToFront, MinimumPSNR);
  EXPECT_GE(shaded, MinimumPSNR);
  stage.Property->ShadeOff();
  EXPECT_GT(stage.BrickedPSNR(24, "composite, front to back"), backToFront + 20.0)
    << "front to back, each ray ends where one texture's does";
}

TEST(Bricks, JitterMatchesOneTexture)
{
  BrickStage stage;
  stage.Mapper->SetUseJittering(1);
  EXPECT_GE(stage.BrickedPSNR(24, "jittered composite"), MinimumPSNR);
}

TEST(Bricks, ShadingHasItsGradientsAcrossSeams)
{
  BrickStage stage;
  stage.Property->ShadeOn();
  EXPECT_GE(stage.BrickedPSNR(24, "shaded composite"), MinimumPSNR);
  stage.Mapper->SetGradientStep(2.0);
  EXPECT_GE(stage.BrickedPSNR(24, "shaded composite, GradientStep 2"), MinimumPSNR);
}

TEST(Bricks, SceneLightsLightEveryBrickAsTheWhole)
{
  // VTK's lights turn a gradient into a normal with the texture matrix (not a rotation's on
  // a volume of unequal sides): each brick must use the whole's, not its own.
  BrickStage stage;
  stage.Property->ShadeOn();
  vtkNew<vtkLight> light;
  light->SetLightTypeToSceneLight();
  light->SetPosition(120, 60, 90);
  light->SetFocalPoint(20, 20, 20);
  light->PositionalOn();
  light->SetConeAngle(60);
  light->SetAttenuationValues(1.0, 0.002, 0.0);
  stage.Renderer->AddLight(light);
  vtkNew<vtkLight> second;
  second->SetLightTypeToSceneLight();
  second->SetPosition(-50, 80, -40);
  second->SetFocalPoint(20, 20, 20);
  second->SetIntensity(0.6);
  stage.Renderer->AddLight(second);
  EXPECT_GE(stage.BrickedPSNR(24, "shaded composite, scene lights"), MinimumPSNR);
  EXPECT_GE(stage.BrickedPSNR(16, "shaded composite, scene lights"), MinimumPSNR);
  light->PositionalOff(); // directional lights only: VTK's LightComplexity 2
  EXPECT_GE(stage.BrickedPSNR(24, "shaded composite, directional scene lights"), MinimumPSNR);
}

// The projections are resolved after the last brick (vtkRayMarchBrickResolve): the bricks'
// extremes and sums combine in a float target and are classified once, as one texture's.
TEST(Bricks, ProjectionsAreResolvedAsTheWholeRay)
{
  BrickStage stage;
  stage.Mapper->SetBlendModeToMaximumIntensity();
  EXPECT_GE(stage.BrickedPSNR(24, "maximum intensity"), MinimumPSNR);
  EXPECT_GE(stage.BrickedPSNR(16, "maximum intensity"), MinimumPSNR);
  stage.Mapper->SetBlendModeToAverageIntensity();
  EXPECT_GE(stage.BrickedPSNR(24, "average intensity"), MinimumPSNR);
  const double* range = stage.Image->GetScalarRange();
  stage.Mapper->SetAverageIPScalarRange(
    range[0] + 0.2 * (range[1] - range[0]), range[0] + 0.8 * (range[1] - range[0]));
  EXPECT_GE(stage.BrickedPSNR(24, "average intensity of a range"), MinimumPSNR);
  stage.Mapper->SetBlendModeToAdditive();
  EXPECT_GE(stage.BrickedPSNR(24, "additive"), MinimumPSNR);
  // The phantom's rays all cross its uniform background, their minimum: a smooth field
  // whose minimum differs from ray to ray, seen through an opaque floor.
  stage.Image = vtkSmartPointer<vtkImageData>::New();
  stage.Image->SetDimensions(PhantomSize, PhantomSize, PhantomSize);
  stage.Image->AllocateScalars(VTK_FLOAT, 1);
  auto* values = static_cast<float*>(stage.Image->GetScalarPointer());
  for (int z = 0; z < PhantomSize; ++z)
  {
    for (int y = 0; y < PhantomSize; ++y)
    {
      for (int x = 0; x < PhantomSize; ++x)
      {
        *values++ = static_cast<float>(range[0] +
          (range[1] - range[0]) *
            (0.5 + 0.3 * std::sin(0.21 * x) * std::cos(0.17 * y) + 0.005 * z));
      }
    }
  }
  stage.Mapper->SetInputData(stage.Image);
  stage.Opacity->AddPoint(range[0], 0.5);
  stage.Mapper->SetBlendModeToMinimumIntensity();
  EXPECT_GE(stage.BrickedPSNR(24, "minimum intensity"), MinimumPSNR);
}

TEST(Bricks, ProjectionsWithJitterClippingAndReducedImages)
{
  BrickStage stage;
  stage.Mapper->SetBlendModeToMaximumIntensity();
  stage.Mapper->SetUseJittering(1);
  EXPECT_GE(stage.BrickedPSNR(24, "maximum intensity, jittered"), MinimumPSNR);
  stage.Mapper->SetUseJittering(0);
  stage.Mapper->SetImageSampleDistance(2.0);
  EXPECT_GE(stage.BrickedPSNR(24, "maximum intensity, ImageSampleDistance 2"), MinimumPSNR);
  stage.Mapper->SetImageSampleDistance(1.0);
  stage.Mapper->SetVTKCompatible(0);
  stage.AddPlane(0.8, 0.5, 0.3);
  EXPECT_GE(stage.BrickedPSNR(24, "maximum intensity, clipped"), MinimumPSNR);
  stage.Mapper->SetBlendModeToAdditive();
  EXPECT_GE(stage.BrickedPSNR(24, "additive, clipped"), MinimumPSNR);
  stage.Mapper->RemoveAllClippingPlanes();
  stage.Image = raymarch_test::Phantom(PhantomSize, VTK_UNSIGNED_CHAR);
  stage.Mapper->SetInputData(stage.Image);
  stage.Mapper->SetBlendModeToAverageIntensity();
  EXPECT_GE(stage.BrickedPSNR(24, "8-bit average intensity"), MinimumPSNR);
}

TEST(Bricks, IsoSurfaceCrossingsAtSeamsAreKept)
{
  BrickStage stage;
  stage.Mapper->SetBlendModeToIsoSurface();
  const double* range = stage.Image->GetScalarRange();
  stage.Property->GetIsoSurfaceValues()->SetValue(0, range[0] + 0.3 * (range[1] - range[0]));
  stage.Property->GetIsoSurfaceValues()->SetValue(1, range[0] + 0.6 * (range[1] - range[0]));
  stage.Property->ShadeOn();
  EXPECT_GE(stage.BrickedPSNR(24, "shaded isosurface"), MinimumPSNR);
}

// Several components (each its own range, the whole's) and the 2D transfer function (the
// gradient magnitude's scale, the whole's) composite as one component does.
TEST(Bricks, ComponentsAndTheTwoDimensionalTableMatchOneTexture)
{
  BrickStage stage;
  const int n = PhantomSize;
  const double* range = stage.Image->GetScalarRange();
  vtkNew<vtkImageData> twoComponents;
  twoComponents->SetDimensions(n, n, n);
  twoComponents->SetSpacing(stage.Image->GetSpacing());
  twoComponents->SetOrigin(stage.Image->GetOrigin());
  twoComponents->AllocateScalars(VTK_FLOAT, 2);
  auto* phantom = static_cast<float*>(stage.Image->GetScalarPointer());
  auto* values = static_cast<float*>(twoComponents->GetScalarPointer());
  for (int z = 0; z < n; ++z)
  {
    for (int y = 0; y < n; ++y)
    {
      for (int x = 0; x < n; ++x)
      {
        *values++ = *phantom++;
        *values++ = static_cast<float>(5.0 + 3.0 * std::sin(0.2 * x) * std::cos(0.15 * z));
      }
    }
  }
  stage.Mapper->SetInputData(twoComponents);
  vtkNew<vtkColorTransferFunction> secondColour;
  secondColour->AddRGBPoint(2.0, 0.0, 0.2, 0.9);
  secondColour->AddRGBPoint(8.0, 0.9, 0.6, 0.1);
  vtkNew<vtkPiecewiseFunction> secondOpacity;
  secondOpacity->AddPoint(2.0, 0.0);
  secondOpacity->AddPoint(8.0, 0.3);
  stage.Property->SetColor(1, secondColour);
  stage.Property->SetScalarOpacity(1, secondOpacity);
  EXPECT_GE(stage.BrickedPSNR(24, "2 independent components"), MinimumPSNR);
  stage.Property->ShadeOn();
  EXPECT_GE(stage.BrickedPSNR(24, "2 independent components, shaded"), MinimumPSNR);
  stage.Property->ShadeOff();
  stage.Property->IndependentComponentsOff(); // colour of the first, opacity of the second
  EXPECT_GE(stage.BrickedPSNR(24, "2 dependent components"), MinimumPSNR);

  BrickStage table;
  vtkNew<vtkImageData> transferFunction2D; // 128 densities x 64 gradient magnitudes, RGBA
  transferFunction2D->SetDimensions(128, 64, 1);
  transferFunction2D->AllocateScalars(VTK_FLOAT, 4);
  auto* entries = static_cast<float*>(transferFunction2D->GetScalarPointer());
  for (int g = 0; g < 64; ++g)
  {
    for (int d = 0; d < 128; ++d)
    {
      const float density = d / 127.0f, gradient = g / 63.0f;
      *entries++ = density;
      *entries++ = 0.3f + 0.7f * gradient;
      *entries++ = 1.0f - density;
      *entries++ = density > 0.2f ? 0.05f + 0.4f * gradient : 0.0f;
    }
  }
  table.Property->SetTransferFunctionMode(vtkVolumeProperty::TF_2D);
  table.Property->SetTransferFunction2D(transferFunction2D);
  (void)range;
  EXPECT_GE(table.BrickedPSNR(24, "a 2D transfer function"), MinimumPSNR);
  table.Property->ShadeOn();
  EXPECT_GE(table.BrickedPSNR(24, "a 2D transfer function, shaded"), MinimumPSNR);
}

// A mask (binary, or VTK's label map with each label's functions) cut into the same bricks
// as the volume, each brick's normalized by the whole mask's range.
TEST(Bricks, MasksAreCutIntoTheSameBricks)
{
  BrickStage stage;
  const int n = PhantomSize;
  vtkNew<vtkImageData> mask; // labels 1 and 2 in two balls, 0 elsewhere
  mask->SetDimensions(n, n, n);
  mask->SetSpacing(stage.Image->GetSpacing());
  mask->SetOrigin(stage.Image->GetOrigin());
  mask->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* labels = static_cast<unsigned char*>(mask->GetScalarPointer());
  for (int z = 0; z < n; ++z)
  {
    for (int y = 0; y < n; ++y)
    {
      for (int x = 0; x < n; ++x)
      {
        const double d1 = std::hypot(x - 0.4 * n, y - 0.5 * n, z - 0.5 * n);
        const double d2 = std::hypot(x - 0.7 * n, y - 0.4 * n, z - 0.6 * n);
        *labels++ = d1 < 0.3 * n ? 1 : d2 < 0.2 * n ? 2 : 0;
      }
    }
  }
  {
    // A mask of other dimensions is refused before it is cut (nothing drawn), as one
    // texture refuses it.
    vtkNew<vtkImageData> smaller;
    smaller->SetDimensions(n - 4, n, n);
    smaller->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    stage.Mapper->SetMaskInput(smaller);
    stage.Mapper->SetMaximumBrickSize(24);
    raymarch_test::Messages messages(stage.Mapper);
    const auto pixels =
      raymarch_test::RenderVolumeToFloat(stage.Window, stage.Renderer, stage.Volume);
    EXPECT_NE(messages.Errors.find("the mask (SetMaskInput) must be an image of the input's "
                                   "dimensions"),
      std::string::npos)
      << messages.Errors;
    EXPECT_EQ(LitShare(pixels), 0.0);
  }
  stage.Mapper->SetMaskInput(mask);
  stage.Mapper->SetMaskTypeToBinary();
  EXPECT_GE(stage.BrickedPSNR(24, "a binary mask"), MinimumPSNR);
  EXPECT_GE(stage.BrickedPSNR(16, "a binary mask"), MinimumPSNR);
  stage.Mapper->SetMaskTypeToLabelMap();
  vtkNew<vtkColorTransferFunction> red;
  red->AddRGBPoint(0.0, 0.9, 0.1, 0.1);
  vtkNew<vtkColorTransferFunction> blue;
  blue->AddRGBPoint(0.0, 0.1, 0.2, 0.9);
  vtkNew<vtkPiecewiseFunction> opacity;
  const double* range = stage.Image->GetScalarRange();
  opacity->AddPoint(range[0], 0.05);
  opacity->AddPoint(range[1], 0.4);
  stage.Property->SetLabelColor(1, red);
  stage.Property->SetLabelScalarOpacity(1, opacity);
  stage.Property->SetLabelColor(2, blue);
  stage.Property->SetLabelScalarOpacity(2, opacity);
  stage.Mapper->SetMaskBlendFactor(0.7f);
  EXPECT_GE(stage.BrickedPSNR(24, "a label map"), MinimumPSNR);
  stage.Property->ShadeOn();
  EXPECT_GE(stage.BrickedPSNR(24, "a label map, shaded"), MinimumPSNR);
}

// The lab's isosurface: the ray composites until its first hit, which ends it opaque. The
// brick of the hit covers those behind it; a hit at a seam is bracketed by the sample before.
TEST(Bricks, TheLabIsoSurfaceEndsTheWholeRay)
{
  BrickStage stage;
  stage.Mapper->SetBlendModeToIsoSurface();
  stage.Mapper->SetIsoSurfaceModel(vtkRayMarchVolumeMapper::LAB_ISOSURFACE);
  const double* range = stage.Image->GetScalarRange();
  stage.Property->GetIsoSurfaceValues()->SetValue(0, range[0] + 0.45 * (range[1] - range[0]));
  EXPECT_GE(stage.BrickedPSNR(24, "the lab's isosurface"), MinimumPSNR);
  EXPECT_GE(stage.BrickedPSNR(16, "the lab's isosurface"), MinimumPSNR);
  stage.Mapper->SetClassification(vtkRayMarchVolumeMapper::GRAYSCALE);
  stage.Mapper->SetUseJittering(1);
  EXPECT_GE(stage.BrickedPSNR(24, "the lab's isosurface, grayscale, jittered"), MinimumPSNR);
}

TEST(Bricks, ClippingPlanesStartTheWholeLattice)
{
  BrickStage stage;
  stage.Mapper->SetVTKCompatible(0); // exact planes
  stage.AddPlane(0.8, 0.5, 0.3);
  EXPECT_GE(stage.BrickedPSNR(24, "clipped"), MinimumPSNR);
}

// The trunk CT as its reader gives it (122 x 101 x 112 short, 3 mm), cut by one plane in
// VTK's placement, plain and shaded, in bricks of 64 points (12 bricks of unequal sides): VTK
// counts the samples to a moved stop by a length in its texture's coordinates, the whole's.
TEST(Bricks, ARealCTClippedByAPlaneInVTKsPlacement)
{
  const std::string path = raymarch_test::SharedTrunkCT();
  if (path.empty())
  {
    GTEST_SKIP() << "the trunk CT (Data/ct-trunk-totalsegmentator.nii.gz) is not there";
  }
  vtkNew<vtkNIFTIImageReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  BrickStage stage;
  stage.Image = reader->GetOutput();
  stage.Mapper->SetInputData(stage.Image);
  stage.Mapper->SetAutoAdjustSampleDistances(1); // VTK's default: the step follows the spacing
  stage.Opacity->RemoveAllPoints();
  stage.Opacity->AddPoint(-300.0, 0.0);
  stage.Opacity->AddPoint(100.0, 0.15);
  stage.Opacity->AddPoint(1500.0, 0.8);
  double bounds[6];
  stage.Image->GetBounds(bounds);
  stage.Renderer->ResetCamera(bounds);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(stage.Image->GetCenter());
  plane->SetNormal(0.6, 0.7, 0.2);
  stage.Mapper->AddClippingPlane(plane);
  EXPECT_GE(stage.BrickedPSNR(64, "the trunk CT, clipped, VTK's placement"), MinimumPSNR);
  stage.Property->ShadeOn();
  EXPECT_GE(stage.BrickedPSNR(64, "the trunk CT, clipped, VTK's placement, shaded"), MinimumPSNR);
}

// VTK 9.1's placement (VTKCompatible, the default) moves the ray's entry onto each plane with
// its unadjusted texture matrix, a little off the ray: each brick moves the whole ray as one
// texture does, with the whole's matrix, and takes its part of the moved ray.
TEST(Bricks, VTKPlacedClippingPlanesMoveTheWholeRay)
{
  BrickStage stage;
  stage.AddPlane(0.8, 0.5, 0.3);
  // VTK's placement differs from exact planes' by a sliver at the cut (60.5 dB here): the
  // bricks must be far closer to it than that, so that exact planes would not pass.
  const auto placed = stage.Render(0);
  stage.Mapper->SetVTKCompatible(0);
  const auto exact = stage.Render(0);
  stage.Mapper->SetVTKCompatible(1);
  const double apart = FloatPSNR(placed, exact);
  std::cout << "VTK's placement against exact planes: " << apart << " dB\n";
  EXPECT_GE(stage.BrickedPSNR(24, "clipped, VTK's placement"), std::max(MinimumPSNR, apart + 20.0));
  EXPECT_GE(stage.BrickedPSNR(16, "clipped, VTK's placement"), MinimumPSNR);
  // The kept side toward the camera: the planes move the rays' stop, whose samples VTK counts
  // by the length of a vector off the ray in its texture's coordinates, the whole's (a
  // brick's axes scale unequally against the whole's on a volume of unequal sides).
  {
    BrickStage unequal;
    unequal.Image = raymarch_test::Phantom(44, 36, 28);
    unequal.Mapper->SetInputData(unequal.Image);
    unequal.AddPlane(-0.8, -0.5, -0.3);
    EXPECT_GE(unequal.BrickedPSNR(24, "the stop clipped, VTK's placement"), MinimumPSNR);
    EXPECT_GE(unequal.BrickedPSNR(16, "the stop clipped, VTK's placement"), MinimumPSNR);
  }
  double centre[3];
  stage.Image->GetCenter(centre);
  vtkNew<vtkPlane> second; // a wedge: the two planes remove the box's near quarter
  second->SetOrigin(centre[0], centre[1] - 2.0, centre[2]);
  second->SetNormal(-0.3, 0.9, -0.2);
  stage.Mapper->AddClippingPlane(second);
  stage.Mapper->SetUseJittering(1);
  EXPECT_GE(stage.BrickedPSNR(24, "two planes, VTK's placement, jittered"), MinimumPSNR);
  stage.Property->ShadeOn();
  EXPECT_GE(stage.BrickedPSNR(24, "two planes, VTK's placement, shaded"), MinimumPSNR);
  stage.Property->ShadeOff();
  stage.Mapper->SetBlendModeToMaximumIntensity();
  EXPECT_GE(stage.BrickedPSNR(24, "two planes, VTK's placement, maximum intensity"), MinimumPSNR);
}

TEST(Bricks, CroppingMatchesOneTexture)
{
  BrickStage stage;
  double bounds[6];
  stage.Image->GetBounds(bounds);
  stage.Mapper->CroppingOn();
  stage.Mapper->SetCroppingRegionPlanes(bounds[0] + 0.3 * (bounds[1] - bounds[0]),
    bounds[0] + 0.75 * (bounds[1] - bounds[0]),
    bounds[2] + 0.2 * (bounds[3] - bounds[2]),
    bounds[2] + 0.65 * (bounds[3] - bounds[2]),
    bounds[4] + 0.4 * (bounds[5] - bounds[4]),
    bounds[5]);
  stage.Mapper->SetCroppingRegionFlagsToSubVolume();
  EXPECT_GE(stage.BrickedPSNR(24, "cropped (VTKCompatible)"), MinimumPSNR);
  stage.Mapper->SetVTKCompatible(0);
  EXPECT_GE(stage.BrickedPSNR(24, "cropped (exact)"), MinimumPSNR);
}

TEST(Bricks, SkippingAndPreIntegrationMatchOneTexture)
{
  BrickStage stage;
  stage.Mapper->SetEmptySpaceSkipping(1);
  EXPECT_GE(stage.BrickedPSNR(24, "skipping"), MinimumPSNR);
  stage.Mapper->SetEmptySpaceSkipping(0);
  stage.Mapper->SetPreIntegration(1);
  stage.Mapper->SetSampleDistance(2.0);
  EXPECT_GE(stage.BrickedPSNR(24, "pre-integrated, step 2"), MinimumPSNR);
}

TEST(Bricks, ImageSampleDistanceMatchesOneTexture)
{
  BrickStage stage;
  stage.Mapper->SetImageSampleDistance(2.0);
  EXPECT_GE(stage.BrickedPSNR(24, "ImageSampleDistance 2"), MinimumPSNR);
}

// The cap counts the whole ray's samples: rays cut at 40 samples (28 voxels) end where one
// texture's end, in whichever brick that is.
TEST(Bricks, TheSampleCapCountsTheWholeRay)
{
  BrickStage stage;
  stage.Mapper->SetMaximumNumberOfSamples(40);
  raymarch_test::Messages messages(stage.Mapper);
  stage.Render(0); // the truncation warning, once per setting
  EXPECT_NE(messages.Warnings.find("rays are cut at 40 samples"), std::string::npos)
    << messages.Warnings;
  EXPECT_GE(stage.BrickedPSNR(24, "rays cut at 40 samples"), MinimumPSNR);
}

TEST(Bricks, EightBitDataStayEightBit)
{
  BrickStage stage;
  stage.Image = raymarch_test::Phantom(PhantomSize, VTK_UNSIGNED_CHAR);
  stage.Mapper->SetInputData(stage.Image);
  EXPECT_GE(stage.BrickedPSNR(24, "8-bit composite"), MinimumPSNR);
}

// Opaque geometry inside the volume stops every brick's rays at its depth: the window's
// 8-bit images, bricked and not, against each other.
TEST(Bricks, OpaqueGeometryStopsEveryBrick)
{
  BrickStage stage;
  double centre[3];
  stage.Image->GetCenter(centre);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(centre[0] + 5.0, centre[1], centre[2]);
  sphere->SetRadius(8.0);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(sphereMapper);
  stage.Renderer->AddActor(actor);
  EXPECT_GE(stage.BrickedWindow(24, "opaque geometry").PSNR, MinimumPSNR);
}

// VTK's default window is multisampled: one texture's fragments cover the samples whose rays
// hit the box, antialiasing its edges; the bricks' image is drawn on those samples too.
TEST(Bricks, AMultisampledWindowCoversTheBoxAsOneTexture)
{
  BrickStage stage;
  stage.Window->SetMultiSamples(8);
  vtkNew<vtkOutlineSource> outline; // and a sphere partly in front: each sample depth-tested
  outline->SetBounds(stage.Image->GetBounds());
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(outline->GetOutputPort());
  vtkNew<vtkActor> outlineActor;
  outlineActor->SetMapper(outlineMapper);
  double bounds[6];
  stage.Image->GetBounds(bounds);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(bounds[0], 0.5 * (bounds[2] + bounds[3]), bounds[5]);
  sphere->SetRadius(0.2 * (bounds[1] - bounds[0]));
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> sphereActor;
  sphereActor->SetMapper(sphereMapper);
  const std::vector<std::pair<bool, bool>> cases = { // parallel, the actors
    { false, false },
    { true, false },
    { false, true }
  };
  for (const auto& c : cases)
  {
    const bool parallel = c.first;
    if (c.second)
    {
      stage.Renderer->AddActor(outlineActor);
      stage.Renderer->AddActor(sphereActor);
    }
    stage.Renderer->GetActiveCamera()->SetParallelProjection(parallel);
    const std::string what = std::string(parallel ? "parallel" : "perspective") +
      (c.second ? ", outline and sphere" : "") + ", 8 samples a pixel";
    EXPECT_GE(stage.BrickedWindow(24, what).PSNR, MinimumPSNR);
  }
}

// VTK's rule takes a ray's first sample even past the box's exit (a ray that crosses less
// than a step of it, at the silhouette): the brick that holds the clamped sample takes it,
// whether or not the ray crosses that brick. An outline (VTK's usual companion) in a
// single-sampled window, whose depth stops those rays at the box's edges.
TEST(Bricks, AShortRaysFirstSampleIsTakenByTheBrickHoldingIt)
{
  BrickStage stage;
  vtkNew<vtkOutlineSource> outline;
  outline->SetBounds(stage.Image->GetBounds());
  vtkNew<vtkPolyDataMapper> outlineMapper;
  outlineMapper->SetInputConnection(outline->GetOutputPort());
  vtkNew<vtkActor> outlineActor;
  outlineActor->SetMapper(outlineMapper);
  stage.Renderer->AddActor(outlineActor);
  // The phantom's air made visible: the rays at the silhouette see something.
  stage.Opacity->AddPoint(stage.Image->GetScalarRange()[0], 0.3);
  for (const int size : { 16, 24 })
  {
    const auto result = stage.BrickedWindow(size, "an outline");
    EXPECT_GE(result.PSNR, MinimumPSNR);
    EXPECT_LE(result.MaxDifference, 2);
  }
  // The same with a plane in VTK's placement, which moves the whole ray first (and discards a
  // ray whose first sample left the box, so no brick has one to take).
  stage.AddPlane(0.8, 0.5, 0.3);
  for (const int size : { 16, 24 })
  {
    const auto result = stage.BrickedWindow(size, "an outline, a plane in VTK's placement");
    EXPECT_GE(result.PSNR, MinimumPSNR);
    EXPECT_LE(result.MaxDifference, 2);
  }
}

// A camera inside the volume starts the rays on the near plane pushed in (VTK's cap): each
// brick takes the whole box's cap, not its own (a brick the near plane does not cut had
// none, and took the samples between the near plane and the cap).
TEST(Bricks, ACameraInsideStartsEveryBrickAtTheWholeCap)
{
  BrickStage stage;
  double centre[3];
  stage.Image->GetCenter(centre);
  vtkCamera* camera = stage.Renderer->GetActiveCamera();
  camera->SetPosition(centre[0] - 8.0, centre[1] - 6.0, centre[2] - 5.0);
  camera->SetFocalPoint(centre[0] + 10.0, centre[1] + 4.0, centre[2] + 2.0);
  stage.Renderer->ResetCameraClippingRange();
  EXPECT_GE(stage.BrickedPSNR(24, "camera inside"), MinimumPSNR);
  EXPECT_GE(stage.BrickedPSNR(16, "camera inside"), MinimumPSNR);
}

// Progressive refinement: every brick of a frame marches at its step with its noise rotation,
// the frame's image is added to the sum, and the mean drawn: the same means as one texture's,
// frame after frame, through the preview and a halving, to the converged mean.
TEST(Bricks, ProgressiveRefinementAccumulatesTheBrickedFrames)
{
  auto means = [](int brickSize, std::vector<int>& bricks)
  {
    BrickStage stage;
    stage.Mapper->SetMaximumBrickSize(brickSize);
    stage.Mapper->SetProgressiveRefinement(1);
    stage.Mapper->SetProgressiveFrames(3);
    stage.Mapper->SetProgressiveHalvings(1);
    stage.Mapper->SetProgressiveFirstStep(2.0);
    stage.Property->ShadeOn();
    raymarch_test::Messages messages(stage.Mapper);
    std::vector<vtkSmartPointer<vtkImageData>> frames;
    for (int k = 0; k < 9; ++k) // the preview, 3 frames, 3 at half the step, then the mean
    {
      frames.push_back(raymarch_test::Capture(stage.Window));
      bricks.push_back(stage.Mapper->GetNumberOfBricks());
    }
    EXPECT_TRUE(stage.Mapper->GetProgressiveRefinementConverged());
    EXPECT_TRUE(messages.Errors.empty()) << messages.Errors;
    return frames;
  };
  std::vector<int> wholeBricks, brickedBricks;
  const auto whole = means(0, wholeBricks);
  const auto bricked = means(24, brickedBricks);
  ASSERT_EQ(whole.size(), bricked.size());
  for (size_t k = 0; k < whole.size(); ++k)
  {
    const auto result = vtkRayMarchImageMetrics::Compare(whole[k], bricked[k]);
    std::cout << "progressive frame " << k + 1 << ", " << brickedBricks[k]
              << " bricks: " << vtkRayMarchImageMetrics::Format(result) << "\n";
    ASSERT_TRUE(result.Valid) << result.Error;
    EXPECT_GE(result.PSNR, MinimumPSNR) << "frame " << k + 1;
    EXPECT_EQ(wholeBricks[k], 1);
  }
  EXPECT_GT(brickedBricks[1], 1);
}

// What bricks cannot render as one texture is refused with an error naming it, once a
// frame, and nothing is drawn.
TEST(Bricks, WhatBricksCannotRenderIsRefused)
{
  const std::vector<std::pair<std::string, std::function<void(BrickStage&)>>> cases = {
    { "RenderIsoSurfaceDepth",
      [](BrickStage& s)
      {
        s.Mapper->SetBlendModeToIsoSurface();
        const double* range = s.Image->GetScalarRange();
        s.Property->GetIsoSurfaceValues()->SetValue(0, 0.5 * (range[0] + range[1]));
        s.Mapper->SetRenderIsoSurfaceDepth(1);
      } },
    { "cell scalars",
      [](BrickStage& s)
      {
        vtkNew<vtkImageData> cells; // 24^3 cells of 25^3 points, their scalars on the cells
        cells->SetDimensions(25, 25, 25);
        cells->GetCellData()->SetScalars(raymarch_test::Phantom(24)->GetPointData()->GetScalars());
        s.Image = cells;
        s.Mapper->SetInputData(cells);
        s.Mapper->SetMaximumBrickSize(16);
      } },
    { "cannot hold one cell", [](BrickStage& s) { s.Mapper->SetMaximumBrickSize(5); } },
  };
  for (const auto& c : cases)
  {
    BrickStage stage;
    stage.Mapper->SetMaximumBrickSize(24);
    c.second(stage);
    raymarch_test::Messages messages(stage.Mapper);
    const auto pixels =
      raymarch_test::RenderVolumeToFloat(stage.Window, stage.Renderer, stage.Volume);
    EXPECT_EQ(raymarch_test::Messages::Count(messages.Errors, c.first), 2u)
      << c.first << ": " << messages.Errors; // the window's frame and the float one
    EXPECT_EQ(LitShare(pixels), 0.0) << c.first;
  }
}

// Past one texture on llvmpipe (GL_MAX_3D_TEXTURE_SIZE 2048): 2304 x 256 x 256 8-bit points
// (144 MiB) render in two bricks without an error, and the image has the volume in it (a
// tube along x whose radius changes with x). Under a 130 MiB VolumeMemoryLimit a brick of
// 2048 x 256 x 256 fits only as 8-bit texels (128 MiB; 16-bit would halve the bricks).
TEST(Bricks, AVolumePastOneTextureRenders)
{
  const int nx = 2304, ny = 256, nz = 256;
  vtkNew<vtkImageData> image;
  image->SetDimensions(nx, ny, nz);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int k = 0; k < nz; ++k)
  {
    for (int j = 0; j < ny; ++j)
    {
      const double y = 2.0 * j / (ny - 1) - 1.0, z = 2.0 * k / (nz - 1) - 1.0;
      for (int i = 0; i < nx; ++i, ++p)
      {
        const double radius = 0.5 + 0.3 * std::cos(8.0 * i / (nx - 1));
        *p = static_cast<unsigned char>(y * y + z * z < radius * radius ? 200 : 10);
      }
    }
  }
  BrickStage stage;
  stage.Image = image;
  stage.Mapper->SetInputData(image);
  stage.Mapper->SetAutoAdjustSampleDistances(1);
  stage.Mapper->SetVolumeMemoryLimit(130LL * 1024 * 1024);
  stage.Opacity->RemoveAllPoints();
  stage.Opacity->AddPoint(0.0, 0.0);
  stage.Opacity->AddPoint(100.0, 0.0);
  stage.Opacity->AddPoint(200.0, 0.02);
  stage.Color->RemoveAllPoints();
  stage.Color->AddRGBPoint(0.0, 1.0, 0.9, 0.8);
  stage.Color->AddRGBPoint(255.0, 1.0, 0.9, 0.8);
  double bounds[6];
  image->GetBounds(bounds);
  stage.Renderer->ResetCamera(bounds);
  raymarch_test::Messages messages(stage.Mapper);
  const auto pixels =
    raymarch_test::RenderVolumeToFloat(stage.Window, stage.Renderer, stage.Volume);
  EXPECT_TRUE(messages.Errors.empty()) << messages.Errors;
  EXPECT_EQ(stage.Mapper->GetNumberOfBricks(), 2);
  EXPECT_GT(LitShare(pixels), 0.05);
}

// Bricks the classification leaves empty (the phantom's air at the corners, under an opacity
// that is zero below 40 % of the range) are neither uploaded nor marched, and the image is
// still one texture's; once the opacity reaches the air, every brick is drawn again.
TEST(Bricks, EmptyBricksAreNeitherUploadedNorMarched)
{
  BrickStage stage;
  const double* range = stage.Image->GetScalarRange();
  const double lo = range[0], span = range[1] - range[0];
  stage.Opacity->RemoveAllPoints();
  stage.Opacity->AddPoint(lo, 0.0);
  stage.Opacity->AddPoint(lo + 0.4 * span, 0.0);
  stage.Opacity->AddPoint(lo + span, 0.6);
  stage.Mapper->SetMaximumBrickSize(16);
  stage.Render(16);
  const int bricks = stage.Mapper->GetNumberOfBricks();
  const int empty = stage.Mapper->GetNumberOfEmptyBricks();
  std::cout << empty << " of " << bricks << " bricks empty, "
            << stage.Mapper->GetVolumeUploadCount() << " uploads\n";
  EXPECT_GT(empty, 0);
  EXPECT_EQ(stage.Mapper->GetVolumeUploadCount(), bricks - empty);
  EXPECT_GE(stage.BrickedPSNR(16, "composite, empty bricks skipped"), MinimumPSNR);
  stage.Property->ShadeOn();
  EXPECT_GE(stage.BrickedPSNR(16, "shaded, empty bricks skipped"), MinimumPSNR);
  stage.Opacity->AddPoint(lo, 0.05);
  EXPECT_GE(stage.BrickedPSNR(16, "the air made visible"), MinimumPSNR);
  EXPECT_EQ(stage.Mapper->GetNumberOfEmptyBricks(), 0);
}

// Under a GPU-memory budget that holds a few of 27 bricks (16-bit, 24^3 points, 27 KiB
// each), the frame streams them, says so once, and the image is still one texture's; with
// room for all of them, the second frame uploads nothing.
TEST(Bricks, ABudgetStreamsTheBricksAndSaysSo)
{
  BrickStage stage;
  stage.Render(0);
  const auto whole = stage.Render(0);
  stage.Mapper->SetGPUMemoryBudget(100 * 1024);
  raymarch_test::Messages messages(stage.Mapper);
  stage.Render(24);
  const int uploads = stage.Mapper->GetVolumeUploadCount();
  const auto streamed = stage.Render(24);
  EXPECT_EQ(stage.Mapper->GetNumberOfBricks(), 27);
  EXPECT_GT(stage.Mapper->GetNumberOfStreamedBricks(), 0);
  EXPECT_GT(stage.Mapper->GetVolumeUploadCount(), uploads) << "streamed bricks upload again";
  EXPECT_EQ(raymarch_test::Messages::Count(messages.Warnings, "more than GPUMemoryBudget"), 1u)
    << messages.Warnings;
  EXPECT_TRUE(messages.Errors.empty()) << messages.Errors;
  const double psnr = FloatPSNR(whole, streamed);
  std::cout << "streamed under a 100 KiB budget: " << psnr << " dB\n";
  EXPECT_GE(psnr, MinimumPSNR);
  stage.Mapper->SetGPUMemoryBudget(10 * 1024 * 1024);
  stage.Render(24);
  const int resident = stage.Mapper->GetVolumeUploadCount();
  stage.Render(24);
  EXPECT_EQ(stage.Mapper->GetVolumeUploadCount(), resident);
  EXPECT_EQ(stage.Mapper->GetNumberOfStreamedBricks(), 0);
}
