// Faults a soak and a fuzz once found (issue #21): each now gets a clear error or works,
// never a silent black frame, a leak or a read past the end of an array.
#include "RayMarchTestUtilities.h"
#include "TestMapperStage.h"

#include "vtkRayMarchVolumeMapper.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace
{
using raymarch_test::Messages;

using mapper_stage::LitShare;
using mapper_stage::Phantom;
using mapper_stage::Stage;

// Live OpenGL objects of the current context: names 1..N that are textures, buffers and
// vertex arrays.
std::array<int, 3> LiveObjects(vtkRenderWindow* window)
{
  window->MakeCurrent();
  std::array<int, 3> live{ { 0, 0, 0 } };
  for (GLuint name = 1; name <= 4096; ++name)
  {
    live[0] += glIsTexture(name) == GL_TRUE;
    live[1] += glIsBuffer(name) == GL_TRUE;
    live[2] += glIsVertexArray(name) == GL_TRUE;
  }
  return live;
}
}

TEST(MapperFaults, OneMapperInTwoWindowsKeepsEachWindowsObjects)
{
  // Two volumes share one mapper, each in its own window: every switch used to release the
  // old window's objects in the new window's context (a vertex array and a buffer leaked
  // per switch) and upload the volume again.
  auto image = Phantom(24);
  Stage first(image, 64);
  Stage second(image, 64);
  second.Volume->SetMapper(first.Mapper);
  Messages messages(first.Mapper);
  for (int i = 0; i < 2; ++i)
  {
    raymarch_test::Capture(first.Window);
    raymarch_test::Capture(second.Window);
  }
  const auto firstBefore = LiveObjects(first.Window);
  const auto secondBefore = LiveObjects(second.Window);
  vtkSmartPointer<vtkImageData> a, b;
  for (int i = 0; i < 20; ++i)
  {
    a = raymarch_test::Capture(first.Window);
    b = raymarch_test::Capture(second.Window);
  }
  EXPECT_EQ(LiveObjects(first.Window), firstBefore);
  EXPECT_EQ(LiveObjects(second.Window), secondBefore);
  EXPECT_EQ(first.Mapper->GetVolumeUploadCount(), 2) << "one upload per window";
  EXPECT_GT(LitShare(a), 0.1);
  EXPECT_GT(LitShare(b), 0.1);
  EXPECT_EQ(messages.Errors, "");
  EXPECT_EQ(raymarch_test::DrainGLErrors(), 0u);
}

TEST(MapperFaults, AVolumeOverTheMemoryLimitIsRefusedBeforeConversion)
{
  auto image = Phantom(32); // 32^3 shorts: 64 KiB as 16-bit texels
  Stage stage(image, 64);
  // Over the limit it is drawn in bricks that fit it (issue #20: 16^3 shorts, 8 KiB each)...
  stage.Mapper->SetVolumeMemoryLimit(16 * 1024);
  Messages messages(stage.Mapper);
  EXPECT_GT(LitShare(raymarch_test::Capture(stage.Window)), 0.1);
  EXPECT_EQ(messages.Errors, "");
  EXPECT_GT(stage.Mapper->GetNumberOfBricks(), 1);
  // ... and where not even the smallest brick fits, refused before anything is converted.
  Stage tight(image, 64);
  tight.Mapper->SetVolumeMemoryLimit(512);
  Messages refused(tight.Mapper);
  raymarch_test::Capture(tight.Window);
  EXPECT_NE(refused.Errors.find("fits neither one texture nor bricks of 8 points a side"),
    std::string::npos)
    << refused.Errors;
  EXPECT_EQ(tight.Mapper->GetVolumeUploadCount(), 0);
  EXPECT_EQ(raymarch_test::DrainGLErrors(), 0u) << "no GL error left behind";
  // Within the limit it renders.
  messages.Clear();
  stage.Mapper->SetVolumeMemoryLimit(1024 * 1024);
  EXPECT_GT(LitShare(raymarch_test::Capture(stage.Window)), 0.1);
  EXPECT_EQ(messages.Errors, "");
}

TEST(MapperFaults, ScalarsShorterThanTheImageAreAnError)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(64, 64, 64);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName("short");
  scalars->SetNumberOfTuples(1000);
  scalars->Fill(1.0f);
  image->GetPointData()->SetScalars(scalars);
  Stage stage(image, 64);
  Messages messages(stage.Mapper);
  raymarch_test::Capture(stage.Window);
  EXPECT_NE(
    messages.Errors.find("hold 1000 values but the image has 262144 points"), std::string::npos)
    << messages.Errors;
  EXPECT_EQ(stage.Mapper->GetVolumeUploadCount(), 0);
}

TEST(MapperFaults, NonFiniteSampleDistanceIsRefused)
{
  auto image = Phantom(16);
  Stage stage(image, 64);
  Messages messages(stage.Mapper);
  for (double bad : { std::numeric_limits<double>::quiet_NaN(),
         std::numeric_limits<double>::infinity(),
         0.0,
         -1.0 })
  {
    messages.Clear();
    stage.Mapper->SetSampleDistance(bad);
    EXPECT_NE(messages.Errors.find("SampleDistance must be > 0 and finite"), std::string::npos)
      << bad;
    EXPECT_EQ(stage.Mapper->GetSampleDistance(), 1.0) << "stays as it was";
  }
  EXPECT_GT(LitShare(raymarch_test::Capture(stage.Window)), 0.1);
}

TEST(MapperFaults, AnOpacityFunctionWithoutPointsIsAnError)
{
  auto image = Phantom(16);
  Stage stage(image, 64);
  stage.Opacity->RemoveAllPoints();
  Messages messages(stage.Mapper);
  raymarch_test::Capture(stage.Window);
  EXPECT_NE(messages.Errors.find("scalar-opacity function has no points"), std::string::npos)
    << messages.Errors;
}

TEST(MapperFaults, ZeroSpacingIsAnError)
{
  auto image = Phantom(16);
  image->SetSpacing(1.0, 0.0, 1.0);
  Stage stage(image, 64);
  Messages messages(stage.Mapper);
  raymarch_test::Capture(stage.Window);
  EXPECT_NE(messages.Errors.find("has a zero or non-finite component"), std::string::npos)
    << messages.Errors;
  EXPECT_EQ(messages.Warnings.find("SampleDistance"), std::string::npos) << messages.Warnings;
}

TEST(MapperFaults, DepthPeelingForVolumesIsRefusedWithAnError)
{
  // VTK's dual depth peeling draws volumes in its own peels among translucent geometry; ours
  // cannot take part: the frame used to show no volume, silently. Without translucent
  // geometry VTK does not peel, and the volume renders as usual.
  auto image = Phantom(16);
  Stage stage(image, 64);
  stage.Renderer->UseDepthPeelingOn();
  stage.Renderer->UseDepthPeelingForVolumesOn();
  Messages messages(stage.Mapper);
  auto plain = raymarch_test::Capture(stage.Window);
  EXPECT_EQ(messages.Errors, "");
  EXPECT_GT(LitShare(plain), 0.05);

  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(7.5, 7.5, 7.5);
  sphere->SetRadius(4);
  vtkNew<vtkPolyDataMapper> sphereMapper;
  sphereMapper->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkActor> glass;
  glass->SetMapper(sphereMapper);
  glass->GetProperty()->SetOpacity(0.4);
  stage.Renderer->AddActor(glass);
  raymarch_test::Capture(stage.Window);
  EXPECT_NE(messages.Errors.find("UseDepthPeelingForVolumes"), std::string::npos)
    << "errors: '" << messages.Errors << "'";
}
