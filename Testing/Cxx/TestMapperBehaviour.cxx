// The mapper in a real render window: bad input gets a clear error (never a crash or a
// silent black image), uploads happen only on change, a second window works.
#include "RayMarchTestUtilities.h"
#include "TestMapperStage.h"

#include "vtkRayMarchImageMetrics.h"
#include "vtkRayMarchPhantomSource.h"
#include "vtkRayMarchTransferFunctionTable.h"
#include "vtkRayMarchVolumeMapper.h"
#include "vtkRayMarchVolumeTexture.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkColorTransferFunction.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

namespace
{
using raymarch_test::Messages;

using mapper_stage::LitShare;
using mapper_stage::Phantom;
using mapper_stage::Stage;
}

TEST(MapperBehaviour, DrawsThePhantom)
{
  auto image = Phantom(32);
  Stage stage(image);
  Messages messages(stage.Mapper);
  auto frame = raymarch_test::Capture(stage.Window);
  EXPECT_GT(LitShare(frame), 0.1);
  EXPECT_EQ(messages.Errors, "");
}

TEST(MapperBehaviour, NoInputIsAnError)
{
  // The pipeline reports the missing connection and culls the volume; called directly, the
  // mapper says so itself.
  Stage stage(nullptr);
  raymarch_test::Capture(stage.Window);
  Messages messages(stage.Mapper);
  stage.Window->MakeCurrent();
  stage.Mapper->Render(stage.Renderer, stage.Volume);
  EXPECT_NE(messages.Errors.find("no input"), std::string::npos) << messages.Errors;
}

TEST(MapperBehaviour, EmptyImageIsAnError)
{
  vtkNew<vtkImageData> empty;
  Stage stage(empty);
  Messages messages(stage.Mapper);
  raymarch_test::Capture(stage.Window);
  EXPECT_NE(messages.Errors.find("empty"), std::string::npos) << messages.Errors;
}

TEST(MapperBehaviour, ImageWithoutScalarsIsAnError)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 4);
  Stage stage(image);
  Messages messages(stage.Mapper);
  raymarch_test::Capture(stage.Window);
  EXPECT_NE(messages.Errors.find("no scalars"), std::string::npos) << messages.Errors;
}

TEST(MapperBehaviour, ThreeDependentComponentsAreRefused)
{
  // Three independent components render (TestVTKSettings, the parity matrix's
  // phantom-components-* scenes); dependent ones VTK 9.1 takes as 2 (LA) or 4 (RGBA) only.
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 4);
  image->AllocateScalars(VTK_FLOAT, 3);
  image->GetPointData()->GetScalars()->Fill(1.0);
  Stage stage(image);
  stage.Property->IndependentComponentsOff();
  Messages messages(stage.Mapper);
  raymarch_test::Capture(stage.Window);
  EXPECT_NE(messages.Errors.find("3 components with IndependentComponents off"), std::string::npos)
    << messages.Errors;
}

TEST(MapperBehaviour, CellScalarsOfASingleSliceAreRefused)
{
  // Cell scalars render as VTK renders them (TestVTKSettings' CellScalars, the parity
  // matrix's *-cell-* scenes); an axis of one point has no cell along it.
  vtkNew<vtkImageData> image;
  image->SetDimensions(4, 4, 1);
  vtkNew<vtkFloatArray> cells;
  cells->SetNumberOfTuples(9);
  cells->Fill(1.0f);
  image->GetCellData()->SetScalars(cells);
  Stage stage(image);
  Messages messages(stage.Mapper);
  raymarch_test::Capture(stage.Window);
  EXPECT_NE(messages.Errors.find("cell scalars need at least two points"), std::string::npos)
    << messages.Errors;
}

TEST(MapperBehaviour, UnsupportedBlendModeIsAnError)
{
  auto image = Phantom(16);
  Stage stage(image);
  stage.Mapper->SetBlendMode(vtkVolumeMapper::SLICE_BLEND);
  Messages messages(stage.Mapper);
  raymarch_test::Capture(stage.Window);
  EXPECT_NE(messages.Errors.find("blend mode"), std::string::npos) << messages.Errors;
}

TEST(MapperBehaviour, VolumeLargerThanTheContextAllowsIsDrawnInBricks)
{
  // One voxel beyond GL_MAX_3D_TEXTURE_SIZE along x (2048 on llvmpipe, 16384 at most anywhere):
  // two bricks along x (issue #20), no error; under a memory limit that not even the
  // smallest brick fits (8 x 1 x 2 bytes), an error says so.
  Stage probe(Phantom(8));
  raymarch_test::Capture(probe.Window);
  int maxSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
  ASSERT_GT(maxSize, 0);
  vtkNew<vtkImageData> image;
  image->SetDimensions(maxSize + 1, 1, 2);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  image->GetPointData()->GetScalars()->Fill(7);
  Stage stage(image);
  Messages messages(stage.Mapper);
  raymarch_test::Capture(stage.Window);
  EXPECT_EQ(messages.Errors, "");
  EXPECT_EQ(stage.Mapper->GetNumberOfBricks(), 2);
  stage.Mapper->SetVolumeMemoryLimit(8);
  raymarch_test::Capture(stage.Window);
  EXPECT_NE(messages.Errors.find("fits neither one texture nor bricks"), std::string::npos)
    << messages.Errors;
}

TEST(MapperBehaviour, TruncatedRaysWarnOnceAndStillFinish)
{
  auto image = Phantom(16);
  Stage stage(image);
  stage.Mapper->SetSampleDistance(1e-3); // 28 000 samples needed on the diagonal
  stage.Mapper->SetMaximumNumberOfSamples(1000);
  Messages messages(stage.Mapper);
  raymarch_test::Capture(stage.Window);
  raymarch_test::Capture(stage.Window);
  EXPECT_NE(messages.Warnings.find("rays are cut at 1000 samples"), std::string::npos);
  EXPECT_EQ(messages.Warnings.find("rays are cut", messages.Warnings.find("rays are cut") + 1),
    std::string::npos)
    << "warned twice: " << messages.Warnings;
}

TEST(MapperBehaviour, UploadsOnlyOnChange)
{
  auto image = Phantom(24);
  Stage stage(image);
  for (int i = 0; i < 100; ++i)
  {
    stage.Window->Render();
  }
  EXPECT_EQ(stage.Mapper->GetVolumeUploadCount(), 1);
  EXPECT_EQ(stage.Mapper->GetTableBuildCount(), 1);
  // Only the camera: nothing.
  stage.Renderer->GetActiveCamera()->Azimuth(40);
  stage.Window->Render();
  EXPECT_EQ(stage.Mapper->GetVolumeUploadCount(), 1);
  EXPECT_EQ(stage.Mapper->GetTableBuildCount(), 1);
  // Only the transfer function: the table.
  stage.Opacity->AddPoint(1000, 0.9);
  stage.Window->Render();
  EXPECT_EQ(stage.Mapper->GetVolumeUploadCount(), 1);
  EXPECT_EQ(stage.Mapper->GetTableBuildCount(), 2);
  // Only the data: the volume (same range, so the table stays).
  image->GetPointData()->GetScalars()->Modified();
  stage.Window->Render();
  EXPECT_EQ(stage.Mapper->GetVolumeUploadCount(), 2);
  EXPECT_EQ(stage.Mapper->GetTableBuildCount(), 2);
}

TEST(MapperBehaviour, EachShaderVariantIsCompiledOnce)
{
  // Switching features back and forth reuses each variant's program from VTK's cache.
  auto image = Phantom(24);
  Stage stage(image);
  std::vector<vtkShaderProgram*> programs;
  for (int round = 0; round < 2; ++round)
  {
    for (int variant = 0; variant < 4; ++variant)
    {
      stage.Mapper->SetUseJittering(variant & 1);
      stage.Mapper->SetClassification((variant & 2) ? vtkRayMarchVolumeMapper::GRAYSCALE
                                                    : vtkRayMarchVolumeMapper::TRANSFER_FUNCTION);
      stage.Window->Render();
      ASSERT_NE(stage.Mapper->GetLastShaderProgram(), nullptr);
      if (round == 0)
      {
        programs.push_back(stage.Mapper->GetLastShaderProgram());
      }
      else
      {
        EXPECT_EQ(stage.Mapper->GetLastShaderProgram(), programs[variant]) << variant;
      }
    }
  }
  EXPECT_EQ(std::set<vtkShaderProgram*>(programs.begin(), programs.end()).size(), 4u);
}

TEST(MapperBehaviour, DepthIsReadOnlyWithOtherProps)
{
  auto image = Phantom(24);
  Stage stage(image);
  stage.Window->Render();
  EXPECT_EQ(std::string(stage.Mapper->GetLastFragmentShaderSource()).find("in_opaqueDepth"),
    std::string::npos);
  vtkNew<vtkActor> actor;
  vtkNew<vtkPolyDataMapper> polyMapper;
  vtkNew<vtkSphereSource> sphere;
  polyMapper->SetInputConnection(sphere->GetOutputPort());
  actor->SetMapper(polyMapper);
  stage.Renderer->AddActor(actor);
  stage.Window->Render();
  EXPECT_NE(std::string(stage.Mapper->GetLastFragmentShaderSource()).find("in_opaqueDepth"),
    std::string::npos);
}

TEST(MapperBehaviour, ANewScalarTypeIsUploadedAsSuch)
{
  // One mapper given a short volume, then the same phantom as float and as unsigned char:
  // each image equals a fresh mapper's (the texture's format follows the data).
  Stage stage(Phantom(24));
  stage.Window->Render();
  for (int type : { VTK_FLOAT, VTK_UNSIGNED_CHAR, VTK_INT })
  {
    vtkNew<vtkRayMarchPhantomSource> source;
    source->SetDimensions(24, 24, 24);
    source->SetOutputScalarType(type);
    source->Update();
    stage.Mapper->SetInputData(source->GetOutput());
    auto reused = raymarch_test::Capture(stage.Window);
    Stage fresh(source->GetOutput());
    auto expected = raymarch_test::Capture(fresh.Window);
    const auto* a = static_cast<unsigned char*>(reused->GetScalarPointer());
    const auto* b = static_cast<unsigned char*>(expected->GetScalarPointer());
    int largest = 0;
    for (vtkIdType i = 0; i < 3 * reused->GetNumberOfPoints(); ++i)
    {
      largest = std::max(largest, std::abs(a[i] - b[i]));
    }
    EXPECT_LE(largest, 1) << "scalar type " << type;
  }
}

TEST(MapperBehaviour, SecondWindowAndRelease)
{
  auto image = Phantom(24);
  Stage first(image);
  Stage second(image);
  // One mapper in two windows, one after the other.
  second.Volume->SetMapper(first.Mapper);
  auto a = raymarch_test::Capture(first.Window);
  auto b = raymarch_test::Capture(second.Window);
  EXPECT_GT(LitShare(a), 0.1);
  EXPECT_GT(LitShare(b), 0.1);
  first.Mapper->ReleaseGraphicsResources(second.Window);
  auto c = raymarch_test::Capture(first.Window);
  EXPECT_GT(LitShare(c), 0.1);
  second.Window->Finalize();
  auto d = raymarch_test::Capture(first.Window);
  EXPECT_GT(LitShare(d), 0.1);
}

namespace
{
// The mapper's vtkAlgorithm progress (GetProgress at each ProgressEvent) during the first
// frame of a volume of `dims` points of `type`, and its last progress text.
std::vector<double> FirstFrameProgress(int type, const int dims[3], std::string& text)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->AllocateScalars(type, 1);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const vtkIdType n = scalars->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    scalars->SetComponent(i, 0, static_cast<double>(i % 251)); // 0..250 fits every type
  }
  Stage stage(image, 32);
  struct Log
  {
    std::vector<double> Values;
    std::string Text;
  } log;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&log);
  observer->SetCallback(
    [](vtkObject* caller, unsigned long, void* clientData, void*)
    {
      auto* mapper = static_cast<vtkRayMarchVolumeMapper*>(caller);
      auto* self = static_cast<Log*>(clientData);
      self->Values.push_back(mapper->GetProgress());
      self->Text = mapper->GetProgressText() ? mapper->GetProgressText() : "";
    });
  stage.Mapper->AddObserver(vtkCommand::ProgressEvent, observer);
  Messages messages(stage.Mapper);
  raymarch_test::Capture(stage.Window);
  EXPECT_EQ(messages.Errors, "");
  text = log.Text;
  return log.Values;
}
}

TEST(MapperBehaviour, LargeConversionReportsProgress)
{
  // Float data is converted before upload: above vtkRayMarchVolumeTexture's threshold the
  // mapper reports it as VTK's algorithms do, increasing from 0 to 1, with a text.
  static_assert(vtkRayMarchVolumeTexture::ProgressMinimumVoxels == 256LL * 256 * 256,
    "the volume below is sized for this threshold");
  const int dims[3] = { 256, 256, 257 };
  std::string text;
  const std::vector<double> progress = FirstFrameProgress(VTK_FLOAT, dims, text);
  ASSERT_GE(progress.size(), 10u) << "a conversion of seconds needs more than a few steps";
  EXPECT_EQ(progress.front(), 0.0);
  EXPECT_EQ(progress.back(), 1.0);
  for (size_t i = 1; i < progress.size(); ++i)
  {
    EXPECT_GT(progress[i], progress[i - 1]) << "step " << i;
  }
  EXPECT_NE(text.find("converting 16842752 voxels of float"), std::string::npos) << text;
}

TEST(MapperBehaviour, UnconvertedOrSmallVolumesReportNoProgress)
{
  // 8-bit data of the same size goes up as it is, and a small float volume converts too
  // soon for a report: neither sends more than one progress event.
  const int large[3] = { 256, 256, 257 };
  const int small[3] = { 32, 32, 32 };
  std::string text;
  EXPECT_LE(FirstFrameProgress(VTK_UNSIGNED_CHAR, large, text).size(), 1u) << text;
  EXPECT_LE(FirstFrameProgress(VTK_FLOAT, small, text).size(), 1u) << text;
}

TEST(MapperBehaviour, ReductionFactorFollowsTheDesiredUpdateRate)
{
  // vtkGPUVolumeRayCastMapper 9.1's AutoAdjustSampleDistances: a frame rate the volume
  // cannot meet (1e6 frames a second: 1 us per frame) halves the reduction factor towards
  // it frame by frame, in VTK's steps 1, 0.5, 0.2, 0.1 (1 / 0.1 = MaximumImageSampleDistance),
  // and the step grows by 1 / factor; still frames (the default rate) bring it back to 1.
  // Both mappers follow the same sequence, so their frames match at each factor.
  auto image = Phantom(32);
  Stage ours(image, 64);
  ours.Mapper->AutoAdjustSampleDistancesOn();
  Stage theirs(image, 64);
  vtkNew<vtkGPUVolumeRayCastMapper> vtk;
  vtk->SetInputData(image);
  theirs.Volume->SetMapper(vtk);
  ours.Window->SetDesiredUpdateRate(1e6);
  theirs.Window->SetDesiredUpdateRate(1e6);
  const double expected[5] = { 1.0, 0.5, 0.2, 0.1, 0.1 };
  for (int frame = 0; frame < 5; ++frame)
  {
    ours.Window->Render();
    theirs.Window->Render();
    EXPECT_DOUBLE_EQ(ours.Mapper->GetReductionFactor(), expected[frame]) << "frame " << frame;
    EXPECT_DOUBLE_EQ(ours.Mapper->GetActualSampleDistance(), 1.0 / expected[frame]);
  }
  // Both at the factor 0.1 (a step of 10 voxels) now.
  const auto m = vtkRayMarchImageMetrics::Compare(
    raymarch_test::Capture(ours.Window), raymarch_test::Capture(theirs.Window));
  std::cout << "reduction factor 0.1, against vtkGPUVolumeRayCastMapper: "
            << vtkRayMarchImageMetrics::Format(m) << "\n";
  EXPECT_DOUBLE_EQ(ours.Mapper->GetReductionFactor(), 0.1);
  EXPECT_GE(m.PSNR, 45.0);
  EXPECT_GE(m.Within2, 0.995);
  ours.Window->SetDesiredUpdateRate(0.0001);
  raymarch_test::Capture(ours.Window);
  EXPECT_DOUBLE_EQ(ours.Mapper->GetReductionFactor(), 1.0);
  EXPECT_DOUBLE_EQ(ours.Mapper->GetActualSampleDistance(), 1.0);
}

TEST(MapperBehaviour, ContinuousReductionFactorIsNotRounded)
{
  // The same unreachable rate: VTK's average (f_new + f) / 2 with f_new ~ 0 halves f each
  // frame; unrounded, it goes 1, 1/2, 1/4, 1/8 (VTK: 1, 0.5, 0.2, 0.1), then the clamp
  // 1 / MaximumImageSampleDistance = 0.1; the step follows 1 / f.
  Stage ours(Phantom(32), 64);
  ours.Mapper->AutoAdjustSampleDistancesOn();
  ours.Mapper->ContinuousReductionFactorOn();
  ours.Window->SetDesiredUpdateRate(1e6);
  const double expected[5] = { 1.0, 0.5, 0.25, 0.125, 0.1 };
  for (int frame = 0; frame < 5; ++frame)
  {
    ours.Window->Render();
    EXPECT_NEAR(ours.Mapper->GetReductionFactor(), expected[frame], 1e-3) << "frame " << frame;
    EXPECT_NEAR(
      ours.Mapper->GetActualSampleDistance() * ours.Mapper->GetReductionFactor(), 1.0, 1e-9);
  }
}

TEST(MapperBehaviour, ARefinedTableIsUploadedWideAndReadNearest)
{
  // In a context: the property's 1024-entry table, asked refined, is uploaded 16 times as
  // wide with nearest filtering (GetData, GetLinear as the occupancy grid reads them); asked
  // filtered again it is rebuilt at 1024, linear; a nearest property's table is not refined.
  auto image = Phantom(16);
  Stage stage(image);
  raymarch_test::Capture(stage.Window);
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(stage.Window);
  ASSERT_NE(window, nullptr);
  window->MakeCurrent();
  const double range[2] = { 0.0, 1.0 };
  vtkRayMarchTransferFunctionTable table;
  table.Update(window, stage.Property, range, 0.5, true, true);
  EXPECT_EQ(table.GetData().size(), 4u * 16 * 1024);
  EXPECT_EQ(table.GetRefinement(), 16);
  EXPECT_FALSE(table.GetLinear());
  const int builds = table.GetBuildCount();
  table.Update(window, stage.Property, range, 0.5, true, false);
  EXPECT_EQ(table.GetBuildCount(), builds + 1);
  EXPECT_EQ(table.GetData().size(), 4u * 1024);
  EXPECT_EQ(table.GetRefinement(), 1);
  EXPECT_TRUE(table.GetLinear());
  stage.Property->SetInterpolationTypeToNearest();
  table.Update(window, stage.Property, range, 0.5, true, true);
  EXPECT_EQ(table.GetData().size(), 4u * 1024);
  EXPECT_FALSE(table.GetLinear());
  const int nearestBuilds = table.GetBuildCount();
  table.Update(window, stage.Property, range, 0.5, true, false); // nothing to refine: kept
  EXPECT_EQ(table.GetBuildCount(), nearestBuilds);
  table.ReleaseGraphicsResources(window);
}
