// raymarch-consumer: renders one frame with an installed vtkRayMarchVolumeMapper and checks
// that the mapper drew something. Exit 0 only if it did; the measurements are printed.
//
// It links RayMarch::Mapper only (what a mapper user links), so the volume is made here: a
// ball (48^3, unsigned short), densest at its centre, zero outside radius 0.4 of the box, in
// front of a black background, in an off-screen 128x128 window, camera reset on the volume.
// The ball fills the middle of the view and the corners of the frame look past the volume's
// box, so with a working mapper: the centre pixel is lit, the four corners stay black, and
// well over 5% of the pixels are lit. With a mapper that draws nothing the frame is all
// black and every check fails.
#include "vtkRayMarchVolumeMapper.h"

#include "vtkColorTransferFunction.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnsignedShortArray.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace
{
// A pixel counts as lit when any channel is above this (out of 255); black is 0 (the
// background), so this only tolerates rounding noise.
constexpr int LitThreshold = 8;

bool IsLit(const unsigned char* rgb)
{
  return rgb[0] > LitThreshold || rgb[1] > LitThreshold || rgb[2] > LitThreshold;
}

/// n^3 points, spacing 1; with r the distance to the centre in units of the box's edge,
/// value = MaxValue (1 - r / 0.4) inside r = 0.4, 0 outside.
constexpr double MaxValue = 4000.0;

vtkSmartPointer<vtkImageData> MakeBall(int n)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  vtkNew<vtkUnsignedShortArray> values;
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  vtkIdType id = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = static_cast<double>(i) / (n - 1) - 0.5;
        const double y = static_cast<double>(j) / (n - 1) - 0.5;
        const double z = static_cast<double>(k) / (n - 1) - 0.5;
        const double r = std::sqrt(x * x + y * y + z * z);
        values->SetValue(
          id++, static_cast<unsigned short>(MaxValue * std::max(0.0, 1.0 - r / 0.4)));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}
}

int main()
{
  constexpr int size = 128;
  constexpr int n = 48;

  vtkSmartPointer<vtkImageData> ball = MakeBall(n);
  auto s = [](double d) { return d * MaxValue; };

  // The ball's rim faint red, its middle green, its core white; outside fully transparent.
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(s(0.0), 0.0, 0.0, 0.0);
  color->AddRGBPoint(s(0.15), 0.9, 0.4, 0.3);
  color->AddRGBPoint(s(0.265), 0.3, 0.9, 0.3);
  color->AddRGBPoint(s(1.0), 1.0, 1.0, 1.0);
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(s(0.0), 0.0);
  opacity->AddPoint(s(0.05), 0.0);
  opacity->AddPoint(s(0.15), 0.05);
  opacity->AddPoint(s(0.265), 0.15);
  opacity->AddPoint(s(1.0), 0.8);

  vtkNew<vtkVolumeProperty> property;
  property->SetColor(color);
  property->SetScalarOpacity(opacity);
  property->SetInterpolationTypeToLinear();
  property->ShadeOff();

  vtkNew<vtkRayMarchVolumeMapper> mapper;
  mapper->SetInputData(ball);
  mapper->SetSampleDistance(0.5);
  mapper->SetMaximumNumberOfSamples(0);

  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  renderer->AddVolume(volume);
  renderer->ResetCamera();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(size, size);
  window->AddRenderer(renderer);
  window->Render();
  std::printf("render window: %s\n", window->GetClassName());

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* frame = grab->GetOutput();

  int dims[3];
  frame->GetDimensions(dims);
  auto* pixels = vtkUnsignedCharArray::SafeDownCast(frame->GetPointData()->GetScalars());
  if (!pixels || pixels->GetNumberOfComponents() < 3 || dims[0] != size || dims[1] != size)
  {
    std::printf(
      "FAIL: could not grab a %dx%d RGB frame (got %dx%d)\n", size, size, dims[0], dims[1]);
    return EXIT_FAILURE;
  }
  const int nc = pixels->GetNumberOfComponents();
  const unsigned char* data = pixels->GetPointer(0);
  auto at = [&](int x, int y) { return data + (static_cast<size_t>(y) * dims[0] + x) * nc; };

  long lit = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      lit += IsLit(at(x, y)) ? 1 : 0;
    }
  }
  const double litFraction = static_cast<double>(lit) / (dims[0] * dims[1]);
  const unsigned char* centre = at(dims[0] / 2, dims[1] / 2);
  const unsigned char* corners[4] = {
    at(0, 0), at(dims[0] - 1, 0), at(0, dims[1] - 1), at(dims[0] - 1, dims[1] - 1)
  };
  bool cornersBlack = true;
  for (const unsigned char* c : corners)
  {
    cornersBlack = cornersBlack && !IsLit(c);
  }

  std::printf("mapper: %s, volume uploads %d, table builds %d\n",
    mapper->GetClassName(),
    mapper->GetVolumeUploadCount(),
    mapper->GetTableBuildCount());
  std::printf(
    "lit pixels: %ld of %d (%.1f%%, need > 5%%)\n", lit, dims[0] * dims[1], 100.0 * litFraction);
  std::printf("centre pixel: (%d, %d, %d) (need lit)\n", centre[0], centre[1], centre[2]);
  for (int i = 0; i < 4; ++i)
  {
    std::printf(
      "corner %d: (%d, %d, %d) (need black)\n", i, corners[i][0], corners[i][1], corners[i][2]);
  }

  const bool ok = litFraction > 0.05 && IsLit(centre) && cornersBlack;
  std::printf("%s\n",
    ok ? "PASS: the installed mapper drew the ball"
       : "FAIL: the installed mapper did not draw the expected frame");
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
